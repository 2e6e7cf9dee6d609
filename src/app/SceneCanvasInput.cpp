// SceneCanvas: mouse and wheel input (orbit, pan, zoom, lens drag and resize, picking, hover).
// epoxy must come before any Qt header that pulls in GL/gl.h.
#include "core/quiz/Quiz.hpp"
#include "render/LabelOverlay.hpp"
#include "render/SelectionOutline.hpp"
#include "render/ShapeRenderer.hpp"
#include "render/VolumeRenderer.hpp"

#include "app/SceneCanvas.hpp"
#include "app/SegmentCaption.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <QMouseEvent>
#include <QOpenGLFramebufferObject>
#include <QPainter>
#include <QSurfaceFormat>
#include <QTimer>
#include <QToolTip>
#include <QWheelEvent>

namespace ves {

void SceneCanvas::beginInteraction()
{
    m_interacting = true;
    m_idleTimer.start();
}

void SceneCanvas::mouseReleaseEvent(QMouseEvent* event)
{
    m_drag = Drag::None;
    if (m_interacting)
        m_idleTimer.start();
    if (event->button() == Qt::LeftButton && !m_dragged) {
        if (event->modifiers() & Qt::AltModifier)
            emit segmentAltClicked(segmentAt(event->position()));
        else if (event->modifiers() & Qt::ShiftModifier)
            emit pinRequested(event->position());
        else
            emit segmentClicked(segmentAt(event->position()));
    }
}

int SceneCanvas::segmentAt(QPointF positionLogical) const
{
    if (m_frameSizePx.x <= 0 || !m_idMap)
        return -1;
    // Logical widget coordinates to the last frame's device pixels (y down).
    const double sx = m_frameSizePx.x / std::max(1.0, double(width()));
    const double sy = m_frameSizePx.y / std::max(1.0, double(height()));
    const glm::dvec2 px(positionLogical.x() * sx, positionLogical.y() * sy);
    if (const LabelLayout* layout = labelLayout())
        if (const PlacedLabel* label = layout->labelAt(px))
            return static_cast<int>(label->segment);
    const IdMap& map = *m_idMap;
    if (map.width <= 0 || map.height <= 0)
        return -1;
    // The map may be a reduced-resolution frame's (top row first, like the widget).
    const int x = static_cast<int>(px.x * map.width / m_frameSizePx.x);
    const int yDown = static_cast<int>(px.y * map.height / m_frameSizePx.y);
    if (x < 0 || yDown < 0 || x >= map.width || yDown >= map.height)
        return -1;
    const std::size_t i =
        static_cast<std::size_t>(yDown) * static_cast<std::size_t>(map.width) + static_cast<std::size_t>(x);
    if (map.depthMm[i] < 0.0f || map.segment[i] == 0)
        return -1;
    return static_cast<int>(map.segment[i]);
}

std::optional<glm::dvec3> SceneCanvas::surfacePointAt(QPointF positionLogical, int* segment) const
{
    if (!m_data || !m_idMap || m_idMap->width <= 0 || m_idMap->height <= 0 || width() <= 0 || height() <= 0)
        return std::nullopt;
    const IdMap& map = *m_idMap;
    // The map may be a reduced-resolution frame's, top row first like the widget.
    const double u = positionLogical.x() / width(), v = positionLogical.y() / height();
    const int x = static_cast<int>(u * map.width), yDown = static_cast<int>(v * map.height);
    if (x < 0 || yDown < 0 || x >= map.width || yDown >= map.height)
        return std::nullopt;
    const std::size_t i =
        static_cast<std::size_t>(yDown) * static_cast<std::size_t>(map.width) + static_cast<std::size_t>(x);
    const std::optional<glm::dvec3> point =
        pointAtPixel(m_scene.camera, m_data->ct.grid, map.width, map.height, x, yDown, map.depthMm[i]);
    if (point && segment)
        *segment = static_cast<int>(map.segment[i]);
    return point;
}

std::optional<QPointF> SceneCanvas::labelCentre(int segment) const
{
    const LabelLayout* layout = labelLayout();
    if (!layout || m_frameSizePx.x <= 0)
        return std::nullopt;
    for (const PlacedLabel& label : layout->labels)
        if (static_cast<int>(label.segment) == segment) {
            const glm::dvec2 c = label.boxPx.centre();
            return QPointF(c.x * width() / m_frameSizePx.x, c.y * height() / m_frameSizePx.y);
        }
    return std::nullopt;
}

void SceneCanvas::updateHover(QPointF positionLogical)
{
    const int segment = m_hoverCaptions ? segmentAt(positionLogical) : -1;
    if (segment <= 0 || !m_data || static_cast<std::size_t>(segment) >= m_scene.segments.size()) {
        QToolTip::hideText();
        return;
    }
    QToolTip::showText(mapToGlobal(positionLogical.toPoint()), segmentCaption(m_data, m_scene, segment, m_language),
                       this);
}

void SceneCanvas::mousePressEvent(QMouseEvent* event)
{
    m_lastMouse = event->position().toPoint();
    m_pressMouse = m_lastMouse;
    m_dragged = false;
    m_animation->stop();
    const Drag onLens = event->button() == Qt::LeftButton ? lensDragAt(event->position()) : Drag::None;
    m_drag = onLens != Drag::None ? onLens : event->button() == Qt::LeftButton ? Drag::Rotate : Drag::Pan;
    m_draggedCut.reset();
    if (event->button() == Qt::LeftButton && onLens == Drag::None)
        m_draggedCut = cutHandleAt(event->position());
    if (m_draggedCut)
        m_drag = Drag::MoveCut;
}

SceneCanvas::Drag SceneCanvas::lensDragAt(QPointF p) const
{
    if (!m_scene.lens.enabled)
        return Drag::None;
    const double d = std::hypot(p.x() - lensCentre().x(), p.y() - lensCentre().y());
    const double rimPx = 6.0; // grab tolerance around the rim, logical px
    if (std::abs(d - lensRadius()) <= rimPx)
        return Drag::ResizeLens;
    return d < lensRadius() ? Drag::MoveLens : Drag::None;
}

QPointF SceneCanvas::lensCentre() const
{
    // The scene keeps the centre in normalized viewport coordinates, (0, 0) at the bottom left.
    return {m_scene.lens.centre.x * width(), (1.0 - m_scene.lens.centre.y) * height()};
}

double SceneCanvas::lensRadius() const
{
    return m_scene.lens.radius * std::min(width(), height());
}

void SceneCanvas::setLensEnabled(bool enabled)
{
    if (m_scene.lens.enabled == enabled)
        return;
    // The composition setting stays as the user chose it: the lens composites importance-aware
    // inside whatever it says (Scene::importanceCompositionActive).
    m_scene.lens.enabled = enabled;
    m_scene.touch();
    emit lensChanged();
    update();
}

void SceneCanvas::mouseDoubleClickEvent(QMouseEvent* event)
{
    // Selects the organ (as the pair's first click did already, when a release came with it) and
    // frames it.
    if (event->button() != Qt::LeftButton || lensDragAt(event->position()) != Drag::None)
        return;
    const int segment = segmentAt(event->position());
    if (segment > 0) {
        emit segmentClicked(segment);
        frameSegment(segment);
    }
}

void SceneCanvas::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint p = event->position().toPoint();
    if (event->buttons() == Qt::NoButton) {
        const Drag onLens = lensDragAt(event->position());
        setCursor(onLens == Drag::ResizeLens       ? Qt::SizeFDiagCursor
                  : onLens == Drag::MoveLens       ? Qt::SizeAllCursor
                  : cutHandleAt(event->position()) ? Qt::OpenHandCursor
                                                   : Qt::ArrowCursor);
        updateHover(event->position());
        return;
    }
    // A press that moves less than a few pixels is still a click, not a drag.
    if (!m_dragged && (p - m_pressMouse).manhattanLength() < 4)
        return;
    m_dragged = true;
    const QPoint delta = p - m_lastMouse;
    m_lastMouse = p;
    Camera& camera = m_scene.camera;
    if (m_drag == Drag::MoveCut) {
        // The same plane or face, where the view shows it now (the camera stays while dragging).
        for (const CutHandle& h : cutHandles())
            if (m_draggedCut && m_data && h.plane == m_draggedCut->plane && h.axis == m_draggedCut->axis &&
                h.upperFace == m_draggedCut->upperFace)
                dragCutHandle(h, QPointF(delta));
        beginInteraction();
        update();
        return;
    }
    if (m_drag == Drag::MoveLens || m_drag == Drag::ResizeLens) {
        FocusLens& lens = m_scene.lens;
        if (m_drag == Drag::MoveLens) {
            lens.centre.x = std::clamp(lens.centre.x + delta.x() / std::max(1.0, double(width())), 0.0, 1.0);
            lens.centre.y = std::clamp(lens.centre.y - delta.y() / std::max(1.0, double(height())), 0.0, 1.0);
        } else {
            const QPointF c = lensCentre();
            lens.radius = std::clamp(
                std::hypot(p.x() - c.x(), p.y() - c.y()) / std::max(1, std::min(width(), height())), 0.02, 1.5);
        }
        m_scene.touch();
        emit lensChanged();
        beginInteraction();
        update();
        return;
    }
    if (event->buttons() & Qt::LeftButton) {
        // Drag rotates the scene under the cursor: horizontal about the view's up axis,
        // vertical about its right axis, 0.4 degrees per pixel.
        camera.orbit(camera.up(), -0.4 * delta.x());
        camera.orbit(camera.right(), -0.4 * delta.y());
    } else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
        const double mmPerPixel = 2.0 * camera.distanceMm * std::tan(glm::radians(camera.fovYDegrees) * 0.5) / height();
        camera.targetMm += (-camera.right() * double(delta.x()) + camera.up() * double(delta.y())) * mmPerPixel;
    } else {
        return;
    }
    beginInteraction();
    m_scene.touch();
    update();
}

void SceneCanvas::wheelEvent(QWheelEvent* event)
{
    const double notches = event->angleDelta().y() / 120.0;
    if ((event->modifiers() & Qt::ControlModifier) && m_scene.lens.enabled) {
        m_scene.lens.radius = std::clamp(m_scene.lens.radius * std::pow(1.1, notches), 0.02, 1.5);
        m_scene.touch();
        emit lensChanged();
        beginInteraction();
        update();
        return;
    }
    m_animation->stop();
    // Zoom limits follow the data's size (1e-4 mm voxels as 1e4 mm ones): from inside the volume
    // (a twentieth of its bounding radius from the target) to 20 radii away.
    glm::dvec3 centreMm(0.0);
    double radiusMm = 100.0;
    if (m_data)
        boundingSphere(m_data->ct.grid, centreMm, radiusMm);
    m_scene.camera.distanceMm =
        std::clamp(m_scene.camera.distanceMm * std::pow(0.9, notches), 0.05 * radiusMm, 20.0 * radiusMm);
    beginInteraction();
    m_scene.touch();
    update();
}

} // namespace ves
