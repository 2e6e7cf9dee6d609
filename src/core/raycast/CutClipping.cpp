#include "core/raycast/CutClipping.hpp"

#include <stdexcept>

#include "core/raycast/TfTable.hpp"

namespace ves {

CutFrame cutFrame(const Scene& scene, const glm::dmat4& textureToWorld)
{
    if (const std::string why = invalidReason(scene.cuts); !why.empty())
        throw std::invalid_argument("cannot render these cuts: " + why);
    CutFrame frame;
    // World x = A u + b: dot(n, x) > d  <=>  dot(A^T n, u) > d - dot(n, b).
    const glm::dmat3 a(textureToWorld);
    const glm::dvec3 b(textureToWorld[3]);
    for (const RemovedHalfSpace& h : removedHalfSpaces(scene.cuts, scene.camera.positionMm()))
        frame.planes.emplace_back(glm::transpose(a) * h.normal, h.offsetMm - glm::dot(h.normal, b));
    const double range = kTfMaxHu - kTfMinHu;
    const CtWindow& w = scene.cuts.window;
    frame.cap = {(w.levelHu - 0.5 * w.widthHu - kTfMinHu) / range, w.widthHu / range, (kCapMinHu - kTfMinHu) / range,
                 scene.cuts.face == CutFace::Labels ? 1.0 : 0.0};
    return frame;
}

} // namespace ves
