#pragma once
// Session files: the scene state (camera, segment states, selection, lens, render settings) as
// JSON. Segments are matched by label value, so a session applies to the data it was saved with.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "Error.hpp"
#include "Scene.hpp"

namespace ves {

// A scene has at most as many segments as a label map has structures; a session of a few
// hundred KiB describes it, so anything beyond the file limit is not a session.
inline constexpr std::size_t kMaxSessionSegments = 65536;
inline constexpr std::uintmax_t kMaxSessionFileBytes = std::uintmax_t(64) << 20;

std::string writeSessionJson(const Scene& scene);
// Applies a session to `scene`. Everything is validated before anything is changed: on error
// (LoadError naming the source and the key) the scene is untouched. Unknown keys and segments
// whose label value the data lacks are warned about and ignored.
void applySessionJson(Scene& scene, std::string_view json, const std::string& sourceName, Diagnostics& diagnostics);

void saveSessionFile(const Scene& scene, const std::filesystem::path& path);
// Also rejects files above kMaxSessionFileBytes before reading them.
void loadSessionFile(Scene& scene, const std::filesystem::path& path, Diagnostics& diagnostics);

} // namespace ves
