#pragma once
// Session files: the scene state (camera, segment states, selection, lens, cuts, render settings)
// and, when given, the slice views' state (layout, crosshair, window, label display) as JSON. Each
// segment is saved with its label value and, when the data names it, the structure's default
// caption ("name"). Given the data's anatomy, a session is applied by name, so that a session saved
// on one data set applies to another whose label values differ; entries without a name (sessions of
// older versions, the unlabelled tissue) are matched by label value.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/Error.hpp"
#include "core/lesson/Lesson.hpp"
#include "core/model/Anatomy.hpp"
#include "core/model/Scene.hpp"
#include "core/slice/SliceViewState.hpp"

namespace ves {

// A scene has at most as many segments as a label map has structures; a session of a few
// hundred KiB describes it, so anything beyond the file limit is not a session.
inline constexpr std::size_t kMaxSessionSegments = 65536;
inline constexpr std::uintmax_t kMaxSessionFileBytes = std::uintmax_t(64) << 20;

// `anatomy` (the scene's data set's description) adds the structures' names; without it only
// label values are written.
// `slices`, when given, is written as "slices"; `lessons`, when given and not empty, as "lessons"
// (the lesson files' objects: lessons written or opened in the window travel with the session).
std::string writeSessionJson(const Scene& scene, const Anatomy* anatomy = nullptr,
                             const SliceViewState* slices = nullptr, const std::vector<Lesson>* lessons = nullptr);
// Applies a session to `scene`. Everything is validated before anything is changed: on error
// (LoadError naming the source and the key) the scene is untouched. Unknown keys and structures
// the data lacks are warned about (by name, or by label value for entries without one) and ignored.
// With `anatomy`, named entries are matched by name (default caption first, then any caption or
// synonym, case-insensitive), never by label value; without it, by label value. With `slices`, the
// file's "slices" (validated with the rest) replace the fields it holds; a file without them
// leaves `slices` as it is. Without `slices`, a file's "slices" are ignored. Likewise `lessons`:
// replaced by the file's "lessons" (each validated as a lesson file is) when it has them.
void applySessionJson(Scene& scene, std::string_view json, const std::string& sourceName, Diagnostics& diagnostics,
                      const Anatomy* anatomy = nullptr, SliceViewState* slices = nullptr,
                      std::vector<Lesson>* lessons = nullptr);

void saveSessionFile(const Scene& scene, const std::filesystem::path& path, const Anatomy* anatomy = nullptr,
                     const SliceViewState* slices = nullptr, const std::vector<Lesson>* lessons = nullptr);
// Also rejects files above kMaxSessionFileBytes before reading them.
void loadSessionFile(Scene& scene, const std::filesystem::path& path, Diagnostics& diagnostics,
                     const Anatomy* anatomy = nullptr, SliceViewState* slices = nullptr,
                     std::vector<Lesson>* lessons = nullptr);

// The render settings alone, as the window remembers them between runs: a JSON object in the
// session's "settings" format holding only the fields that differ from RenderSettings{}, so that
// settings the user never changed follow the defaults of later versions.
std::string writeRenderSettingsJson(const RenderSettings& settings);
// RenderSettings{} with the fields of `json` applied, validated like a session's settings (a
// LoadError names `sourceName` and the key; unknown keys are warned about).
RenderSettings readRenderSettingsJson(std::string_view json, const std::string& sourceName, Diagnostics& diagnostics);

} // namespace ves
