#include "core/text/TextLibraries.hpp"

#include <string>

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H

namespace ves {

std::vector<ThirdPartyNotice> textLibraryNotices()
{
    const auto dotted = [](int major, int minor, int patch) {
        return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
    };
    return {
        // FreeType is dual-licensed; we use it under the FreeType License.
        {"FreeType", dotted(FREETYPE_MAJOR, FREETYPE_MINOR, FREETYPE_PATCH), "FTL or GPL-2.0", "https://freetype.org"},
        {"fontconfig", dotted(FC_MAJOR, FC_MINOR, FC_REVISION), "MIT-style", "https://fontconfig.org"},
    };
}

} // namespace ves
