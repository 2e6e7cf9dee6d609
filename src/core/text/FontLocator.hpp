#pragma once
// Finds the font file for on-screen labels through fontconfig, so the label font follows the
// system's font configuration instead of a hard-coded path.
#include <filesystem>
#include <string>

namespace ves {

// Path of the best scalable (outline) font fontconfig matches for `family` in regular or bold
// weight. fontconfig substitutes a similar family when the requested one is missing, so the
// result is always a usable font when any scalable font is installed. Throws std::runtime_error
// naming the request and the remedy (install fonts-dejavu-core) when none is found.
std::string findFontFile(const std::string& family = "DejaVu Sans", bool bold = false);

// Same search in a private fontconfig configuration read from `configFile` (a fonts.conf)
// instead of the system one; for sandboxed deployments and for testing the failure path.
std::string findFontFile(const std::string& family, bool bold, const std::filesystem::path& configFile);

} // namespace ves
