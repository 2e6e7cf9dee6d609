#pragma once
// Data files compiled into the binaries, so the programs run without an install step.
#include <string_view>

namespace ves {
// Content of anatomy/<relativePath>, or an empty view when there is no such embedded file.
std::string_view anatomyResource(std::string_view relativePath);
// Content of packaging/samples/<relativePath> (the samples' ATTRIBUTION texts, also installed beside
// the sample data), or an empty view.
std::string_view sampleNoteResource(std::string_view relativePath);
} // namespace ves
