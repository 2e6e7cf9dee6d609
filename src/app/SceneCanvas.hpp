#pragma once
// The OpenGL canvas: a QOpenGLWidget adapter that gives the renderer its context and framebuffer,
// and turns mouse input into camera changes on the shared scene.
#include <algorithm>
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <QOpenGLWidget>
#include <QPoint>
#include <QTimer>
#include <QVariantAnimation>

#include "core/io/Dataset.hpp"
#include "core/labels/LabelLayout.hpp"
#include "core/model/Scene.hpp"
#include "core/model/SegmentFraming.hpp"
#include "core/slice/SliceViewState.hpp"

namespace ves {

// The context every canvas needs (OpenGL 4.5 core) as the default format; call before QApplication.
void useOpenGl45CoreByDefault();

class VolumeRenderer;
class LabelOverlay;
class ShapeRenderer;
class SelectionOutline;
struct RenderTarget;
struct IdMap;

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
    // Ray-casting time one paint may spend (ms); tests shrink it to force the progressive path.
    void setFrameBudgetMs(double ms) { m_frameBudgetMs = std::max(0.01, ms); }
    double frameBudgetMs() const { return m_frameBudgetMs; }
    // True while a full frame is being refined in bands (a reduced image is shown meanwhile).
    bool refining() const { return m_progress.refining; }
    // Resolution scale of the last frame rendered whole (1 = full resolution).
    double lastResolutionScale() const { return m_lastResolutionScale; }
    static constexpr double kMinInteractionScaleForTests() { return kMinInteractionScale; }

    // Labels with leader lines over the view (L1, L2); on by default for segmented data.
    void setLabelsVisible(bool visible);
    bool labelsVisible() const { return m_labelsVisible; }
    void setCaptionLanguage(const std::string& language);
    // Placed labels of the last frame (device pixels, y down); empty without labels.
    const LabelLayout* labelLayout() const;
    // The segment under a point in widget (logical) coordinates: a label's box first, then the
    // organ through the ID map; -1 for nothing or unlabelled tissue. Works at any device pixel
    // ratio and after resizes (the map and layout are those of the last frame).
    int segmentAt(QPointF positionLogical) const;
    // The surface point under a point in widget coordinates (world mm), from the last frame's ID
    // map depth (pointAtDepth), and the segment there (0 for unlabelled tissue); nullopt where the
    // ray hits nothing. Where pins go.
    std::optional<glm::dvec3> surfacePointAt(QPointF positionLogical, int* segment = nullptr) const;
    // The centre of a placed label's box in widget (logical) coordinates, if it is placed.
    std::optional<QPointF> labelCentre(int segment) const;

    // The slice views' state: in a layout with slices and with planesIn3d, the three slice planes
    // are outlined over the 3D view in their colours (nullptr: never). The state outlives the canvas.
    void setSlicePlanes(const SliceViewState* state) { m_slicePlanes = state; }
    // Outlines of the slice planes as the last paint drew them: device pixels, y down, four
    // corners each (axial, coronal, sagittal); empty when none were drawn.
    const std::vector<std::array<glm::vec2, 4>>& slicePlaneOutlinesPx() const { return m_slicePlaneOutlinesPx; }

    // Hover tooltips with the structure's name (off during a quiz, where they would give it away).
    void setHoverCaptionsEnabled(bool enabled) { m_hoverCaptions = enabled; }
    // Pixels per segment in the last frame's ID map (ID-map pixels; empty before the first frame).
    std::map<int, int> visiblePixelCounts() const;

    // Focus lens (I3): drawn on the view plane; drag inside to move it, drag its rim to resize
    // (or Ctrl + wheel). Inside it the composition is importance-aware and outside it plain,
    // whatever the composition setting, which is left as the user chose it and applies again when
    // the lens is off (Scene::importanceCompositionActive).
    void setLensEnabled(bool enabled);
    // The lens in widget (logical) coordinates: centre and radius.
    QPointF lensCentre() const;
    double lensRadius() const;

    // The view rendered at full quality with its labels, at `sizePx` device pixels (the view's own
    // size when empty); a null image when rendering fails (lastError() says why).
    QImage renderImage(QSize sizePx = {});

