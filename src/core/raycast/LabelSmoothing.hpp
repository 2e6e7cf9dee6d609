#pragma once
// Smooth segment boundaries (R9): per voxel, the share of its 3x3x3 neighbourhood (binomial
// weights 1-2-1 per axis, about a Gaussian of 0.7 voxel; clamped at the volume's faces) that carries the voxel's own
// label. (A 5x5x5 blur rounded coarse scans more: the phantom at 3 mm was further from the phantom at
// 1 mm, docs/BENCHMARKS.md.) The ray caster blends these shares trilinearly into a segment's membership, which is
// smooth across voxel faces: the surface at membership 0.5 no longer follows the voxel staircase or its terraces. Where
// exactly two labels meet, a voxel's share of the other label is 1 - own share.
//
// The GPU reads one 32-bit word per voxel (packSmoothLabels): the dense label in bits 0-15, the own
// share in bits 16-23 and, in bit 24, an interior flag: the voxel's 5x5x5 neighbourhood carries one
// label, so every voxel of its 3x3x3 neighbourhood has share 255 and any sample whose nearest voxel
// it is has membership exactly 1 in that label. Such samples take one fetch instead of the 8 of the
// trilinear blend, with the same result.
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

// labels: dense segment index per voxel, x fastest. Result: kMinOwnShare..255 per voxel (255 =
// all own).
std::vector<std::uint8_t> ownLabelShare(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims);

// Per voxel: true when every voxel within `radius` (Chebyshev distance, clamped at the faces)
// has the voxel's own label.
std::vector<bool> uniformNeighbourhood(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims, int radius);

// The words the smooth-boundary ray march reads: label | share << 16 | interior bit.
std::vector<std::uint32_t> packSmoothLabels(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims);

} // namespace ves
