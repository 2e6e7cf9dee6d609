#pragma once
// Smooth segment boundaries (R9): per voxel, the share of its 3x3x3 neighbourhood (binomial
// weights 1-2-1 per axis, about a Gaussian of 0.7 voxel; clamped at the volume's faces) that carries the voxel's own
// label. (A 5x5x5 blur rounded coarse scans more: the phantom at 3 mm was further from the phantom at
// 1 mm, docs/BENCHMARKS.md.) The ray caster blends these shares trilinearly into a segment's membership, which is
// smooth across voxel faces: the surface at membership 0.5 no longer follows the voxel staircase or its terraces. Where
// exactly two labels meet, a voxel's share of the other label is 1 - own share.
//
// The GPU reads one texel of two 32-bit words per voxel (packSmoothLabels, an RG32UI texel of a buffer texture, in
// bricks: SmoothWordOrder::Bricked), in one of two formats (SmoothWordFormat):
// - Compact, for label maps whose dense labels are all below kCompactSmoothLabels (512; every anatomy map we know):
//   one word per voxel, and a texel holds the voxel's word and its +x neighbour's, so that a sample reads its 8
//   corners in 4 fetches (docs/BENCHMARKS.md, section 6). The word: the dense label in bits 0-8; in bits 9-13 a code of
//   the own share, lossless (the share takes 30 values, compactShareCode) with code 31 for the interior flag; in bits
//   14-31 the share differences along x, y, z, 6 bits each, two's complement, in steps of 255/31 (lossy: at most half a
//   step off).
// - Wide, for maps with more labels: two words per voxel. The first: the dense label in bits 0-15, the own share in
//   bits 16-23 and, in bit 24, the interior flag. The second: the share differences, 9 bits each stored + 255 (exact).
// The interior flag: the voxel's 5x5x5 neighbourhood carries one label, so every voxel of its 3x3x3 neighbourhood
// has share 255 and any sample in a cell whose low corner it is has membership exactly 1 in that label (the cell's 8
// corners and their neighbours lie in that 5x5x5). Such samples need one fetch instead of the 4 (compact) or 8 (wide)
// of the trilinear blend, with the same result (on hardware that branches; llvmpipe runs both sides of a branch under
// a mask). The share
// differences: the central differences, along x, y and z, of the share of the voxel's own label over its two axis
// neighbours (after - before, in 1/255 units: integers in -255..255). A sample's membership gradient for a segment is
// the trilinear blend of the 8 corners' differences, negated at corners of another label (where two labels meet, a
// voxel's share of the other label is 1 - its own share, so its difference is the negative): the 8 corner words give
// the surface normal too, instead of 24 more fetches.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace ves {

// Lower bound of a voxel's own share (0.55 of 255): its centre stays inside its own surface.
inline constexpr int kMinOwnShare = 140;
// Bit layout of the packed smooth-label word (shared with shaders/lib/raymarch.glsl).
inline constexpr std::uint32_t kSmoothLabelMask = 0xffffu;
inline constexpr int kSmoothShareShift = 16;
inline constexpr std::uint32_t kSmoothInteriorBit = 1u << 24;
inline constexpr int kSmoothDifferenceBits = 9;     // per axis in the second word, x lowest
inline constexpr int kSmoothDifferenceOffset = 255; // stored value = difference + offset
// The compact word (shared with shaders/lib/raymarch.glsl).
inline constexpr int kCompactSmoothLabels = 512; // dense labels 0..511
inline constexpr std::uint32_t kCompactLabelMask = 0x1ffu;
inline constexpr int kCompactShareShift = 9; // 5-bit share code
inline constexpr std::uint32_t kCompactInteriorCode = 31;
inline constexpr int kCompactDifferenceShift = 14; // then 6 bits per axis, x lowest, two's complement
inline constexpr int kCompactDifferenceBits = 6;
inline constexpr int kCompactDifferenceSteps = 31; // stored = round(difference * 31 / 255), -31..31

// The words' format for a map of dense labels: Compact when every label is below kCompactSmoothLabels.
enum class SmoothWordFormat { Compact, Wide };
SmoothWordFormat smoothWordFormat(const std::vector<std::uint16_t>& labels);

// labels: dense segment index per voxel, x fastest. Result: kMinOwnShare..255 per voxel (255 =
// all own).
std::vector<std::uint8_t> ownLabelShare(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims);

