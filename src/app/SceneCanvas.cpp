// epoxy must come before any Qt header that pulls in GL/gl.h.
#include "render/VolumeRenderer.hpp"

#include "app/SceneCanvas.hpp"

#include <cmath>

#include <QMouseEvent>
#include <QWheelEvent>

namespace ves {

SceneCanvas::SceneCanvas(Scene& scene, QWidget* parent) : QOpenGLWidget(parent), m_scene(scene)
{
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);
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

void SceneCanvas::mouseReleaseEvent(QMouseEvent*)
{
    m_idleTimer.start();
}

SceneCanvas::~SceneCanvas()
{
    // GL objects must die with the context current.
    makeCurrent();
    m_renderer.reset();
    doneCurrent();
}

void SceneCanvas::setData(const Dataset* dataset)
{
    m_data = dataset;
    m_dataDirty = true;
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
        m_renderer->render(m_scene,
                           {defaultFramebufferObject(), static_cast<int>(std::lround(width() * dpr)),
                            static_cast<int>(std::lround(height() * dpr))},
                           options);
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
}

void SceneCanvas::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint p = event->position().toPoint();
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
