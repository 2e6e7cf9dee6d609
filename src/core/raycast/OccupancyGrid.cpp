#include "core/raycast/OccupancyGrid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/raycast/BoxFilter.hpp"
#include "core/util/ParallelFor.hpp"

namespace ves {

void OccupancyGrid::build(const std::vector<std::uint16_t>& intensity, const std::vector<std::uint16_t>* segments,
                          const glm::ivec3& dims)
{
    // Per voxel, the length of its central-difference vector (clamped at the faces) in uint16
    // units. Trilinear interpolation uses the same weights for every component, so the central
    // difference at a sample is a convex combination of these vectors at its cell's 8 corners,
    // and no longer than the longest. The corners lie within one voxel of the sample's nearest
    // voxel, so after a 3x3x3 max filter a voxel holds a bound for every sample it is nearest
    // to; the same filter on the intensity bounds the interpolated intensity.
    std::vector<float> difference(intensity.size());
    const std::size_t nx = static_cast<std::size_t>(dims.x);
    const std::size_t planeSize = nx * static_cast<std::size_t>(dims.y);
    parallelFor(0, dims.z, [&](int z0, int z1) {
        for (int z = z0; z < z1; ++z)
            for (int y = 0; y < dims.y; ++y) {
                const std::size_t row = planeSize * static_cast<std::size_t>(z) + nx * static_cast<std::size_t>(y);
                const std::uint16_t* at = intensity.data() + row;
                // The neighbouring rows, clamped at the faces.
                const std::uint16_t* yLow = at - (y > 0 ? nx : 0);
                const std::uint16_t* yHigh = at + (y + 1 < dims.y ? nx : 0);
                const std::uint16_t* zLow = at - (z > 0 ? planeSize : 0);
                const std::uint16_t* zHigh = at + (z + 1 < dims.z ? planeSize : 0);
                for (int x = 0; x < dims.x; ++x) {
                    const int xLow = std::max(x - 1, 0), xHigh = std::min(x + 1, dims.x - 1);
                    const float dx = float(at[xHigh]) - float(at[xLow]);
                    const float dy = float(yHigh[x]) - float(yLow[x]);
                    const float dz = float(zHigh[x]) - float(zLow[x]);
                    difference[row + static_cast<std::size_t>(x)] = std::sqrt(dx * dx + dy * dy + dz * dz);
                }
            }
    });
    boxfilter::filterInPlace(difference, dims, 1, boxfilter::Max<float>{});
    std::vector<std::uint16_t> nearMax = intensity;
    boxfilter::filterInPlace(nearMax, dims, 1, boxfilter::Max<std::uint16_t>{});

    m_blockDims = (dims + kBlockVoxels - 1) / kBlockVoxels;
    const std::size_t blocks = static_cast<std::size_t>(m_blockDims.x) * m_blockDims.y * m_blockDims.z;
    m_minIntensity.assign(blocks, 0xffff);
    m_maxIntensity.assign(blocks, 0);
    m_segmentStart.assign(blocks + 1, 0);
    // One layer of blocks (fixed bz) per task; the layers' lists are joined in order afterwards, so
    // the result does not depend on the threads.
    struct Layer {
        std::vector<std::uint16_t> segments, maxIntensity;
        std::vector<float> maxDifference;
        std::vector<std::uint32_t> countPerBlock;
    };
    std::vector<Layer> layers(static_cast<std::size_t>(m_blockDims.z));
    parallelFor(0, m_blockDims.z, [&](int bz0, int bz1) {
        for (int bz = bz0; bz < bz1; ++bz) {
            Layer& layer = layers[static_cast<std::size_t>(bz)];
            for (int by = 0; by < m_blockDims.y; ++by)
                for (int bx = 0; bx < m_blockDims.x; ++bx) {
                    const std::size_t b =
                        static_cast<std::size_t>(bx) +
                        static_cast<std::size_t>(m_blockDims.x) * (by + static_cast<std::size_t>(m_blockDims.y) * bz);
                    const glm::ivec3 lo = glm::max(glm::ivec3(bx, by, bz) * kBlockVoxels - 1, glm::ivec3(0));
                    const glm::ivec3 hi = glm::min(glm::ivec3(bx + 1, by + 1, bz + 1) * kBlockVoxels + 1, dims);
                    const std::size_t firstSegment = layer.segments.size();
                    std::uint16_t mn = 0xffff, mx = 0;
                    for (int z = lo.z; z < hi.z; ++z)
                        for (int y = lo.y; y < hi.y; ++y) {
                            const std::size_t row = nx * (y + static_cast<std::size_t>(dims.y) * z);
                            for (int x = lo.x; x < hi.x; ++x) {
                                const std::size_t i = row + static_cast<std::size_t>(x);
                                mn = std::min(mn, intensity[i]);
                                mx = std::max(mx, intensity[i]);
                                const std::uint16_t s = segments ? (*segments)[i] : 0;
                                std::size_t k = firstSegment;
                                while (k < layer.segments.size() && layer.segments[k] != s)
                                    ++k;
                                if (k == layer.segments.size()) {
                                    layer.segments.push_back(s);
                                    layer.maxIntensity.push_back(nearMax[i]);
                                    layer.maxDifference.push_back(difference[i]);
                                } else {
                                    layer.maxIntensity[k] = std::max(layer.maxIntensity[k], nearMax[i]);
                                    layer.maxDifference[k] = std::max(layer.maxDifference[k], difference[i]);
                                }
                            }
                        }
                    m_minIntensity[b] = mn;
                    m_maxIntensity[b] = mx;
                    layer.countPerBlock.push_back(static_cast<std::uint32_t>(layer.segments.size() - firstSegment));
                }
        }
    });
    m_segments.clear();
    m_segmentMaxIntensity.clear();
    m_segmentMaxDifference.clear();
    std::size_t b = 0;
    for (const Layer& layer : layers) {
        m_segments.insert(m_segments.end(), layer.segments.begin(), layer.segments.end());
        m_segmentMaxIntensity.insert(m_segmentMaxIntensity.end(), layer.maxIntensity.begin(), layer.maxIntensity.end());
        m_segmentMaxDifference.insert(m_segmentMaxDifference.end(), layer.maxDifference.begin(),
                                      layer.maxDifference.end());
        for (const std::uint32_t count : layer.countPerBlock) {
            m_segmentStart[b + 1] = m_segmentStart[b] + count;
            ++b;
        }
    }
}

std::vector<std::uint32_t> OccupancyGrid::opacityPrefix(const std::vector<float>& tfTexels, int rows, int width)
{
    // Per row, the number of texels with non-zero opacity up to each texel (prefix counts).
    std::vector<std::uint32_t> prefix(static_cast<std::size_t>(rows) * (width + 1), 0);
    for (int r = 0; r < rows; ++r)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = static_cast<std::size_t>(r) * (width + 1) + static_cast<std::size_t>(x);
            prefix[i + 1] =
                prefix[i] +
                (tfTexels[(static_cast<std::size_t>(r) * width + static_cast<std::size_t>(x)) * 4 + 3] > 0.0f);
        }
    return prefix;
}