// Per voxel: true when every voxel within `radius` (Chebyshev distance, clamped at the faces)
// has the voxel's own label.
std::vector<bool> uniformNeighbourhood(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims, int radius);

// The GPU's order of the words: bricks of kSmoothBrickVoxels^3 voxels (512 voxels, 4 KB), the
// voxels of a brick x fastest, then the bricks x fastest, the grid padded to whole bricks (padding
// words 0, never read). A sample's 8 corners then mostly lie in one brick, where in x-fastest order
// its two slices lay a whole slice apart: on llvmpipe the smooth frame takes 5-8 % less
// (docs/BENCHMARKS.md, section 6). An index is a sum of one term per axis (smoothBrickTerm), so the
// shader forms the 8 corners' indices from 2 x terms and 4 (y, z) sums, as before.
inline constexpr int kSmoothBrickShift = 3; // shared with shaders/lib/raymarch.glsl
inline constexpr int kSmoothBrickVoxels = 1 << kSmoothBrickShift;
// Bricks along each axis of a grid of `dims` voxels.
glm::ivec3 smoothBrickCounts(const glm::ivec3& dims);
// Voxels the bricked order holds (whole bricks): the words' texel count.
std::uint64_t smoothBrickedVoxelCount(const glm::ivec3& dims);
// Axis `axis`'s term of the bricked index of a voxel at coordinate `v` along it.
std::uint64_t smoothBrickTerm(int axis, int v, const glm::ivec3& dims);
// The bricked index of voxel `v` (0 <= v < dims): the sum of its three terms.
std::uint64_t smoothBrickedIndex(const glm::ivec3& v, const glm::ivec3& dims);
// The order of packSmoothLabels' words: x fastest (the CPU reference: voxel i's words at 2i and 2i + 1 when wide, at i
// when compact) or the GPU's bricks (one RG32UI texel per voxel, at smoothBrickedIndex(v): its two words when wide,
// its word and that of its +x neighbour, clamped at the last x, when compact; padding 0).
enum class SmoothWordOrder { XFastest, Bricked };

// The words the smooth-boundary ray march reads, in `format` and `order`. Written straight into `order`, so that the
// GPU's bricked words need no x-fastest copy beside them (8 bytes per voxel less at the peak). Throws
// std::invalid_argument when the counts disagree or a label does not fit `format`.
std::vector<std::uint32_t> packSmoothLabels(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims,
                                            SmoothWordOrder order, SmoothWordFormat format);

// Words per voxel in the x-fastest order.
inline int smoothWordsPerVoxel(SmoothWordFormat format)
{
    return format == SmoothWordFormat::Compact ? 1 : 2;
}

// The compact share code of a share that ownLabelShare gives (kMinOwnShare..255), 0..29: lossless. Throws
// std::invalid_argument for any other value.
std::uint32_t compactShareCode(int share);
// The share (kMinOwnShare..255) of a code; the interior code gives 255. Integer arithmetic the shader repeats.
inline int compactShare(std::uint32_t code)
{
    const int share = ((static_cast<int>(code) + 35) * 255 + 32) >> 6; // round((code + 35) * 255 / 64)
    return share < kMinOwnShare ? kMinOwnShare : (share > 255 ? 255 : share);
}

// One voxel's words decoded, whichever the format: what the shader's accessors give.
struct SmoothVoxel {
    int label = 0;
    int share = 255; // kMinOwnShare..255
    bool interior = false;
    glm::dvec3 difference{0.0}; // own-share differences, 1/255 units
};
// `words` points at the voxel's smoothWordsPerVoxel(format) words.
SmoothVoxel decodeSmoothVoxel(const std::uint32_t* words, SmoothWordFormat format);
// The label alone, from a voxel's first word (what the segment choice reads, 64 times per sample).
inline int smoothWordLabel(std::uint32_t firstWord, SmoothWordFormat format)
{
    return static_cast<int>(firstWord & (format == SmoothWordFormat::Compact ? kCompactLabelMask : kSmoothLabelMask));
}

// The own-share difference along `axis` (0..2) held in a second word, in 1/255 units.
inline int smoothShareDifference(std::uint32_t differenceWord, int axis)
{
    return static_cast<int>((differenceWord >> (kSmoothDifferenceBits * axis)) & ((1u << kSmoothDifferenceBits) - 1u)) -
           kSmoothDifferenceOffset;
}

} // namespace ves
