#pragma once
#include <filesystem>
#include <string_view>

namespace ves {
// Writes `content` to a temporary file beside `path`, flushes it to disk and renames it over
// `path`: readers see either the old or the new file, never a partial one. Throws LoadError
// (naming the path and the system error) and leaves the old file untouched on failure.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);
} // namespace ves
