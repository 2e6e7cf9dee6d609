#pragma once
// The JSON files vesalius-render writes for other tools to check: the label placement
// (--layout-out, image pixels, row 0 at the top) and the ID map (--idmap-out, rows top first,
// label values of the data set, depth in mm).
#include <string>

#include "core/labels/LabelLayout.hpp"
#include "core/model/Scene.hpp"
#include "render/VolumeRenderer.hpp"

namespace ves {

void writeLayout(const std::string& path, const LabelLayout& layout, const Scene& scene, int width, int height);
void writeIdMap(const std::string& path, const IdMap& map, const Scene& scene);

} // namespace ves
