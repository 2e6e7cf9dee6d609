#pragma once
// ASCII string helpers shared by the readers. Locale-independent on purpose: file formats and
// class names are ASCII, and std::tolower would follow the process locale (a Turkish locale maps
// 'I' to a dotless i). Bytes outside ASCII, e.g. UTF-8 sequences, pass through unchanged.

#include <string>
#include <string_view>
#include <vector>

namespace ves {

bool isAsciiSpace(char c);
char lowerAscii(char c);
char upperAscii(char c);
std::string toLowerAscii(std::string_view s);

// `s` without leading and trailing ASCII white space (space, \t, \r, \n, \f, \v).
std::string_view trimView(std::string_view s);
std::string trimmedString(std::string_view s);

bool endsWith(std::string_view s, std::string_view suffix);
// Case-insensitive for `s` only: `lowerSuffix` must be lower case.
bool endsWithNoCase(std::string_view s, std::string_view lowerSuffix);

// Splits on `sep`, keeping empty fields ("a,,b" gives three parts, "" gives one empty part).
std::vector<std::string_view> splitOn(std::string_view s, char sep);
// Lines without their terminator; accepts LF and CRLF; strips a leading UTF-8 byte order mark.
// A final terminator does not start another line.
std::vector<std::string_view> splitLines(std::string_view text);

} // namespace ves
