#include "core/labels/SegmentAnchors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/labels/DistanceTransform.hpp"
#include "core/labels/IdMapReduction.hpp"

namespace ves {

std::vector<SegmentAnchor> findSegmentAnchors(const IdImage& image, const std::vector<std::uint32_t>& segments,
                                              int reductionFactor)
{
    const ReducedIdMap map = reduceIdMap(image, segments, reductionFactor);
    const std::size_t n = segments.size();
    const std::size_t mw = static_cast<std::size_t>(map.width);
    std::vector<SegmentAnchor> anchors(n);

    // Centroids in reduced cells (cell centres), for the tie-break.
    std::vector<glm::dvec2> sum(n, glm::dvec2(0.0));
    std::vector<std::int64_t> cellCount(n, 0);
    for (int cy = 0; cy < map.height; ++cy)
        for (int cx = 0; cx < map.width; ++cx) {
            const std::uint32_t v = map.cells[static_cast<std::size_t>(cy) * mw + static_cast<std::size_t>(cx)];
            if (v < n) {
                sum[v] += glm::dvec2(cx, cy);
                ++cellCount[v];
            }
        }
    // Only requested segments (dense values < n) are measured; tissue and background are skipped.
    const std::vector<std::uint32_t> dist2 =
        squaredDistanceToOtherLabel(map.cells, map.width, map.height, static_cast<std::uint32_t>(n));
    std::vector<std::uint32_t> bestDist2(n, 0);
    std::vector<double> bestCentroidDist2(n, std::numeric_limits<double>::infinity());
    std::vector<glm::ivec2> bestCell(n, glm::ivec2(-1));
    for (int cy = 0; cy < map.height; ++cy)
        for (int cx = 0; cx < map.width; ++cx) {
            const std::size_t i = static_cast<std::size_t>(cy) * mw + static_cast<std::size_t>(cx);
            const std::uint32_t v = map.cells[i];
            if (v >= n || dist2[i] < bestDist2[v])
                continue;
            const glm::dvec2 c = sum[v] / static_cast<double>(cellCount[v]);
            const double toCentroid2 = (cx - c.x) * (cx - c.x) + (cy - c.y) * (cy - c.y);
            if (dist2[i] > bestDist2[v] || toCentroid2 < bestCentroidDist2[v]) {
                bestDist2[v] = dist2[i];
                bestCentroidDist2[v] = toCentroid2;
                bestCell[v] = {cx, cy};
            }
        }

    const int f = map.factor;
    for (std::size_t s = 0; s < n; ++s) {
        SegmentAnchor& a = anchors[s];
        a.areaPx = map.areaPx[s];
        if (a.areaPx == 0)
            continue;
        a.valid = true;
        a.anchorPixel = map.firstPixelPx[s];
        if (bestCell[s].x < 0)
            continue; // vanished in the reduction: first pixel met, depth 0
        const int x0 = bestCell[s].x * f, y0 = bestCell[s].y * f;
        const int x1 = std::min(image.width, x0 + f), y1 = std::min(image.height, y0 + f);
        const double midX = 0.5 * (x0 + x1) - 0.5, midY = 0.5 * (y0 + y1) - 0.5; // block centre, pixel index
        double best = std::numeric_limits<double>::infinity();
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                const double d2 = (x - midX) * (x - midX) + (y - midY) * (y - midY);
                if (d2 < best && inSegment(image, x, y, segments[s])) {
                    best = d2;
                    a.anchorPixel = {x, y};
                }
            }
        a.depthPx = std::sqrt(static_cast<double>(bestDist2[s])) * f;
    }
    return anchors;
}

} // namespace ves
