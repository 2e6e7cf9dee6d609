#pragma once
// What the ray caster samples, computed on the CPU so that the GPU renderer and the CPU reference
// use the very same numbers: the TF table (one row per segment, opacity corrected for the step in
// double, then stored as float like the RGBA32F texture) and the importance bound of a frame.
#include <vector>

#include "OccupancyGrid.hpp"
#include "Scene.hpp"
#include "ShaderVariant.hpp"

namespace ves {

// CT values are stored on the GPU normalized over this HU range, which is also the TF domain.
inline constexpr double kTfMinHu = -1024.0;
inline constexpr double kTfMaxHu = 3071.0;
inline constexpr int kTfWidth = 1024; // texels per TF row

// RGBA per texel, max(1, segments) rows of kTfWidth texels: colour (not premultiplied) and the
// opacity of one step of `stepMm`.
std::vector<float> buildTfTexels(const Scene& scene, double stepMm);

// The largest importance any sample (or the background sample) can have in a frame of this
// variant: every measure is <= 1 except the segment importance. Early exit in importance-aware
// mode is exact to the ERT tolerance once the accumulated importance reaches global * focus * this.
double importanceBound(const Scene& scene, const ShaderVariant& variant);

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
