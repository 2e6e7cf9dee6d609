#pragma once
// The OpenGL canvas: a QOpenGLWidget adapter that gives the renderer its context and framebuffer,
// and turns mouse input into camera changes on the shared scene.
#include <memory>

#include <QOpenGLWidget>
#include <QPoint>
#include <QTimer>

#include "core/Dataset.hpp"
#include "core/Scene.hpp"

namespace ves {

class VolumeRenderer;

class SceneCanvas : public QOpenGLWidget {
    Q_OBJECT
public:
    SceneCanvas(Scene& scene, QWidget* parent = nullptr);
    ~SceneCanvas() override;

    // Hands new data to the renderer (uploaded on the next paint, with the context current).
    void setData(const Dataset* dataset);
    // Number of frames painted so far (tests wait on it).
    int frameCount() const { return m_frames; }
    // True while the user drags or zooms: frames use the reduced interaction quality (R10).
    bool interacting() const { return m_interacting; }
    QString lastError() const { return m_lastError; }

signals:
    void renderFailed(const QString& message);

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    Scene& m_scene;
    const Dataset* m_data = nullptr;
    bool m_dataDirty = false;
    std::unique_ptr<VolumeRenderer> m_renderer;
    void beginInteraction();
    QPoint m_lastMouse;
    bool m_interacting = false;
    QTimer m_idleTimer; // full quality once the user has paused this long
    int m_frames = 0;
    QString m_lastError;
};

} // namespace ves
