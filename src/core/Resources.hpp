#pragma once
// Data files from anatomy/ compiled into the binary, so the app runs without an install step.
#include <string_view>

namespace ves {
// Content of anatomy/<relativePath>, or an empty view when there is no such embedded file.
std::string_view anatomyResource(std::string_view relativePath);
} // namespace ves
