#include "core/text/FreeTypeError.hpp"

#include <cstdio>

#include <ft2build.h>
#include FT_FREETYPE_H

namespace ves {

namespace {

struct ErrorEntry {
    int code;
    const char* message;
};

// fterrors.h expands to a list when re-included with these macros defined (its documented use).
#undef FTERRORS_H_
#define FT_ERRORDEF(e, v, s) {v, s},
#define FT_ERROR_START_LIST {
#define FT_ERROR_END_LIST                                                                                              \
    {                                                                                                                  \
        0, nullptr                                                                                                     \
    }                                                                                                                  \
    }                                                                                                                  \
    ;
constexpr ErrorEntry kErrors[] =
#include FT_ERRORS_H

} // namespace

std::string freeTypeErrorMessage(int error)
{
    char code[32];
    std::snprintf(code, sizeof code, "FreeType error 0x%02X", static_cast<unsigned>(error));
    for (const ErrorEntry& entry : kErrors)
        if (entry.message && entry.code == error)
            return std::string(entry.message) + " (" + code + ")";
    return code;
}

} // namespace ves
