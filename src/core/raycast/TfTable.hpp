#pragma once
// What the ray caster samples, computed on the CPU so that the GPU renderer and the CPU reference
// use the very same numbers: the TF table (TF rows, opacity corrected for the step in double, then
// stored as float like the RGBA32F texture, and per segment its row) and the importance bound of a
// frame.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/model/Scene.hpp"
#include "core/raycast/OccupancyGrid.hpp"
#include "core/raycast/ShaderVariant.hpp"

namespace ves {

// CT values are stored on the GPU normalized over this HU range, which is also the TF domain.
inline constexpr double kTfMinHu = -1024.0;
inline constexpr double kTfMaxHu = 3071.0;
inline constexpr int kTfWidth = 1024; // texels per TF row
// Up to this many segments every segment has a row of its own, exactly as sampled from its TF
// (colour included). Beyond it the table is compact: segments with the same opacity curve and a
// colour that does not depend on HU share one row and carry their colour in their segment entry,
// so a map of 65535 labels at a handful of opacities needs a handful of rows (docs/RENDERING.md).
inline constexpr std::size_t kTfMaxOwnRowSegments = 256;
// Rows per layer of the TF array texture at most (32 MiB a layer). OpenGL 4.5 guarantees 16384
// texels per dimension and 2048 layers, so the table holds any 65536 rows on any conforming driver.
inline constexpr int kTfMaxRowsPerLayer = 2048;

// The TF table the ray caster classifies samples with (classify() in shaders/lib/raymarch.glsl;
// its CPU twin classifySample below serves the reference renderer). Rows of kTfWidth RGBA texels over the normalized
// intensity range: colour (not premultiplied) and the opacity of one step. Row r lies in layer r / rowsPerLayer at y =
// r % rowsPerLayer of a 2D array texture of `layers` layers.
struct TfTable {
    // Per segment: rgb the segment's colour, which replaces the row's (which then holds rgb 0),
    // or r = -1 when the colour comes from the row; a = the segment's row (an integer, exact in
    // float below 2^24).
    std::vector<glm::vec4> segments;
    int rows = 0; // distinct rows in use
    int rowsPerLayer = 1, layers = 1;
    // layers * rowsPerLayer rows of kTfWidth * 4 floats, row r at r * kTfWidth * 4; rows >= `rows`
    // (padding of the last layer) are zero.
    std::vector<float> texels;

    std::size_t rowOf(std::size_t segment) const { return static_cast<std::size_t>(segments[segment].a); }
    // Per segment its row, for OccupancyGrid.
    std::vector<std::uint32_t> segmentRows() const;
    // Bytes the GPU holds for the table: the RGBA32F rows and the RGBA32F segment entries.
    std::size_t bytes() const { return (texels.size() + segments.size() * 4) * sizeof(float); }
    bool operator==(const TfTable&) const = default;
};

// The table of max(1, segments) segments for steps of `stepMm`. `maxOwnRowSegments` and
// `maxRowsPerLayer` are parameters for tests (compact and multi-layer tables on small scenes).
TfTable buildTfTable(const Scene& scene, double stepMm, std::size_t maxOwnRowSegments = kTfMaxOwnRowSegments,
                     int maxRowsPerLayer = kTfMaxRowsPerLayer);

// GL's linear filter along one axis of n texels for coordinate u (texel centres at (i + 0.5) / n,
// clamp-to-edge): the two texels and the weight of the second.
struct LinearTaps {
    int i0, i1;
    double weight;
};
LinearTaps linearTaps(double u, int n);

// The C++ twin of classify() in shaders/lib/raymarch.glsl, in double: the segment's entry (the
// segment clamped to the table), texture(u_tf, vec3(tfX, (rowInLayer + 0.5) / rowsPerLayer,
// layer)) with GL_LINEAR and GL_CLAMP_TO_EDGE at tfX = (intensity * (kTfWidth - 1) + 0.5) /
// kTfWidth, and the entry's colour in place of the row's when it has one. `intensity` is
// normalized over the TF domain.
glm::dvec4 classifySample(const TfTable& table, double intensity, int segment);

// The largest importance any sample (or the background sample) can have in a frame of this
// variant: every measure is <= 1 except the segment importance, and the silhouetteness is at most
// silhouetteViewFactor. Early exit in importance-aware mode is exact to the ERT tolerance once the
// accumulated importance reaches global * focus * this.
double importanceBound(const Scene& scene, const ShaderVariant& variant);

// The largest value of the silhouetteness's view factor smoothstep(s1, s2, 1 - |V.N|) (docs/RENDERING.md): its value
// at V.N = 0. With the thesis's s1 = 0.4, s2 = 3 it is 0.135: a silhouette never weighs more than that.
double silhouetteViewFactor(const RenderSettings& settings);

// Delta of the importance-aware early exit: samples at most this much more important than the
// accumulated importance may be left out once the opacity reaches the ERT threshold, for an error
// of the order of the ERT tolerance (derivation in shaders/lib/raymarch.glsl). 1 - threshold.
double importanceExitSlack(const RenderSettings& settings);

// Normalized gradient magnitude |g| per normalized-intensity unit of a voxel's central-difference
// vector, for a volume of `dims` voxels mapped to world mm by `textureToWorld` (texture space
// [0,1]^3): |g| = |G diag(dims) d| / 2 / gradientScale with G the texture-to-world gradient
// matrix; the Frobenius norm of G diag(dims) bounds its operator norm.
double gradientPerDifference(const glm::dmat4& textureToWorld, const glm::ivec3& dims, double gradientFullScaleHuPerMm);

// The measures of `variant` with their weights and the segments' importances, for per-block
// bounds (OccupancyGrid::importanceBounds). `gradientPerDifference` as documented there.
ImportanceMeasureBound importanceMeasureBound(const Scene& scene, const ShaderVariant& variant,
                                              double gradientPerDifference);

} // namespace ves
