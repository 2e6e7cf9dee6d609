// SceneCanvas: camera animation and framing, and revealing a structure (frame it, then turn the
// view until enough of it shows).
// epoxy must come before any Qt header that pulls in GL/gl.h.
#include "core/quiz/Quiz.hpp"
#include "render/LabelOverlay.hpp"
#include "render/SelectionOutline.hpp"
#include "render/ShapeRenderer.hpp"
#include "render/VolumeRenderer.hpp"

#include "app/SceneCanvas.hpp"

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

Camera SceneCanvas::framingCamera(int segment) const
{
    if (!m_data || !m_data->labels || segment < 1 || static_cast<std::size_t>(segment) >= m_scene.segments.size())
        return m_scene.camera;
    const std::vector<WorldBox>& bounds = segmentBounds();
    if (static_cast<std::size_t>(segment) >= bounds.size())
        return m_scene.camera;
    const double aspect = static_cast<double>(std::max(1, width())) / std::max(1, height());
    return frameBox(m_scene.camera, bounds[static_cast<std::size_t>(segment)], aspect, 0.6);
}

const std::vector<WorldBox>& SceneCanvas::segmentBounds() const
{
    if (m_segmentBounds.empty() && m_data && m_data->labels)
        m_segmentBounds = segmentWorldBounds(*m_data->labels);
    return m_segmentBounds;
}

bool SceneCanvas::frameSegment(int segment)
{
    if (segment < 1)
        return false;
    return frameSegments({static_cast<std::size_t>(segment)});
}

bool SceneCanvas::frameSegments(const std::vector<std::size_t>& segments)
{
    if (!m_data || !m_data->labels)
        return false;
    if (m_segmentBounds.empty())
        m_segmentBounds = segmentWorldBounds(*m_data->labels);
    WorldBox box;
    for (const std::size_t s : segments)
        if (s >= 1 && s < m_segmentBounds.size() && s < m_scene.segments.size() && !m_segmentBounds[s].empty()) {
            box.extend(m_segmentBounds[s].min);
            box.extend(m_segmentBounds[s].max);
        }
    if (box.empty())
        return false;
    const double aspect = static_cast<double>(std::max(1, width())) / std::max(1, height());
    animateTo(frameBox(m_scene.camera, box, aspect, 0.6));
    return true;
}

int SceneCanvas::revealPixelTarget() const
{
    const qreal dpr = devicePixelRatioF();
    return ves::revealPixelTarget(static_cast<int>(std::lround(width() * dpr)),
                                  static_cast<int>(std::lround(height() * dpr)));
}

const Scene& SceneCanvas::shownScene()
{
    if (m_revealGhosted.empty())
        return m_scene;
    m_shownScene = m_scene;
    for (const int s : m_revealGhosted) {
        SegmentState& state = m_shownScene.segments.at(static_cast<std::size_t>(s));
        if (state.visibility == SegmentVisibility::Visible)
            state.visibility = SegmentVisibility::Ghosted;
    }
    return m_shownScene;
}

IdImage SceneCanvas::offscreenIdImage(const Scene& scene, const Camera& camera, QSize sizePx)
{
    m_progress = {}; // the renderer's ID map is reused here: a refinement under way starts again
    QOpenGLFramebufferObjectFormat format;
    format.setAttachment(QOpenGLFramebufferObject::NoAttachment);
    format.setInternalTextureFormat(GL_RGBA8);
    QOpenGLFramebufferObject fbo(sizePx, format);
    Scene seen = scene;
    seen.camera = camera;
    RenderOptions options;
    options.idMap = true;
    m_renderer->render(seen, {fbo.handle(), sizePx.width(), sizePx.height()}, options);
    return toIdImage(m_renderer->readIdMap());
}

void SceneCanvas::revealSegment(int segment)
{
    m_revealGhosted.clear();
    m_revealed = -1;
    if (!m_renderer || !m_data || !m_data->labels || segment < 1 ||
        static_cast<std::size_t>(segment) >= m_scene.segments.size() ||
        m_scene.segments[static_cast<std::size_t>(segment)].visibility == SegmentVisibility::Hidden) {
        m_scene.touch();
        update();
        return;
    }
    m_revealed = segment;
    // Small offscreen ID maps (at most 320 px on the longer side) stand in for the view: their
    // pixel counts, scaled by the area ratio, estimate the view's.
    const qreal dpr = devicePixelRatioF();
    const QSize viewPx(std::max(1, static_cast<int>(std::lround(width() * dpr))),
                       std::max(1, static_cast<int>(std::lround(height() * dpr))));
    const double shrink = std::min(1.0, 320.0 / std::max(viewPx.width(), viewPx.height()));
    const QSize probePx(std::max(8, static_cast<int>(std::lround(viewPx.width() * shrink))),
                        std::max(8, static_cast<int>(std::lround(viewPx.height() * shrink))));
    const double toView = (double(viewPx.width()) * viewPx.height()) / (double(probePx.width()) * probePx.height());
    // A margin over the target, for the estimate and the full frame's jitter and edges.
    const double wanted = 1.25 * revealPixelTarget();
    const auto pixelsOf = [&](const IdImage& image) {
        const std::map<int, int> counts = countVisiblePixels(image);
        const auto it = counts.find(segment);
        return it == counts.end() ? 0.0 : it->second * toView;
    };
    Scene alone = m_scene;
    for (std::size_t s = 0; s < alone.segments.size(); ++s)
        if (static_cast<int>(s) != segment)
            alone.segments[s].visibility = SegmentVisibility::Hidden;
    makeCurrent();
    Camera camera = m_scene.camera;
    try {
        if (m_dataDirty) {
            m_renderer->setData(m_data->ct, &*m_data->labels);
            m_dataDirty = false;
        }
        IdImage isolated = offscreenIdImage(alone, camera, probePx);
        if (pixelsOf(isolated) < wanted) {
            // Too small from here even uncovered: frame it.
            camera = framingCamera(segment);
            isolated = offscreenIdImage(alone, camera, probePx);
        }
        // Ghost what covers it, in rounds: a ghosted structure can uncover another one behind it.
        for (int round = 0; round < 3; ++round) {
            const IdImage seen = offscreenIdImage(shownScene(), camera, probePx);
            if (pixelsOf(seen) >= wanted)
                break;
            const std::vector<int> covering = occludersOf(isolated, seen, segment);
            if (covering.empty())
                break;
            m_revealGhosted.insert(m_revealGhosted.end(), covering.begin(), covering.end());
        }
    } catch (const std::exception& e) {
        m_lastError = QString::fromStdString(e.what());
    }
    doneCurrent();
    m_scene.touch();
    if (glm::length(camera.targetMm - m_scene.camera.targetMm) > 1e-9 ||
        std::abs(camera.distanceMm - m_scene.camera.distanceMm) > 1e-9)
        animateTo(camera);
    update();
}

} // namespace ves
