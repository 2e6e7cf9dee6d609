// SceneCanvas: the OpenGL view of the scene: GL set-up, painting within the frame budget, the
// lens overlay and exported images. Input is in SceneCanvasInput.cpp, framing in SceneCanvasFraming.cpp.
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

void useOpenGl45CoreByDefault()
{
    QSurfaceFormat format;
    format.setVersion(4, 5);
    format.setProfile(QSurfaceFormat::CoreProfile);
    QSurfaceFormat::setDefaultFormat(format);
}

struct SceneCanvas::ViewImage {
    gl::Texture color;
    gl::Framebuffer framebuffer;
    glm::ivec2 sizePx{0};
};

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

void SceneCanvas::setLabelsVisible(bool visible)
{
    m_labelsVisible = visible;
    m_labelsDirty = true;
    update();
}

void SceneCanvas::setCaptionLanguage(const std::string& language)
{
    m_language = language;
    m_labelsDirty = true;
    update();
}

const LabelLayout* SceneCanvas::labelLayout() const
{
    return m_labels && m_labelsVisible ? &m_labels->layout() : nullptr;
}

std::map<int, int> SceneCanvas::visiblePixelCounts() const
{
    return m_idMap ? countVisiblePixels(toIdImage(*m_idMap)) : std::map<int, int>{};
}

SceneCanvas::~SceneCanvas()
{
    // GL objects must die with the context current.
    makeCurrent();
    m_labels.reset();
    m_shapes.reset();
    m_outline.reset();
    m_renderer.reset();
    m_image.reset();
    doneCurrent();
}

void SceneCanvas::setData(const Dataset* dataset)
{
    m_data = dataset;
    m_dataDirty = true;
    m_segmentBounds.clear();
    m_revealed = -1;
    m_revealGhosted.clear();
    if (m_labels)
        m_labels->reset();
    update();
}

void SceneCanvas::initializeGL()
{
    try {
        m_renderer = std::make_unique<VolumeRenderer>();
        m_shapes = std::make_unique<ShapeRenderer>();
        m_outline = std::make_unique<SelectionOutline>();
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
            m_progress = {};
        }
        const qreal dpr = devicePixelRatioF();
        const glm::ivec2 sizePx(static_cast<int>(std::lround(width() * dpr)),
                                static_cast<int>(std::lround(height() * dpr)));
        const bool segmented = m_data && m_data->labels;
        const RenderTarget image{ensureImage(sizePx), sizePx.x, sizePx.y};
        const NewIdMap newIdMap = renderWithinBudget(image, segmented);
        m_frameSizePx = sizePx;

        // What the image holds, then what is drawn over it from the last ID map.
        const RenderTarget target{defaultFramebufferObject(), sizePx.x, sizePx.y};
        glBlitNamedFramebuffer(image.framebuffer, target.framebuffer, 0, 0, sizePx.x, sizePx.y, 0, 0, sizePx.x,
                               sizePx.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        if (segmented && m_idMap) {
            // The selection (or the quiz's highlight) outlined from the ID map, beneath the labels.
            if (m_outline && m_scene.selectedSegment > 0)
                m_outline->draw(*m_idMap, m_scene.selectedSegment, target, static_cast<float>(2.0 * dpr));
        }
        drawSlicePlanes(target);
        if (!m_fullFrameNow)
            drawCutHandles(target); // not in pictures of the view (renderImage)
        // The lens ring goes beneath the labels, so that it never runs across their text.
        if (m_scene.lens.enabled)
            drawLens(target);
        if (segmented && m_idMap) {
            if (m_labelsVisible) {
                if (!m_labels || m_labelsDpr != dpr) {
                    try {
                        m_labels = std::make_unique<LabelOverlay>(13.0, dpr);
                        m_labelsDpr = dpr;
                        m_labelsDirty = true;
                    } catch (const std::exception& e) {
                        // No font: the view works without labels; say so once.
                        m_labelsVisible = false;
                        m_lastError = tr("Labels are switched off: %1").arg(QString::fromStdString(e.what()));
                        emit renderFailed(m_lastError);
                    }
                }
                if (m_labels && m_labelsVisible) {
                    // The layout follows complete ID maps (interaction frames and full frames):
                    // a preview's map would move the labels twice for one change (and, through the
                    // layout's memory of the last frame, leave them off their place); placing labels
                    // again on the same map would only cost time while a frame is refined.
                    if (newIdMap == NewIdMap::Complete || m_labelsDirty)
                        m_labels->update(*m_idMap, m_scene, m_data->anatomy, m_language, m_frameSizePx,
                                         &m_data->ct.grid);
                    m_labelsDirty = false;
                    m_labels->draw(target);
                }
            }
        } else if (!segmented) {
            m_idMap.reset();
        }
        // A paint that shows a complete image (a finished full frame, shown again or not, or an
        // interaction frame) counts as a frame; a preview or a partly refined image does not.
        if (!m_progress.refining)
            ++m_frames;
        if (m_progress.refining)
            QTimer::singleShot(0, this, [this] { update(); }); // the next bands, after pending input
    } catch (const std::exception& e) {
        m_lastError = QString::fromStdString(e.what());
        m_dataDirty = false;
        m_progress = {};
        emit renderFailed(m_lastError);
    }
}

