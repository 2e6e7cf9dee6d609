#pragma once
// Readable FreeType error messages. FT_Error_String returns null unless FreeType was built with
// FT_CONFIG_OPTION_ERROR_STRINGS (Debian's 2.12 is not), so the table is compiled in from
// fterrors.h; unknown codes are reported by number.
#include <string>

namespace ves {

// "<description> (FreeType error 0x<code>)", e.g. "unknown file format (FreeType error 0x02)".
std::string freeTypeErrorMessage(int error);

} // namespace ves
