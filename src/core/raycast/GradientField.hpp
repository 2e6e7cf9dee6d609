#pragma once
// The CT's gradient as the GPU samples it: per voxel, the central differences of the normalized
// intensity along x, y and z (v[i+1] - v[i-1], the neighbours clamped to the volume), kept as
// signed normalized 16-bit integers (k / 32767 in [-1, 1]). Sampled with
// trilinear filtering they give exactly the central difference of the trilinear field at p plus
// and minus one voxel, T(p + e) - T(p - e): both blend the same differences with the same weights
// (the gradient estimator of docs/RENDERING.md), away from the outer half voxel, where the
// shifted samples would clamp differently. One filtered fetch instead of six.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace ves {

// Three int16 per voxel (x fastest, then the x, y, z differences). `intensity` holds the
// normalized CT in uint16 units (0..65535), dims.x * dims.y * dims.z of them; throws
// std::invalid_argument otherwise.
std::vector<std::int16_t> packCentralDifferences(const std::vector<std::uint16_t>& intensity, const glm::ivec3& dims);

// A packed difference as the GPU reads it (normalized intensity units, -1..1).
inline double centralDifferenceValue(std::int16_t packed)
{
    const double v = static_cast<double>(packed) / 32767.0;
    return v < -1.0 ? -1.0 : v;
}

// The renderer's CT texture (RGBA16, one texel per voxel, read by one filtered fetch): the packed differences + this
// offset in x, y, z (0..65534; the shader maps t back as t * 65535 / 32767 - kCtTexelDifferenceOffset / 32767, an
// affine map that commutes with the filter) and the normalized CT in w. Shared with shaders/lib/raymarch.glsl.
inline constexpr int kCtTexelDifferenceOffset = 32768;

// The CT texels of planes [firstPlane, firstPlane + planes) into `texels` (4 uint16 per voxel, x fastest), from the
// normalized CT and its packCentralDifferences; `texels` must hold them.
void packCtTexels(const std::vector<std::uint16_t>& intensity, const std::vector<std::int16_t>& differences,
                  const glm::ivec3& dims, int firstPlane, int planes, std::vector<std::uint16_t>& texels);

} // namespace ves