unsigned SceneCanvas::ensureImage(glm::ivec2 sizePx)
{
    if (m_image && m_image->sizePx == sizePx)
        return m_image->framebuffer.id();
    m_image.reset();
    auto image = std::make_unique<ViewImage>();
    image->color = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(image->color.id(), 1, GL_RGBA8, sizePx.x, sizePx.y);
    image->framebuffer = gl::createFramebuffer();
    glNamedFramebufferTexture(image->framebuffer.id(), GL_COLOR_ATTACHMENT0, image->color.id(), 0);
    gl::checkGlError("allocating the view's image");
    image->sizePx = sizePx;
    m_image = std::move(image);
    m_progress = {};
    return m_image->framebuffer.id();
}

SceneCanvas::NewIdMap SceneCanvas::renderWithinBudget(const RenderTarget& image, bool segmented)
{
    using Clock = std::chrono::steady_clock;
    const auto elapsedMs = [](Clock::time_point t0) {
        return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    };
    const Scene& shown = shownScene();
    const double pixels = static_cast<double>(image.width) * image.height;
    RenderOptions options;
    options.idMap = segmented;
    const auto finish = [&](NewIdMap kind) {
        if (segmented)
            m_idMap = std::make_unique<IdMap>(m_renderer->readIdMap());
        return kind;
    };
    const auto renderReduced = [&](double scale) {
        // The whole view at reduced quality, its resolution picked so that it fits the budget.
        options.resolutionScale = scale;
        options.sampleScale = m_scene.settings.interactionSamples;
        m_lastResolutionScale = scale;
        glFinish();
        const auto t0 = Clock::now();
        m_renderer->render(shown, image, options);
        glFinish();
        const double ms = elapsedMs(t0);
        m_reducedMsPerPixel = ms / std::max(1.0, pixels * scale * scale);
    };
    const auto budgetScale = [&] {
        const double byBudget = std::sqrt(m_frameBudgetMs / std::max(1e-9, m_reducedMsPerPixel * pixels));
        return std::clamp(byBudget, kMinInteractionScale,
                          std::max(kMinInteractionScale, m_scene.settings.interactionResolution));
    };

    const std::uint64_t key = m_scene.revision;
    if (m_interacting) {
        // While the user drags: one reduced frame per paint, within the budget.
        renderReduced(m_reducedMsPerPixel > 0.0 ? budgetScale() : kFirstReducedScale);
        m_progress = {};
        m_progress.revision = key;
        m_progress.reducedShown = true;
        return finish(NewIdMap::Complete);
    }
    if (!m_progress.refining && m_progress.complete && m_progress.revision == key)
        return NewIdMap::None; // the image is the full frame of this scene
    if (m_fullFrameNow)
        m_progress = {}; // a refinement under way is replaced by the whole frame
    NewIdMap newIdMap = NewIdMap::None;
    if (m_progress.revision != key || (!m_progress.refining && !m_progress.reducedShown)) {
        // A new state. Rendered whole when that fits the budget (measured on earlier frames), else
        // a reduced preview now and the full frame in bands, one paint at a time.
        m_progress = {};
        m_progress.revision = key;
        if (m_fullFrameNow || (m_fullMsPerPixel > 0.0 && m_fullMsPerPixel * pixels <= m_frameBudgetMs)) {
            glFinish();
            const auto t0 = Clock::now();
            m_renderer->render(shown, image, options);
            glFinish();
            m_fullMsPerPixel = elapsedMs(t0) / std::max(1.0, pixels);
            m_lastResolutionScale = 1.0;
            m_progress.complete = true;
            return finish(NewIdMap::Complete);
        }
        renderReduced(m_reducedMsPerPixel > 0.0 ? budgetScale() : kFirstReducedScale);
        m_progress.reducedShown = true;
        newIdMap = finish(NewIdMap::Preview);
    }
    if (!m_progress.refining) {
        // The image shows a reduced frame of this state (a preview or the last interaction frame):
        // refine it from the top of the view down.
        m_progress.refining = true;
        m_progress.nextRowTop = image.height;
        m_bandMsPerPixel =
            std::max(m_fullMsPerPixel, m_reducedMsPerPixel / std::max(0.05, m_scene.settings.interactionSamples));
        if (newIdMap != NewIdMap::None)
            return newIdMap; // the preview was this paint's work
    }
    // Refinement: full-quality bands of about kBandMs each until this paint's budget is spent. The
    // cost per pixel varies over the view (background is cheap): each band is sized by the dearest
    // recent one, which decays slowly, so that no band overshoots by much.
    const auto paintStart = Clock::now();
    const double bandMs = std::min(kBandMs, 0.5 * m_frameBudgetMs);
    do { // at least one band per paint
        const double msPerRow = std::max(1e-6, m_bandMsPerPixel * image.width);
        const int rows = std::min(std::max(static_cast<int>(bandMs / msPerRow), kMinBandRows), m_progress.nextRowTop);
        const int bottom = m_progress.nextRowTop - rows;
        options.tilePx = {0, bottom, image.width, rows};
        glFinish();
        const auto t0 = Clock::now();
        m_renderer->render(shown, image, options);
        glFinish();
        const double msPerPixel = elapsedMs(t0) / std::max(1.0, static_cast<double>(rows) * image.width);
        m_bandMsPerPixel = std::max(msPerPixel, 0.85 * m_bandMsPerPixel);
        m_fullMsPerPixel = std::max(m_fullMsPerPixel * 0.9, msPerPixel);
        m_progress.nextRowTop = bottom;
    } while (m_progress.nextRowTop > 0 && elapsedMs(paintStart) < m_frameBudgetMs - bandMs);
    if (m_progress.nextRowTop > 0)
        return NewIdMap::None;
    m_progress.refining = false;
    m_progress.complete = true;
    return finish(NewIdMap::Complete);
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
        // The view as shown, at full quality: this paint renders the whole frame, whatever it costs.
        m_interacting = false;
        m_fullFrameNow = true;
        QImage shown = grabFramebuffer();
        m_fullFrameNow = false;
        return shown;
    }
    if (!m_renderer || !m_data)
        return {};
    QImage image;
    m_progress = {}; // as above: the export reuses the renderer's targets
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
        m_renderer->render(shownScene(), target, options);
        // Captions and the outline scale with the export as they would on a screen of that density.
        const double scale = std::max(1.0, static_cast<double>(sizePx.width()) / std::max(1, width()));
        if (segmented && m_outline && m_scene.selectedSegment > 0)
            m_outline->draw(m_renderer->readIdMap(), m_scene.selectedSegment, target, static_cast<float>(2.0 * scale));
        drawSlicePlanes(target);
        if (m_scene.lens.enabled)
            drawLens(target); // beneath the labels, as on screen
        if (segmented && m_labelsVisible) {
            LabelOverlay overlay(13.0, scale);
            overlay.update(m_renderer->readIdMap(), m_scene, m_data->anatomy, m_language, &m_data->ct.grid);
            overlay.draw(target);
        }
        image = fbo.toImage();
    } catch (const std::exception& e) {
        m_lastError = QString::fromStdString(e.what());
    }
    doneCurrent();
    return image;
}

} // namespace ves
