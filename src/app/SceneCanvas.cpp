// epoxy must come before any Qt header that pulls in GL/gl.h.
#include "render/LabelOverlay.hpp"
#include "render/VolumeRenderer.hpp"

#include "app/SceneCanvas.hpp"

#include <cmath>

#include <QMouseEvent>
#include <QToolTip>
#include <QWheelEvent>

namespace ves {

SceneCanvas::SceneCanvas(Scene& scene, QWidget* parent) : QOpenGLWidget(parent), m_scene(scene)
{
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true); // hover captions
    m_idleTimer.setSingleShot(true);
    m_idleTimer.setInterval(200);
    connect(&m_idleTimer, &QTimer::timeout, this, [this] {
        m_interacting = false;
        update(); // the full-quality frame
    });
}

void SceneCanvas::beginInteraction()
{
    m_interacting = true;
    m_idleTimer.start();
}

void SceneCanvas::mouseReleaseEvent(QMouseEvent* event)
{
    if (m_interacting)
        m_idleTimer.start();
    if (event->button() == Qt::LeftButton && !m_dragged) {
        const int segment = segmentAt(event->position());
        if (segment > 0)
            emit segmentClicked(segment);
    }
}

void SceneCanvas::setLabelsVisible(bool visible)
{
    m_labelsVisible = visible;
    update();
}

void SceneCanvas::setCaptionLanguage(const std::string& language)
{
    m_language = language;
    update();
}

const LabelLayout* SceneCanvas::labelLayout() const
{
    return m_labels && m_labelsVisible ? &m_labels->layout() : nullptr;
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
        for (const PlacedLabel& label : layout->labels)
            if (px.x >= label.boxPx.min.x && px.x <= label.boxPx.max.x && px.y >= label.boxPx.min.y &&
                px.y <= label.boxPx.max.y)
                return static_cast<int>(label.segment);
    const IdMap& map = *m_idMap;
    if (map.width <= 0 || map.height <= 0)
        return -1;
    // The map may be a reduced-resolution frame's; it is stored bottom row first.
    const int x = static_cast<int>(px.x * map.width / m_frameSizePx.x);
    const int yDown = static_cast<int>(px.y * map.height / m_frameSizePx.y);
    if (x < 0 || yDown < 0 || x >= map.width || yDown >= map.height)
        return -1;
    const std::size_t i = static_cast<std::size_t>(map.height - 1 - yDown) * static_cast<std::size_t>(map.width) +
                          static_cast<std::size_t>(x);
    if (map.depthMm[i] < 0.0f || map.segment[i] == 0)
        return -1;
    return static_cast<int>(map.segment[i]);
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
    const int segment = segmentAt(positionLogical);
    if (segment <= 0 || !m_data || static_cast<std::size_t>(segment) >= m_scene.segments.size()) {
        QToolTip::hideText();
        return;
    }
    const AnatomyLabel* label =
        m_data->anatomy.findLabel(m_scene.segments[static_cast<std::size_t>(segment)].labelValue);
    const QString caption = label ? QString::fromStdString(localized(label->caption, m_language))
                                  : tr("Label %1").arg(m_scene.segments[static_cast<std::size_t>(segment)].labelValue);
    QToolTip::showText(mapToGlobal(positionLogical.toPoint()), caption, this);
}

SceneCanvas::~SceneCanvas()
{
    // GL objects must die with the context current.
    makeCurrent();
    m_labels.reset();
    m_renderer.reset();
    doneCurrent();
}

void SceneCanvas::setData(const Dataset* dataset)
{
    m_data = dataset;
    m_dataDirty = true;
    if (m_labels)
        m_labels->reset();
    update();
}

void SceneCanvas::initializeGL()
{
    try {
        m_renderer = std::make_unique<VolumeRenderer>();
    } catch (const std::exception& e) {
        m_lastError = QString::fromStdString(e.what());
        emit renderFailed(m_lastError);
    }
}

void SceneCanvas::paintGL()
{
    if (!m_renderer)
        return;
    try {
        if (m_dataDirty && m_data) {
            m_renderer->setData(m_data->ct, m_data->labels ? &*m_data->labels : nullptr);
            m_dataDirty = false;
        }
        const qreal dpr = devicePixelRatioF();
        RenderOptions options;
        if (m_interacting) {
            options.resolutionScale = m_scene.settings.interactionResolution;
            options.sampleScale = m_scene.settings.interactionSamples;
        }
        // The ID map feeds labels, hover and picking (R8).
        const bool segmented = m_data && m_data->labels;
        options.idMap = segmented;
        const RenderTarget target{defaultFramebufferObject(), static_cast<int>(std::lround(width() * dpr)),
                                  static_cast<int>(std::lround(height() * dpr))};
        m_renderer->render(m_scene, target, options);
        m_frameSizePx = {target.width, target.height};
        if (segmented) {
            m_idMap = std::make_unique<IdMap>(m_renderer->readIdMap());
            if (m_labelsVisible) {
                if (!m_labels || m_labelsDpr != dpr) {
                    try {
                        m_labels = std::make_unique<LabelOverlay>(13.0, dpr);
                        m_labelsDpr = dpr;
                    } catch (const std::exception& e) {
                        // No font: the view works without labels; say so once.
                        m_labelsVisible = false;
                        m_lastError = tr("Labels are switched off: %1").arg(QString::fromStdString(e.what()));
                        emit renderFailed(m_lastError);
                    }
                }
                if (m_labels && m_labelsVisible) {
                    m_labels->update(*m_idMap, m_scene, m_data->anatomy, m_language, m_frameSizePx);
                    m_labels->draw(target);
                }
            }
        } else {
            m_idMap.reset();
        }
        ++m_frames;
    } catch (const std::exception& e) {
        m_lastError = QString::fromStdString(e.what());
        m_dataDirty = false;
        emit renderFailed(m_lastError);
    }
}

void SceneCanvas::mousePressEvent(QMouseEvent* event)
{
    m_lastMouse = event->position().toPoint();
    m_pressMouse = m_lastMouse;
    m_dragged = false;
}

void SceneCanvas::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint p = event->position().toPoint();
    if (event->buttons() == Qt::NoButton) {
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
    m_scene.camera.distanceMm = std::clamp(m_scene.camera.distanceMm * std::pow(0.9, notches), 10.0, 1e5);
    beginInteraction();
    m_scene.touch();
    update();
}

} // namespace ves
