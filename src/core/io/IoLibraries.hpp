#pragma once
// The third-party libraries of ves_io and ves_core (VTK, GDCM, pugixml, GLM, nlohmann/json, zlib),
// with the versions compiled against, for the About box.
#include <vector>

#include "core/ThirdPartyNotice.hpp"

namespace ves {

std::vector<ThirdPartyNotice> ioLibraryNotices();

} // namespace ves
