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
                        m_labels->update(*m_idMap, m_scene, m_data->anatomy, m_language, m_frameSizePx);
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
    // The composition setting stays as the user chose it: the lens composites importance-aware
    // inside whatever it says (Scene::importanceCompositionActive).
    m_scene.lens.enabled = enabled;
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
        if (m_scene.lens.enabled)
            drawLens(target); // beneath the labels, as on screen
        if (segmented && m_labelsVisible) {
            LabelOverlay overlay(13.0, scale);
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

Camera SceneCanvas::framingCamera(int segment) const
{
    if (!m_data || !m_data->labels || segment < 1 || static_cast<std::size_t>(segment) >= m_scene.segments.size())
        return m_scene.camera;
    if (m_segmentBounds.empty())
        m_segmentBounds = segmentWorldBounds(*m_data->labels);
    if (static_cast<std::size_t>(segment) >= m_segmentBounds.size())
        return m_scene.camera;
    const double aspect = static_cast<double>(std::max(1, width())) / std::max(1, height());
    return frameBox(m_scene.camera, m_segmentBounds[static_cast<std::size_t>(segment)], aspect, 0.6);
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
