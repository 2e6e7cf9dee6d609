#pragma once
// Where each requested segment's label dot goes: the pixel deepest inside the segment (largest
// distance to the segment's border), searched on the reduced ID map and mapped back to a
// full-res pixel that belongs to the segment.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/labels/IdImage.hpp"

namespace ves {

struct SegmentAnchor {
    std::int64_t areaPx = 0;    // visible full-res pixels of the segment
    bool valid = false;         // areaPx > 0; then anchorPixel is a pixel of the segment
    glm::ivec2 anchorPixel{-1}; // full-res pixel (x, y), row 0 = top
    double depthPx = 0.0;       // distance from the anchor to the segment border, full-res px
                                // (approximate: measured on the reduced map, times the factor)
};

// One entry per id in `segments` (distinct ids). The reduced map (see reduceIdMap) gets one exact
// Euclidean distance transform for all segments at once (squaredDistanceToOtherLabel); per
// segment the cell with the largest distance wins, ties to the cell closest to the segment's
// centroid (reduced cells), then the first in row-major order. That cell's full-res block holds
// at least one pixel of the segment (the cell took its value from one); the anchor is the
// segment's pixel in the block closest to the block centre (ties: row-major first). A visible
// segment that vanished in the reduction (it is never a block's mode) falls back to its first
// full-res pixel met, with depth 0. Throws std::invalid_argument on invalid input.
std::vector<SegmentAnchor> findSegmentAnchors(const IdImage& image, const std::vector<std::uint32_t>& segments,
                                              int reductionFactor);

} // namespace ves