    // Moves the camera to `target` in a short animation (I4); the last frame is full quality.
    void animateTo(const Camera& target, int durationMs = 350);
    bool animating() const;

    // Frames a structure (a dense segment index): the camera keeps its direction and moves, in an
    // animation, so that the structure's world bounding box (from the label map) fills the central
    // 60 % of the view. Double-clicking an organ does this; the tree's "Show me" can call it.
    // Returns false (and does nothing) for segment 0, an unknown one or one without voxels.
    // Frames several structures together (a system: the box around all of them); false when none
    // has voxels.
    bool frameSegments(const std::vector<std::size_t>& segments);
    bool frameSegment(int segment);
    // The camera frameSegment would move to (the current one when it would not move).
    Camera framingCamera(int segment) const;
    // The world box of every segment of the data shown (segmentWorldBounds, computed once per data
    // set); empty without a label map.
    const std::vector<WorldBox>& segmentBounds() const;

    // A handle that drags a cut: an axis-aligned cut plane (`plane`, its index in Scene::cuts) or
    // a face of the crop box (`plane` -1, `upperFace` its max side), along world axis `axis`.
    // Where the window shows it: its dot at `centreLogical` (widget px) and the screen motion of
    // one mm along its outward `normal`, `pxPerMm`.
    struct CutHandle {
        int plane = -1;
        int axis = 0;
        bool upperFace = false;
        glm::dvec3 pointMm{0.0}, normal{0.0};
        glm::dvec2 centreLogical{0.0}, pxPerMm{0.0};
    };
    // The handles the view shows now (none without cuts or data; none for a face seen edge-on).
    std::vector<CutHandle> cutHandles() const;

    // Shows a highlighted structure (the quiz's) so that it covers at least revealPixelTarget()
    // pixels: when it is smaller on screen it is framed (animated), and the structures that cover
    // it in that view are ghosted while it is revealed (in what the view renders only: the scene's
    // states, and so the tree, are left alone). -1 ends the reveal. Renders two or three small
    // offscreen ID maps to find the covering structures; needs the data set shown.
    void revealSegment(int segment);
    int revealedSegment() const { return m_revealed; }
    // The structures ghosted for the reveal (dense segment indices).
    const std::vector<int>& revealGhosted() const { return m_revealGhosted; }
    // revealPixelTarget of the view's device-pixel size.
    int revealPixelTarget() const;

signals:
    void renderFailed(const QString& message);
    // A click (press and release without a drag): the segment of the label or organ under it, or
    // -1 for nothing (background, unlabelled tissue).
    void segmentClicked(int segment);
    // The same with Alt held: the structure to hide.
    void segmentAltClicked(int segment);
    // A click with Shift held: place a pin at that point (widget coordinates).
    void pinRequested(QPointF positionLogical);
    // The lens was moved, resized or switched.
    void lensChanged();
    // A cut plane or a crop face was dragged by its handle (Scene::cuts changed).
    void cutsChanged();

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    Scene& m_scene;
    const Dataset* m_data = nullptr;
    bool m_dataDirty = false;
    std::unique_ptr<VolumeRenderer> m_renderer;
    std::unique_ptr<LabelOverlay> m_labels;
    std::unique_ptr<IdMap> m_idMap; // of the last frame
    double m_labelsDpr = 0.0;       // device pixel ratio the overlay's font was made for
    glm::ivec2 m_frameSizePx{0};    // device pixels of the last frame
    bool m_labelsVisible = true;
    bool m_hoverCaptions = true;
    std::string m_language;
    QPoint m_pressMouse;
    bool m_dragged = false;
    void updateHover(QPointF positionLogical);
    enum class Drag { None, Rotate, Pan, MoveLens, ResizeLens, MoveCut };
    Drag m_drag = Drag::None;
    Drag lensDragAt(QPointF positionLogical) const;
    void drawLens(const RenderTarget& target);
    // The cuts' handles (SceneCanvasCutHandles.cpp): drawn over the view, dragged by the mouse.
    void drawCutHandles(const RenderTarget& target);
    // The handle whose dot is nearest to a widget point, within grabbing distance.
    std::optional<CutHandle> cutHandleAt(QPointF positionLogical) const;
    void dragCutHandle(const CutHandle& handle, QPointF deltaLogical);
    std::optional<CutHandle> m_draggedCut; // the handle being dragged

