#pragma once
// Smooth segment boundaries (R9): per voxel, the share of its 3x3x3 neighbourhood (binomial
// weights 1-2-1 per axis, about a Gaussian of 0.7 voxel; clamped at the volume's faces) that carries the voxel's own
// label. (A 5x5x5 blur rounded coarse scans more: the phantom at 3 mm was further from the phantom at
// 1 mm, docs/BENCHMARKS.md.) The ray caster blends these shares trilinearly into a segment's membership, which is
// smooth across voxel faces: the surface at membership 0.5 no longer follows the voxel staircase or its terraces. Where
// exactly two labels meet, a voxel's share of the other label is 1 - own share.
//
// The GPU reads two 32-bit words per voxel (packSmoothLabels, an RG32UI texel of a buffer texture, in
// bricks: SmoothWordOrder::Bricked). The first: the dense label in bits 0-15, the own share in bits 16-23 and, in bit
// 24, an interior flag: the voxel's 5x5x5 neighbourhood carries one label, so every voxel of its 3x3x3 neighbourhood
// has share 255 and any sample in a cell whose low corner it is has membership exactly 1 in that label (the cell's 8
// corners and their neighbours lie in that 5x5x5). Such samples need one fetch instead of the 8 of the trilinear blend,
// with the same result (on hardware that branches; llvmpipe runs both sides of a branch under a mask, so there the
// saving is the second word's). The second word: the central differences, along x, y and z, of the share of the voxel's
// own label over its two axis neighbours (after - before, in 1/255 units: exact integers in -255..255), 9 bits each
// stored + 255. A sample's membership gradient for a segment is the trilinear blend of the 8 corners' differences,
// negated at corners of another label (where two labels meet, a voxel's share of the other label is 1 - its own share,
// so its difference is the negative): the 8 fetches of the membership give the surface normal too, instead of 24 more.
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
// The order of packSmoothLabels' words: x fastest (voxel i at 2i and 2i + 1; the CPU reference) or
// the GPU's bricks (voxel v at 2 smoothBrickedIndex(v) and the next; padding words 0).
enum class SmoothWordOrder { XFastest, Bricked };

// The words the smooth-boundary ray march reads, two per voxel, interleaved: label | share << 16 |
// interior bit, then the own-share differences. Written straight into `order`, so that the GPU's
// bricked words need no x-fastest copy beside them (8 bytes per voxel less at the peak).
std::vector<std::uint32_t> packSmoothLabels(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims,
                                            SmoothWordOrder order = SmoothWordOrder::XFastest);

// The own-share difference along `axis` (0..2) held in a second word, in 1/255 units.
inline int smoothShareDifference(std::uint32_t differenceWord, int axis)
{
    return static_cast<int>((differenceWord >> (kSmoothDifferenceBits * axis)) & ((1u << kSmoothDifferenceBits) - 1u)) -
           kSmoothDifferenceOffset;
}

} // namespace ves
