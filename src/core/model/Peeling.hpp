#pragma once
// Peeling (issue 17, item 5): the body taken away from the outside in, a layer at a time, each
// layer ghosted before it is hidden: skin, fat, muscles, skeleton, then the organs. A structure's
// layer comes from the body system (the top-level group of the anatomy description) that holds
// it: the integumentary system gives skin, and fat for a structure whose caption names fat; the
// muscular system muscles; the skeletal system the skeleton; everything else is an organ. The
// unlabelled tissue (segment 0) is peeled with the skin. Plain functions, no Qt.
#include <string>
#include <vector>

#include "core/model/Anatomy.hpp"
#include "core/model/Scene.hpp"
#include "core/model/VisibilityHistory.hpp"

namespace ves {

enum class PeelLayer { Skin, Fat, Muscle, Skeleton, Organs };
std::string toString(PeelLayer layer); // "skin", "fat", "muscles", "skeleton", "organs"

// The layer of every segment of `scene` (indexed like scene.segments).
std::vector<PeelLayer> peelLayers(const Scene& scene, const Anatomy& anatomy);

// The layers that hold at least one segment, outside in: the steps a peel slider offers.
std::vector<PeelLayer> presentLayers(const std::vector<PeelLayer>& layers);

// The states at peel position `position` (0 .. 2 * present.size(), clamped) from `base`: for the
// k-th present layer, position 2k + 1 ghosts it and 2k + 2 and beyond hide it; position 0 is
// `base` itself. A structure hidden in `base` stays hidden; one ghosted stays at least ghosted.
VisibilityStates peeledStates(const VisibilityStates& base, const std::vector<PeelLayer>& layers,
                              const std::vector<PeelLayer>& present, int position);

} // namespace ves