template <typename F>
void OccupancyGrid::forVisibleSegments(std::size_t b, const std::vector<std::uint32_t>& prefix, int rows, int width,
                                       const std::vector<std::uint32_t>& segmentRows, F&& f) const
{
    // Texels the linear TF lookup may touch for intensities in [min, max], one texel of margin.
    const int lo = std::max(0, static_cast<int>(m_minIntensity[b] / 65535.0 * (width - 1)) - 1);
    const int hi = std::min(width - 1, static_cast<int>(m_maxIntensity[b] / 65535.0 * (width - 1)) + 2);
    for (std::uint32_t k = m_segmentStart[b]; k < m_segmentStart[b + 1]; ++k) {
        const std::uint32_t segment = m_segments[k];
        const std::uint32_t mapped =
            segmentRows.empty() ? segment : segmentRows[std::min<std::size_t>(segment, segmentRows.size() - 1)];
        const int row = static_cast<int>(std::min<std::uint32_t>(mapped, static_cast<std::uint32_t>(rows - 1)));
        const std::size_t base = static_cast<std::size_t>(row) * (width + 1);
        if (prefix[base + static_cast<std::size_t>(hi) + 1] > prefix[base + static_cast<std::size_t>(lo)])
            if (!f(k))
                return;
    }
}

std::vector<std::uint8_t> OccupancyGrid::visibleBlocks(const std::vector<float>& tfTexels, int rows, int width,
                                                       const std::vector<std::uint32_t>& segmentRows) const
{
    const std::vector<std::uint32_t> prefix = opacityPrefix(tfTexels, rows, width);
    std::vector<std::uint8_t> visible(m_minIntensity.size(), 0);
    for (std::size_t b = 0; b < visible.size(); ++b)
        forVisibleSegments(b, prefix, rows, width, segmentRows, [&](std::uint32_t) {
            visible[b] = 255;
            return false;
        });
    return visible;
}

