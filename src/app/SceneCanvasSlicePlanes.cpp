// SceneCanvas: the outlines of the three slice planes over the 3D view, so that the student sees
// where the slices of the slice views cut the body. Drawn over the image (not depth-tested), in
// each orientation's colour over a dark halo; edges behind the camera are clipped at the near side.
// epoxy must come before any Qt header that pulls in GL/gl.h.
#include "render/ShapeRenderer.hpp"
#include "render/VolumeRenderer.hpp"

#include "app/SceneCanvas.hpp"

#include <algorithm>

namespace ves {

namespace {

constexpr double kMinClipW = 1e-6; // points closer to the eye plane than this are clipped

// Device pixels (y down) of a clip-space point in a target of `sizePx`.
glm::vec2 toPixels(const glm::dvec4& clip, glm::ivec2 sizePx)
{
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    return {static_cast<float>((ndc.x * 0.5 + 0.5) * sizePx.x), static_cast<float>((0.5 - ndc.y * 0.5) * sizePx.y)};
}

} // namespace

void SceneCanvas::drawSlicePlanes(const RenderTarget& target)
{
    m_slicePlaneOutlinesPx.clear();
    if (!m_shapes || !m_data || !m_slicePlanes || !m_slicePlanes->planesIn3d ||
        m_slicePlanes->layout == ViewLayout::Only3d)
        return;
    glm::dvec3 centre;
    double radiusMm = 1.0;
    boundingSphere(m_data->ct.grid, centre, radiusMm);
    const double aspect = static_cast<double>(target.width) / std::max(1, target.height);
    // The renderer's projection (its near and far planes do not move x and y).
    const glm::dmat4 worldToClip = m_scene.camera.projectionMatrix(aspect, radiusMm) * m_scene.camera.viewMatrix();
    const glm::ivec2 sizePx(target.width, target.height);
    const float dpr = static_cast<float>(target.width) / std::max(1, width());
    std::vector<Capsule> halo, lines;
    for (const SliceOrientation o : kSliceOrientations) {
        const std::array<glm::dvec3, 4> corners =
            sliceThroughCrosshair(*m_slicePlanes, m_data->ct.grid, o).boxCornersMm();
        std::array<glm::dvec4, 4> clip;
        bool allInFront = true;
        for (std::size_t i = 0; i < 4; ++i) {
            clip[i] = worldToClip * glm::dvec4(corners[i], 1.0);
            allInFront = allInFront && clip[i].w > kMinClipW;
        }
        if (allInFront) {
            std::array<glm::vec2, 4> px;
            for (std::size_t i = 0; i < 4; ++i)
                px[i] = toPixels(clip[i], sizePx);
            m_slicePlaneOutlinesPx.push_back(px);
        }
        const glm::vec4 color(sliceColor(o), 0.9f);
        for (std::size_t i = 0; i < 4; ++i) {
            glm::dvec4 a = clip[i], b = clip[(i + 1) % 4];
            if (a.w <= kMinClipW && b.w <= kMinClipW)
                continue;
            // Cut the part behind the eye: the point of the edge where w reaches kMinClipW.
            if (a.w <= kMinClipW)
                a = glm::mix(a, b, (kMinClipW - a.w) / (b.w - a.w));
            else if (b.w <= kMinClipW)
                b = glm::mix(b, a, (kMinClipW - b.w) / (a.w - b.w));
            const glm::vec2 p0 = toPixels(a, sizePx), p1 = toPixels(b, sizePx);
            halo.push_back({p0, p1, 1.8f * dpr, glm::vec4(0.03f, 0.03f, 0.04f, 0.6f)});
            lines.push_back({p0, p1, 0.8f * dpr, color});
        }
    }
    halo.insert(halo.end(), lines.begin(), lines.end());
    if (!halo.empty())
        m_shapes->draw(halo, target);
}

} // namespace ves
