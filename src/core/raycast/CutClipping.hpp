#pragma once
// The cuts of a scene (core/model/Cuts.hpp) as the ray caster uses them, shared by the GPU
// renderer (uniforms u_clipPlanes, u_clipPlaneCount, u_cap of shaders/lib/raymarch.glsl) and its
// CPU twin (ReferenceRenderer), so that both clip and cap with the very same numbers.
#include <vector>

#include <glm/glm.hpp>

#include "core/model/Scene.hpp"

namespace ves {

struct CutFrame {
    // Removed half-spaces in texture space ([0,1]^3 over the volume's box): p removed where
    // dot(xyz, p) > w. At most kMaxClipHalfSpaces.
    std::vector<glm::dvec4> planes;
    // The cap in normalized intensity (the CT texture's [0,1] over the TF domain): the window's
    // low end, its width, the threshold kCapMinHu; and 1 for label colours, 0 for CT grey.
    glm::dvec4 cap{0.0, 1.0, 0.0, 0.0};
};

// The cut frame of `scene` for a volume whose texture space maps to world mm by `textureToWorld`
// (affine), the camera at scene.camera.positionMm(). Throws std::invalid_argument with
// invalidReason(scene.cuts) when the cuts are not valid.
CutFrame cutFrame(const Scene& scene, const glm::dmat4& textureToWorld);

} // namespace ves