std::vector<float> OccupancyGrid::importanceBounds(const std::vector<float>& tfTexels, int rows, int width,
                                                   const ImportanceMeasureBound& measure,
                                                   const std::vector<std::uint32_t>& segmentRows) const
{
    const std::vector<std::uint32_t> prefix = opacityPrefix(tfTexels, rows, width);
    std::vector<float> bounds(m_minIntensity.size(), 0.0f);
    for (std::size_t b = 0; b < bounds.size(); ++b) {
        double bound = -HUGE_VAL;
        forVisibleSegments(b, prefix, rows, width, segmentRows, [&](std::uint32_t k) {
            const std::size_t segment = m_segments[k];
            const double gradient =
                std::isfinite(measure.gradientPerDifference)
                    ? std::min(1.0, measure.gradientPerDifference * (m_segmentMaxDifference[k] / 65535.0))
                    : 1.0;
            double segmentBound =
                measure.intensityWeight * (m_segmentMaxIntensity[k] / 65535.0) + measure.gradientWeight * gradient +
                measure.silhouetteWeight * measure.silhouetteViewFactor * std::pow(gradient, measure.silhouetteP);
            if (measure.segmentWeight > 0.0)
                segmentBound += measure.segmentWeight *
                                (segment < measure.segmentImportance.size() ? measure.segmentImportance[segment] : 0.0);
            bound = std::max(bound, segmentBound);
            return true;
        });
        // Round up so that the float the shader compares with is still a bound.
        if (bound > -HUGE_VAL)
            bounds[b] = std::nextafter(static_cast<float>(bound), HUGE_VALF);
    }
    return bounds;
}

std::vector<std::uint8_t> OccupancyGrid::emptyReach(const std::vector<std::uint8_t>& visible,
                                                    const glm::ivec3& blockDims)
{
    // The chessboard distance transform in two raster passes (Rosenfeld and Pfaltz): forwards, each block takes one
    // more than the least of its 13 neighbours already visited; backwards, likewise with the other 13. With unit
    // steps to all 26 neighbours this is exact for the chessboard metric.
    const int nx = blockDims.x, ny = blockDims.y, nz = blockDims.z;
    std::vector<std::uint8_t> reach(visible.size());
    for (std::size_t i = 0; i < visible.size(); ++i)
        reach[i] = visible[i] ? 0 : kMaxReach;
    const auto at = [&](int x, int y, int z) -> std::uint8_t& {
        return reach[static_cast<std::size_t>(x) +
                     static_cast<std::size_t>(nx) * (static_cast<std::size_t>(y) + static_cast<std::size_t>(ny) * z)];
    };
    const auto relax = [&](int x, int y, int z, int sign) {
        std::uint8_t& r = at(x, y, z);
        if (r == 0)
            return;
        int best = r;
        // The 13 neighbours that precede (x, y, z) in the pass's order: the previous plane's 9, the previous row's 3
        // and the previous block.
        for (int dz = 0; dz <= 1; ++dz)
            for (int dy = dz ? -1 : 0; dy <= 1; ++dy)
                for (int dx = (dz || dy) ? -1 : 1; dx <= 1; ++dx) {
                    const int qx = x - sign * dx, qy = y - sign * dy, qz = z - sign * dz;
                    if (qx < 0 || qy < 0 || qz < 0 || qx >= nx || qy >= ny || qz >= nz)
                        continue;
                    best = std::min(best, at(qx, qy, qz) + 1);
                }
        r = static_cast<std::uint8_t>(std::min(best, kMaxReach));
    };
    for (int z = 0; z < nz; ++z)
        for (int y = 0; y < ny; ++y)
            for (int x = 0; x < nx; ++x)
                relax(x, y, z, 1);
    for (int z = nz - 1; z >= 0; --z)
        for (int y = ny - 1; y >= 0; --y)
            for (int x = nx - 1; x >= 0; --x)
                relax(x, y, z, -1);
    return reach;
}

double OccupancyGrid::emptyFraction(const std::vector<std::uint8_t>& visible)
{
    if (visible.empty())
        return 0.0;
    return static_cast<double>(std::count(visible.begin(), visible.end(), std::uint8_t(0))) / visible.size();
}

} // namespace ves
