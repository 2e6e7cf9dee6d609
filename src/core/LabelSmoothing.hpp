#pragma once
// Smooth segment boundaries (R9): per voxel, the share of its 5x5x5 neighbourhood (binomial
// weights 1-4-6-4-1 per axis, about a Gaussian of 1 voxel; clamped at the volume's faces) that carries the voxel's own
// label. The ray caster blends these shares trilinearly into a segment's membership, which is smooth across voxel
// faces: the surface at membership 0.5 no longer follows the voxel staircase or its terraces. Where exactly two labels
// meet, a voxel's share of the other label is 1 - own share.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace ves {

// Lower bound of a voxel's own share (0.55 of 255): its centre stays inside its own surface.
inline constexpr int kMinOwnShare = 140;

// labels: dense segment index per voxel, x fastest. Result: kMinOwnShare..255 per voxel (255 =
// all own).
std::vector<std::uint8_t> ownLabelShare(const std::vector<std::uint16_t>& labels, const glm::ivec3& dims);

} // namespace ves