    // The slice planes' outlines over the view (SceneCanvasSlicePlanes.cpp).
    void drawSlicePlanes(const RenderTarget& target);
    const SliceViewState* m_slicePlanes = nullptr;
    std::vector<std::array<glm::vec2, 4>> m_slicePlaneOutlinesPx;
    // Without a renderer (no OpenGL 4.5, a shader that failed to build) the view says why instead
    // of staying black; QPainter needs only OpenGL 2.
    void paintUnavailable();
    std::unique_ptr<ShapeRenderer> m_shapes;
    std::unique_ptr<SelectionOutline> m_outline;
    // The scene as the view renders it: m_scene, with the reveal's ghosting applied.
    const Scene& shownScene();
    Scene m_shownScene;
    int m_revealed = -1;
    std::vector<int> m_revealGhosted;
    // ID map of `scene` seen through `camera`, offscreen at `sizePx`; needs the context current.
    IdImage offscreenIdImage(const Scene& scene, const Camera& camera, QSize sizePx);
    // World boxes of every segment, computed on first use for the data set shown.
    mutable std::vector<WorldBox> m_segmentBounds;
    QVariantAnimation* m_animation = nullptr;
    Camera m_animationFrom, m_animationTo;
    void beginInteraction();
    QPoint m_lastMouse;
    bool m_interacting = false;
    QTimer m_idleTimer; // full quality once the user has paused this long
    int m_frames = 0;

    // A window that never freezes (R10): each paint spends at most about kFrameBudgetMs ray
    // casting. While the user drags, the view is rendered whole at the resolution that fits the
    // budget (measured cost per pixel, at most the interaction resolution setting). A full frame
    // that does not fit is shown as a reduced preview first and then refined in bands of rows, one
    // paint each, the event loop running in between; frameCount() counts the paints that show a
    // complete image (interaction frames, finished full frames), not previews or partial ones. The image lives in a
    // framebuffer of the canvas so that the overlays (outline, labels, lens) can be drawn over it anew on every paint.
    static constexpr double kDefaultFrameBudgetMs = 40.0;
    double m_frameBudgetMs = kDefaultFrameBudgetMs;
    double m_lastResolutionScale = 1.0;
    static constexpr double kMinInteractionScale = 0.15;
    static constexpr double kFirstReducedScale = 0.25; // before any frame was measured
    static constexpr int kMinBandRows = 4;
    static constexpr double kBandMs = 12.0; // target ray-casting time of one band of a refinement
    struct Progress {
        std::uint64_t revision = 0; // scene revision the image is of
        bool reducedShown = false;  // the image holds a reduced frame of this revision
        bool refining = false;      // bands still to render
        bool complete = false;      // the image is this revision's full frame
        int nextRowTop = 0;         // device rows [0, nextRowTop) still to render (bottom-up rows)
    };
    Progress m_progress;
    // Measured ray-casting cost per pixel, full and reduced quality (0 = not yet), and the estimate
    // that sizes the next band.
    double m_fullMsPerPixel = 0.0, m_reducedMsPerPixel = 0.0, m_bandMsPerPixel = 0.0;
    bool m_labelsDirty = true;
    bool m_fullFrameNow = false; // renderImage(): the next paint renders the full frame whole
    struct ViewImage;            // framebuffer and colour texture (GL types stay out of this header)
    std::unique_ptr<ViewImage> m_image;
    // The view's image at `sizePx` device pixels (made anew when the size changes); its framebuffer.
    unsigned ensureImage(glm::ivec2 sizePx);
    // Renders what this paint can afford into `image`; says whether a new ID map (m_idMap) came
    // with it, and whether that is a preview's or a complete image's.
    enum class NewIdMap { None, Preview, Complete };
    NewIdMap renderWithinBudget(const RenderTarget& image, bool segmented);
    QString m_lastError;
};

} // namespace ves
