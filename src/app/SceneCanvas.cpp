// epoxy must come before any Qt header that pulls in GL/gl.h.
#include "core/Quiz.hpp"
#include "render/LabelOverlay.hpp"
#include "render/ShapeRenderer.hpp"
#include "render/VolumeRenderer.hpp"

#include "app/SceneCanvas.hpp"

#include <cmath>

#include <QMouseEvent>
#include <QOpenGLFramebufferObject>
#include <QPainter>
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
    m_animation = new QVariantAnimation(this);
    m_animation->setStartValue(0.0);
    m_animation->setEndValue(1.0);
    m_animation->setEasingCurve(QEasingCurve::InOutCubic);
    connect(m_animation, &QVariantAnimation::valueChanged, this, [this](const QVariant& value) {
        const double t = value.toDouble();
        Camera& c = m_scene.camera;
        c.orientation = glm::slerp(m_animationFrom.orientation, m_animationTo.orientation, t);
        c.targetMm = glm::mix(m_animationFrom.targetMm, m_animationTo.targetMm, t);
        c.distanceMm = glm::mix(m_animationFrom.distanceMm, m_animationTo.distanceMm, t);
        c.fovYDegrees = m_animationTo.fovYDegrees;
        if (t < 1.0)
            beginInteraction();
        m_scene.touch();
        update();
    });
    connect(m_animation, &QVariantAnimation::finished, this, [this] {
        m_scene.camera = m_animationTo;
        m_interacting = false;
        m_scene.touch();
        update();
    });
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
    m_drag = Drag::None;
    if (m_interacting)
        m_idleTimer.start();
    if (event->button() == Qt::LeftButton && !m_dragged)
        emit segmentClicked(segmentAt(event->position()));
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

std::map<int, int> SceneCanvas::visiblePixelCounts() const
{
    return m_idMap ? countVisiblePixels(toIdImage(*m_idMap)) : std::map<int, int>{};
}

void SceneCanvas::updateHover(QPointF positionLogical)
{
    const int segment = m_hoverCaptions ? segmentAt(positionLogical) : -1;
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
    m_shapes.reset();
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
        m_shapes = std::make_unique<ShapeRenderer>();
    } catch (const std::exception& e) {
        m_lastError = QString::fromStdString(e.what());
        emit renderFailed(m_lastError);
    }
}

void SceneCanvas::paintGL()
{
    if (!m_renderer) {
        paintUnavailable();
        return;
    }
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
        // The lens ring goes beneath the labels, so that it never runs across their text.
        if (m_scene.lens.enabled)
            drawLens(target);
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

void SceneCanvas::paintUnavailable()
{
    QPainter painter(this);
    painter.fillRect(rect(), QColor(40, 40, 44));
    painter.setPen(QColor(235, 235, 235));
    QFont font = painter.font();
    font.setPointSizeF(font.pointSizeF() * 1.2);
    painter.setFont(font);
    const QString text = tr("The 3D view cannot be shown.\n\n%1")
                             .arg(m_lastError.isEmpty() ? tr("OpenGL is not available.") : m_lastError);
    painter.drawText(rect().adjusted(40, 40, -40, -40), Qt::AlignCenter | Qt::TextWordWrap, text);
}

void SceneCanvas::mousePressEvent(QMouseEvent* event)
{
    m_lastMouse = event->position().toPoint();
    m_pressMouse = m_lastMouse;
    m_dragged = false;
    m_animation->stop();
    const Drag onLens = event->button() == Qt::LeftButton ? lensDragAt(event->position()) : Drag::None;
    m_drag = onLens != Drag::None ? onLens : event->button() == Qt::LeftButton ? Drag::Rotate : Drag::Pan;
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
    m_scene.lens.enabled = enabled;
    if (enabled && m_scene.settings.composition == CompositionMode::FrontToBack)
        m_scene.settings.composition = CompositionMode::ImportanceAware;
    m_scene.touch();
    emit lensChanged();
    update();
}

void SceneCanvas::drawLens(const RenderTarget& target)
{
    // The lens outline on the view plane, anti-aliased: a dark halo under a light ring, and a
    // handle on the rim that shows where to drag to resize. Device pixels.
    if (!m_shapes)
        return;
    const float dpr = static_cast<float>(target.width) / std::max(1, width());
    const glm::vec2 c(static_cast<float>(lensCentre().x()) * dpr, static_cast<float>(lensCentre().y()) * dpr);
    const float r = static_cast<float>(lensRadius()) * dpr;
    const glm::vec4 halo(0.04f, 0.05f, 0.06f, 0.7f), light(0.96f, 0.96f, 0.94f, 0.9f);
    std::vector<Capsule> shapes = ringCapsules(c, r, 4.0f * dpr, halo);
    const std::vector<Capsule> ring = ringCapsules(c, r, 1.6f * dpr, light);
    shapes.insert(shapes.end(), ring.begin(), ring.end());
    const glm::vec2 handle = c + r * glm::vec2(0.70710678f, -0.70710678f);
    shapes.push_back({handle, handle, 6.0f * dpr, halo});
    shapes.push_back({handle, handle, 4.5f * dpr, light});
    m_shapes->draw(shapes, target);
}

QImage SceneCanvas::renderImage(QSize sizePx)
{
    if (sizePx.isEmpty()) {
        m_interacting = false;
        return grabFramebuffer();
    }
    if (!m_renderer || !m_data)
        return {};
    QImage image;
    makeCurrent();
    try {
        if (m_dataDirty) {
            m_renderer->setData(m_data->ct, m_data->labels ? &*m_data->labels : nullptr);
            m_dataDirty = false;
        }
        QOpenGLFramebufferObjectFormat format;
        format.setAttachment(QOpenGLFramebufferObject::NoAttachment);
        format.setInternalTextureFormat(GL_RGBA8);
        QOpenGLFramebufferObject fbo(sizePx, format);
        const RenderTarget target{fbo.handle(), sizePx.width(), sizePx.height()};
        const bool segmented = m_data->labels.has_value();
        RenderOptions options;
        options.idMap = segmented;
        m_renderer->render(m_scene, target, options);
        if (m_scene.lens.enabled)
            drawLens(target); // beneath the labels, as on screen
        if (segmented && m_labelsVisible) {
            // Captions scale with the export as they would on a screen of that pixel density.
            LabelOverlay overlay(13.0, std::max(1.0, static_cast<double>(sizePx.width()) / std::max(1, width())));
            overlay.update(m_renderer->readIdMap(), m_scene, m_data->anatomy, m_language);
            overlay.draw(target);
        }
        image = fbo.toImage();
    } catch (const std::exception& e) {
        m_lastError = QString::fromStdString(e.what());
    }
    doneCurrent();
    return image;
}

void SceneCanvas::animateTo(const Camera& target, int durationMs)
{
    m_animation->stop();
    m_animationFrom = m_scene.camera;
    m_animationTo = target;
    m_animation->setDuration(std::max(1, durationMs));
    m_animation->start();
}

bool SceneCanvas::animating() const
{
    return m_animation->state() == QAbstractAnimation::Running;
}

void SceneCanvas::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint p = event->position().toPoint();
    if (event->buttons() == Qt::NoButton) {
        const Drag onLens = lensDragAt(event->position());
        setCursor(onLens == Drag::ResizeLens ? Qt::SizeFDiagCursor
                  : onLens == Drag::MoveLens ? Qt::SizeAllCursor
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
    m_scene.camera.distanceMm = std::clamp(m_scene.camera.distanceMm * std::pow(0.9, notches), 10.0, 1e5);
    beginInteraction();
    m_scene.touch();
    update();
}

} // namespace ves
