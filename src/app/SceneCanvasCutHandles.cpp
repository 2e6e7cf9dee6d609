// SceneCanvas: handles that drag the cuts in the 3D view. Every axis-aligned cut plane and each
// face of the enabled crop box has a handle at the middle of its part of the volume's box: a dot
// with a short bar along the face's normal as the screen shows it. Dragging a handle moves its
// plane or face along its normal by the mouse's motion projected onto that bar (so the face
// follows the cursor), clamped to the volume's box; a crop face stays at least kMinCropMm from
// the opposite one. Handles are drawn over the image in the window only (not in exports).
// epoxy must come before any Qt header that pulls in GL/gl.h.
#include "render/ShapeRenderer.hpp"
#include "render/VolumeRenderer.hpp"

#include "app/SceneCanvas.hpp"

#include <algorithm>
#include <cmath>

namespace ves {

namespace {

constexpr double kMinClipW = 1e-6;     // points this close to the eye plane are not drawn
constexpr double kMinPxPerMm = 0.05;   // a normal along the view: no handle to drag
constexpr double kHandleGrabPx = 10.0; // logical px around a handle's dot that grab it
constexpr double kMinCropMm = 1.0;     // a crop box keeps at least this along each axis
constexpr double kHandleBarPx = 16.0;  // half the bar's length, logical px

// The box the cuts move in: the volume's voxels, out to whole mm (the Cuts panel's crop range).
void volumeBox(const VolumeGrid& grid, glm::dvec3& lo, glm::dvec3& hi)
{
    voxelBoxMm(grid, lo, hi);
    lo = glm::floor(lo);
    hi = glm::ceil(hi);
}

} // namespace

std::vector<SceneCanvas::CutHandle> SceneCanvas::cutHandles() const
{
    std::vector<CutHandle> handles;
    if (!m_data || width() <= 0 || height() <= 0 || !m_scene.cuts.active())
        return handles; // (asked on every mouse move: nothing to compute without cuts)
    glm::dvec3 lo, hi;
    volumeBox(m_data->ct.grid, lo, hi);
    glm::dvec3 centre;
    double radiusMm = 1.0;
    boundingSphere(m_data->ct.grid, centre, radiusMm);
    const double aspect = static_cast<double>(width()) / height();
    const glm::dmat4 worldToClip = m_scene.camera.projectionMatrix(aspect, radiusMm) * m_scene.camera.viewMatrix();
    const auto toLogical = [&](const glm::dvec3& world, bool& inFront) {
        const glm::dvec4 clip = worldToClip * glm::dvec4(world, 1.0);
        inFront = clip.w > kMinClipW;
        const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
        return glm::dvec2((ndc.x * 0.5 + 0.5) * width(), (0.5 - ndc.y * 0.5) * height());
    };
    const auto add = [&](CutHandle h) {
        bool front = false, frontAhead = false;
        const glm::dvec2 p = toLogical(h.pointMm, front);
        const glm::dvec2 ahead = toLogical(h.pointMm + h.normal, frontAhead);
        if (!front || !frontAhead)
            return;
        h.centreLogical = p;
        h.pxPerMm = ahead - p;
        if (glm::length(h.pxPerMm) < kMinPxPerMm)
            return;
        handles.push_back(h);
    };
    const Cuts& cuts = m_scene.cuts;
    const glm::dvec3 boxCentre = 0.5 * (lo + hi);
    for (std::size_t i = 0; i < cuts.planes.size(); ++i) {
        const int axis = cuts.planes[i].worldAxis();
        if (axis < 0)
            continue; // an oblique plane (from a session) is edited there, not dragged
        CutHandle h;
        h.plane = static_cast<int>(i);
        h.axis = axis;
        h.pointMm = boxCentre;
        h.pointMm[axis] = cuts.planes[i].positionMm();
        h.normal = glm::dvec3(0.0);
        h.normal[axis] = 1.0;
        add(h);
    }
    if (cuts.crop.enabled) {
        const glm::dvec3 cropCentre = 0.5 * (cuts.crop.minMm + cuts.crop.maxMm);
        for (int axis = 0; axis < 3; ++axis)
            for (const bool upper : {false, true}) {
                CutHandle h;
                h.axis = axis;
                h.upperFace = upper;
                h.pointMm = cropCentre;
                h.pointMm[axis] = upper ? cuts.crop.maxMm[axis] : cuts.crop.minMm[axis];
                h.normal = glm::dvec3(0.0);
                h.normal[axis] = upper ? 1.0 : -1.0;
                add(h);
            }
    }
    return handles;
}

std::optional<SceneCanvas::CutHandle> SceneCanvas::cutHandleAt(QPointF positionLogical) const
{
    std::optional<CutHandle> best;
    double bestDistance = kHandleGrabPx;
    for (const CutHandle& h : cutHandles()) {
        const double d = glm::length(glm::dvec2(positionLogical.x(), positionLogical.y()) - h.centreLogical);
        if (d <= bestDistance) {
            bestDistance = d;
            best = h;
        }
    }
    return best;
}

void SceneCanvas::dragCutHandle(const CutHandle& handle, QPointF deltaLogical)
{
    // Millimetres along the normal whose screen image is nearest to the mouse's motion.
    const double lengthSq = glm::dot(handle.pxPerMm, handle.pxPerMm);
    const double mm = glm::dot(glm::dvec2(deltaLogical.x(), deltaLogical.y()), handle.pxPerMm) / lengthSq;
    glm::dvec3 lo, hi;
    volumeBox(m_data->ct.grid, lo, hi);
    Cuts& cuts = m_scene.cuts;
    const int a = handle.axis;
    if (handle.plane >= 0) {
        CutPlane& plane = cuts.planes[static_cast<std::size_t>(handle.plane)];
        plane.pointMm[a] = std::clamp(plane.pointMm[a] + mm * plane.normal[a], lo[a], hi[a]);
    } else if (handle.upperFace) {
        cuts.crop.maxMm[a] = std::clamp(cuts.crop.maxMm[a] + mm, cuts.crop.minMm[a] + kMinCropMm, hi[a]);
    } else {
        cuts.crop.minMm[a] = std::clamp(cuts.crop.minMm[a] - mm, lo[a], cuts.crop.maxMm[a] - kMinCropMm);
    }
    m_scene.touch();
    emit cutsChanged();
}

void SceneCanvas::drawCutHandles(const RenderTarget& target)
{
    if (!m_shapes || !m_scene.cuts.active())
        return;
    const float dpr = static_cast<float>(target.width) / std::max(1, width());
    std::vector<Capsule> shapes;
    const glm::vec4 halo(0.03f, 0.03f, 0.04f, 0.75f);
    for (const CutHandle& h : cutHandles()) {
        const glm::dvec2 along = h.pxPerMm / glm::length(h.pxPerMm) * kHandleBarPx;
        const glm::vec2 c(h.centreLogical * double(dpr));
        const glm::vec2 a = c - glm::vec2(along) * dpr, b = c + glm::vec2(along) * dpr;
        // Cut planes in their slice orientation's colour (axial red, coronal green, sagittal
        // yellow), crop faces white.
        const SliceOrientation o = h.axis == 2   ? SliceOrientation::Axial
                                   : h.axis == 1 ? SliceOrientation::Coronal
                                                 : SliceOrientation::Sagittal;
        const glm::vec4 colour = h.plane >= 0 ? glm::vec4(sliceColor(o), 1.0f) : glm::vec4(0.95f, 0.95f, 0.95f, 1.0f);
        shapes.push_back({a, b, 2.6f * dpr, halo});
        shapes.push_back({c, c, 6.5f * dpr, halo});
        shapes.push_back({a, b, 1.2f * dpr, colour});
        shapes.push_back({c, c, 4.5f * dpr, colour});
    }
    if (!shapes.empty())
        m_shapes->draw(shapes, target);
}

} // namespace ves
