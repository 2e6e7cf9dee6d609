#include "core/io/IoLibraries.hpp"

#include <string>

#include <gdcmConfigure.h>
#include <glm/glm.hpp>
#include <pugixml.hpp>
#include <vtkVersionMacros.h>
#include <zlib.h>

namespace ves {

std::vector<ThirdPartyNotice> ioLibraryNotices()
{
    // PUGIXML_VERSION is major * 1000 + minor * 10 since 1.10 (1130 is 1.13).
    const std::string pugixml =
        std::to_string(PUGIXML_VERSION / 1000) + "." + std::to_string(PUGIXML_VERSION % 1000 / 10);
    const std::string glm = std::to_string(GLM_VERSION_MAJOR) + "." + std::to_string(GLM_VERSION_MINOR) + "." +
                            std::to_string(GLM_VERSION_PATCH) + "." + std::to_string(GLM_VERSION_REVISION);
    return {
        {"VTK", VTK_VERSION, "BSD-3-Clause", "https://vtk.org"},
        {"GDCM", GDCM_VERSION, "BSD-3-Clause", "https://gdcm.sourceforge.net"},
        {"pugixml", pugixml, "MIT", "https://pugixml.org"},
        {"GLM", glm, "MIT", "https://github.com/g-truc/glm"},
        {"nlohmann/json", "", "MIT", "https://github.com/nlohmann/json"},
        {"zlib", ZLIB_VERSION, "Zlib", "https://zlib.net"},
    };
}

} // namespace ves
