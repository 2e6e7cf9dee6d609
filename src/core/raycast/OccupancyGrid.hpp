#pragma once
// Block occupancy for empty-space skipping (R6). The volume is cut into blocks of kBlockVoxels^3
// voxels; for each block we keep the range of normalized intensities and the segments present,
// both including a one-voxel border (trilinear samples and nearest labels near a block face
// read the neighbours). Given the current TF table (which already holds segment visibility:
// hidden segments have all-zero opacity), a block is empty when no segment in it has a non-zero
// opacity anywhere in its intensity range; the ray caster jumps over empty blocks. Because such
// blocks only hold samples of opacity 0, skipping them changes no pixel.
//
// For importance-aware composition the grid also bounds, per block, the importance measure of
// any visible sample in it (importanceBounds), so a ray whose accumulated importance already
// reaches that bound can skip the block (see shaders/lib/raymarch.glsl for why that is correct).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace ves {

// What the importance measure of a sample is made of (docs/RENDERING.md, "Importance-aware composition"), without the
// global and focus factors, which the shader applies per ray.
struct ImportanceMeasureBound {
    double intensityWeight = 0.0, gradientWeight = 0.0, silhouetteWeight = 0.0, segmentWeight = 0.0;
    double silhouetteP = 1.0;
    // The largest view factor of the silhouetteness, smoothstep(s1, s2, 1 - |V.N|) over every V and N: its value at
    // V.N = 0 (silhouetteViewFactor in core/raycast/TfTable.hpp); 1 bounds it for any s1, s2.
    double silhouetteViewFactor = 1.0;
    std::vector<double> segmentImportance; // per segment; hidden segments 0
    // Normalized gradient magnitude |g| (clamped to 1 in the shader) per normalized-intensity unit
    // of central difference along a voxel axis: |g| <= gradientPerDifference * |(dx, dy, dz)|.
    // Infinity (or smooth boundaries, where normals come from the label membership) bounds |g| by 1.
    double gradientPerDifference = 0.0;
    bool operator==(const ImportanceMeasureBound&) const = default;
};

class OccupancyGrid {
public:
    static constexpr int kBlockVoxels = 4;

    // intensity: normalized uint16 per voxel; segments: dense segment index per voxel or nullptr.
    void build(const std::vector<std::uint16_t>& intensity, const std::vector<std::uint16_t>* segments,
               const glm::ivec3& dims);
    const glm::ivec3& blockDims() const { return m_blockDims; }

    // One byte per block (x fastest): 255 = may contain visible samples, 0 = empty. `tfTexels` is
    // RGBA per texel, `rows` rows of `width` texels over the normalized intensity range;
    // `segmentRows[s]` is segment s's row (TfTable::segmentRows), none = row s. A segment beyond
    // the list (or the rows) takes the last one, as the shader clamps it.
    std::vector<std::uint8_t> visibleBlocks(const std::vector<float>& tfTexels, int rows, int width,
                                            const std::vector<std::uint32_t>& segmentRows = {}) const;
    // Per block (x fastest): no visible sample in the block has an importance measure above this
    // (a lower bound of the measure's range is not needed: weights are >= 0). Empty blocks get 0.
    std::vector<float> importanceBounds(const std::vector<float>& tfTexels, int rows, int width,
                                        const ImportanceMeasureBound& measure,
                                        const std::vector<std::uint32_t>& segmentRows = {}) const;
    // The reach of empty-space leaping, per block (x fastest) of the grid `blockDims`, from visibleBlocks' bytes: 0 at
    // a block that may hold visible samples; elsewhere the chessboard distance in blocks to the nearest such block, at
    // most kMaxReach (also where no block is visible). A ray in a block of reach k can leave the cube of 2k - 1 blocks
    // per axis around it in one step: every block in it is empty.
    static constexpr int kMaxReach = 255;
    static std::vector<std::uint8_t> emptyReach(const std::vector<std::uint8_t>& visible, const glm::ivec3& blockDims);
    // Fraction of blocks that are empty under the given TFs (for reports and tests).
    static double emptyFraction(const std::vector<std::uint8_t>& visible);

private:
    glm::ivec3 m_blockDims{0};
    // Calls f(k) for the segments of block b visible under the TFs (their row has a non-zero
    // opacity in the block's intensity range), k their index into m_segments; stops when f is false.
    template <typename F>
    void forVisibleSegments(std::size_t b, const std::vector<std::uint32_t>& prefix, int rows, int width,
                            const std::vector<std::uint32_t>& segmentRows, F&& f) const;
    static std::vector<std::uint32_t> opacityPrefix(const std::vector<float>& tfTexels, int rows, int width);

    std::vector<std::uint16_t> m_minIntensity, m_maxIntensity;
    // Per entry of m_segments: over that segment's voxels in the block and its border, the largest
    // intensity and central-difference length (uint16 units) of any sample nearest to them.
    std::vector<std::uint16_t> m_segmentMaxIntensity;
    std::vector<float> m_segmentMaxDifference;
    std::vector<std::uint32_t> m_segmentStart; // block b's segments: m_segments[start[b] .. start[b+1])
    std::vector<std::uint16_t> m_segments;
};

} // namespace ves
