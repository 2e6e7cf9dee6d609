#pragma once
// Block occupancy for empty-space skipping (R6). The volume is cut into blocks of kBlockVoxels^3
// voxels; for each block we keep the range of normalized intensities and the segments present,
// both including a one-voxel border (trilinear samples and nearest labels near a block face
// read the neighbours). Given the current TF table (which already holds segment visibility:
// hidden segments have all-zero opacity), a block is empty when no segment in it has a non-zero
// opacity anywhere in its intensity range; the ray caster jumps over empty blocks. Because such
// blocks only hold samples of opacity 0, skipping them changes no pixel.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace ves {

class OccupancyGrid {
public:
    static constexpr int kBlockVoxels = 8;

    // intensity: normalized uint16 per voxel; segments: dense segment index per voxel or nullptr.
    void build(const std::vector<std::uint16_t>& intensity, const std::vector<std::uint16_t>* segments,
               const glm::ivec3& dims);
    const glm::ivec3& blockDims() const { return m_blockDims; }

    // One byte per block (x fastest): 255 = may contain visible samples, 0 = empty. `tfTexels` is
    // RGBA per texel, `rows` rows of `width` texels over the normalized intensity range.
    std::vector<std::uint8_t> visibleBlocks(const std::vector<float>& tfTexels, int rows, int width) const;
    // Fraction of blocks that are empty under the given TFs (for reports and tests).
    static double emptyFraction(const std::vector<std::uint8_t>& visible);

private:
    glm::ivec3 m_blockDims{0};
    std::vector<std::uint16_t> m_minIntensity, m_maxIntensity;
    std::vector<std::uint32_t> m_segmentStart; // block b's segments: m_segments[start[b] .. start[b+1])
    std::vector<std::uint16_t> m_segments;
};

} // namespace ves
