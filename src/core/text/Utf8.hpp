#pragma once
// UTF-8 decoding for label text. Labels come from user files (anatomy XML, session JSON, DICOM
// tags), so the input may be anything: every ill-formed sequence becomes U+FFFD, following the
// Unicode "maximal subpart" practice (one U+FFFD per maximal prefix of a valid sequence, then
// decoding resumes at the first byte that broke it). The decoder never reads past the end.
#include <string>
#include <string_view>

namespace ves {

inline constexpr char32_t kReplacementCharacter = U'\uFFFD';

// Rejects overlong forms, surrogates (U+D800..U+DFFF), values above U+10FFFF, truncated
// sequences and stray continuation bytes; each becomes U+FFFD. A leading BOM is kept as U+FEFF.
std::u32string decodeUtf8(std::string_view text);

// Encodes code points as UTF-8; surrogates and values above U+10FFFF are written as U+FFFD.
std::string encodeUtf8(std::u32string_view codePoints);

} // namespace ves
