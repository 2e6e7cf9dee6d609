#pragma once
// A third-party library the programs are built with, for the About box: its name, the version
// compiled against, its licence as its authors state it, and where it lives. No Qt, no GL.
#include <string>

namespace ves {

struct ThirdPartyNotice {
    std::string name;
    std::string version; // "" when the library's headers give none
    std::string licence; // SPDX-like short form, e.g. "BSD-3-Clause"
    std::string url;
};

} // namespace ves
