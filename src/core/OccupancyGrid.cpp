#include "OccupancyGrid.hpp"

#include <algorithm>

namespace ves {

void OccupancyGrid::build(const std::vector<std::uint16_t>& intensity, const std::vector<std::uint16_t>* segments,
                          const glm::ivec3& dims)
{
    m_blockDims = (dims + kBlockVoxels - 1) / kBlockVoxels;
    const std::size_t blocks = static_cast<std::size_t>(m_blockDims.x) * m_blockDims.y * m_blockDims.z;
    m_minIntensity.assign(blocks, 0xffff);
    m_maxIntensity.assign(blocks, 0);
    m_segmentStart.assign(blocks + 1, 0);
    m_segments.clear();
    std::vector<std::uint16_t> present;
    for (int bz = 0; bz < m_blockDims.z; ++bz)
        for (int by = 0; by < m_blockDims.y; ++by)
            for (int bx = 0; bx < m_blockDims.x; ++bx) {
                const std::size_t b =
                    static_cast<std::size_t>(bx) +
                    static_cast<std::size_t>(m_blockDims.x) * (by + static_cast<std::size_t>(m_blockDims.y) * bz);
                const glm::ivec3 lo = glm::max(glm::ivec3(bx, by, bz) * kBlockVoxels - 1, glm::ivec3(0));
                const glm::ivec3 hi = glm::min(glm::ivec3(bx + 1, by + 1, bz + 1) * kBlockVoxels + 1, dims);
                present.clear();
                std::uint16_t mn = 0xffff, mx = 0;
                for (int z = lo.z; z < hi.z; ++z)
                    for (int y = lo.y; y < hi.y; ++y) {
                        const std::size_t row =
                            static_cast<std::size_t>(dims.x) * (y + static_cast<std::size_t>(dims.y) * z);
                        for (int x = lo.x; x < hi.x; ++x) {
                            const std::uint16_t v = intensity[row + static_cast<std::size_t>(x)];
                            mn = std::min(mn, v);
                            mx = std::max(mx, v);
                            if (segments) {
                                const std::uint16_t s = (*segments)[row + static_cast<std::size_t>(x)];
                                if (std::find(present.begin(), present.end(), s) == present.end())
                                    present.push_back(s);
                            }
                        }
                    }
                if (!segments)
                    present.push_back(0);
                m_minIntensity[b] = mn;
                m_maxIntensity[b] = mx;
                m_segments.insert(m_segments.end(), present.begin(), present.end());
                m_segmentStart[b + 1] = static_cast<std::uint32_t>(m_segments.size());
            }
}

std::vector<std::uint8_t> OccupancyGrid::visibleBlocks(const std::vector<float>& tfTexels, int rows, int width) const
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
    std::vector<std::uint8_t> visible(m_minIntensity.size(), 0);
    for (std::size_t b = 0; b < visible.size(); ++b) {
        // Texels the linear TF lookup may touch for intensities in [min, max], one texel of margin.
        const int lo = std::max(0, static_cast<int>(m_minIntensity[b] / 65535.0 * (width - 1)) - 1);
        const int hi = std::min(width - 1, static_cast<int>(m_maxIntensity[b] / 65535.0 * (width - 1)) + 2);
        for (std::uint32_t k = m_segmentStart[b]; k < m_segmentStart[b + 1]; ++k) {
            const int row = std::min<int>(m_segments[k], rows - 1);
            const std::size_t base = static_cast<std::size_t>(row) * (width + 1);
            if (prefix[base + static_cast<std::size_t>(hi) + 1] > prefix[base + static_cast<std::size_t>(lo)]) {
                visible[b] = 255;
                break;
            }
        }
    }
    return visible;
}

double OccupancyGrid::emptyFraction(const std::vector<std::uint8_t>& visible)
{
    if (visible.empty())
        return 0.0;
    return static_cast<double>(std::count(visible.begin(), visible.end(), std::uint8_t(0))) / visible.size();
}

} // namespace ves
