#pragma once
// The reduced copy of an ID image that anchors are searched on, plus the full-resolution pixel
// counts of the requested segments (gathered in the same pass over the full-res pixels).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/labels/IdImage.hpp"

namespace ves {

struct ReducedIdMap {
    int factor = 1;            // full-res px per reduced cell along x and y
    int width = 0, height = 0; // ceil(full size / factor), reduced cells
    // Per reduced cell: the index into the requested segment list, or kOtherTissue / kBackground.
    // Only equality matters to the distance transform, so every unrequested id is folded into
    // kOtherTissue (it differs from every requested segment either way).
    std::vector<std::uint32_t> cells;
    std::vector<std::int64_t> areaPx;     // per requested segment, full-res pixel count
    std::vector<glm::ivec2> firstPixelPx; // per requested segment, some full-res pixel of it (the
                                          // first one the scan met), valid when areaPx > 0

    static constexpr std::uint32_t kOtherTissue = 0xfffffffeu;
    static constexpr std::uint32_t kBackground = 0xffffffffu;
};

// Each reduced cell covers the full-res block [cx * f, cx * f + f) x [cy * f, cy * f + f) (clipped
// at the image border). Its value is the mode of the block's FOREGROUND pixels (ties go to the
// first in row-major order), so a cell is foreground when any of its pixels is, and a segment
// keeps cells wherever it is the most frequent, which keeps e.g. a 1-px line (it ties with its
// neighbour in 2 x 2 blocks and wins where it comes first). `segments` lists the requested ids
// (distinct). factor >= 1 (1 copies the image). Throws std::invalid_argument on invalid input.
ReducedIdMap reduceIdMap(const IdImage& image, const std::vector<std::uint32_t>& segments, int factor);

} // namespace ves
