#pragma once
// The third-party libraries of ves_text (FreeType, fontconfig), with the versions compiled against,
// for the About box.
#include <vector>

#include "core/ThirdPartyNotice.hpp"

namespace ves {

std::vector<ThirdPartyNotice> textLibraryNotices();

} // namespace ves
