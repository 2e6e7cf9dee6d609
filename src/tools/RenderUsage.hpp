#pragma once
// The text of vesalius-render --help ("Usage:" first, then a blank line before each section).
#include <ostream>

namespace ves {

void printRenderUsage(std::ostream& out);

} // namespace ves
