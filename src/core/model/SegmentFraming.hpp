#pragma once
// Bringing one structure into view: its world bounding box from the label map, the
// camera that frames it (double-click, the tree's "Show me", quiz highlights), and, from ID
// images, the structures that cover it and whether it is shown large enough.
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "core/labels/IdImage.hpp"
#include "core/model/Camera.hpp"
#include "core/model/Volume.hpp"

namespace ves {

// An axis-aligned box in world mm; empty (min > max) when it holds nothing.
struct WorldBox {
    glm::dvec3 min{HUGE_VAL}, max{-HUGE_VAL};
    bool empty() const { return min.x > max.x; }
    glm::dvec3 centre() const { return 0.5 * (min + max); }
    glm::dvec3 size() const { return empty() ? glm::dvec3(0.0) : max - min; }
    void extend(const glm::dvec3& p)
    {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
};

// Per dense segment index (segment 0, unlabelled tissue, included): the world box of its voxels,
// each voxel the cell of half a voxel around its centre, through the grid's voxel-to-world map
// (any orientation and spacing). Empty for a segment without voxels. One pass over the map.
std::vector<WorldBox> segmentWorldBounds(const LabelMap& labels);

// The camera that shows `box` from `camera`'s direction (orientation and field of view kept): the
// box centre in the middle of the view and every corner inside the central `fill` (0..1] of the
// view in both directions, for a view of width / height `aspect`. An empty box gives `camera`.
// The distance is at least 10 mm (the window's closest zoom).
Camera frameBox(const Camera& camera, const WorldBox& box, double aspect, double fill = 0.6);

// How many pixels a highlighted structure must cover in a view of width x height (device) pixels:
// 1 % of the view, and never fewer than 400.
int revealPixelTarget(int width, int height);

// The segments that cover `segment` in the view: `alone` is the ID image of the frame with only
// `segment` shown, `full` the frame as it is; returned are the segments (never `segment` itself
// nor 0, the unlabelled tissue, which is context already) that `full` shows on pixels where
// `alone` shows `segment`, most pixels first. Both images must have the same size
// (std::invalid_argument otherwise).
std::vector<int> occludersOf(const IdImage& alone, const IdImage& full, int segment);

} // namespace ves
