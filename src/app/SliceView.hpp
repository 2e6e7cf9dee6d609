#pragma once
// One cross-section view of the window (axial, coronal or sagittal): the CT's grey values under
// the shared window with the label map in the scene's colours and states (core/slice renderSlice),
// through the shared crosshair point (SliceViewState), with orientation letters, the slice
// position, the window, a scale bar and the crosshair lines of the other two slices drawn over it,
// and, when SliceViewState::leaderLabels says so for this view, labels with leader lines around the
// body, laid out by the same code as the 3D view's (core/labels, kept coherent from slice to slice).
// Input: left click selects the structure and moves the crosshair there (left drag keeps moving
// it), wheel / PageUp / PageDown / arrow keys step one voxel (Shift: ten), Ctrl + wheel zooms
// about the cursor, middle or Shift + left drag pans, right drag sets window and level, a right
// click without a drag opens the view's menu (Reset zoom), a double-click resets the zoom.
#include <cstdint>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include <QFont>
#include <QImage>
#include <QList>
#include <QWidget>

#include "core/io/Dataset.hpp"
#include "core/labels/LabelLayout.hpp"
#include "core/model/Scene.hpp"
#include "core/slice/SliceViewState.hpp"

class QAction;

namespace ves {

class SliceView : public QWidget {
    Q_OBJECT
public:
    SliceView(SliceOrientation orientation, Scene& scene, SliceViewState& state, QWidget* parent = nullptr);

    // The data set shown (nullptr: none); the zoom and pan start anew.
    void setData(const Dataset* dataset);
    SliceOrientation orientation() const { return m_orientation; }
    void setCaptionLanguage(const std::string& language) { m_language = language; }
    // Hover names (tooltip and hoverTextChanged); off during a quiz, where they would give it away.
    void setHoverCaptionsEnabled(bool enabled) { m_hoverCaptions = enabled; }
    // Actions appended to the view's right-click menu (window presets, label display, layouts).
    void setMenuActions(const QList<QAction*>& actions) { m_menuActions = actions; }

    // The frame of the image shown: device pixels of the widget, through the crosshair, at the
    // current zoom and pan; nullopt without data.
    std::optional<SliceGeometry> viewGeometry() const;
    // World point (mm, on the slice) under a point in widget (logical) coordinates.
    std::optional<glm::dvec3> worldAt(QPointF positionLogical) const;
    // Widget (logical) coordinates of a world point projected onto the slice.
    std::optional<QPointF> widgetPointOf(const glm::dvec3& worldMm) const;
    // The structure drawn under a widget point (dense segment index): -1 for none, unlabelled
    // tissue, outside the volume, or a hidden structure (not drawn, so not picked). A label's box
    // names its structure.
    int segmentAt(QPointF positionLogical) const;
    // Labels with leader lines in this view on or off (what its menu does); emits leaderLabelsToggled.
    void setLeaderLabels(bool shown);
    // The structure whose label's box holds a widget point, or -1.
    int labelSegmentAt(QPointF positionLogical) const;
    // The labels of the image shown (device px of the widget); empty when they are off.
    const LabelLayout& labelLayout() const { return m_labels; }
    // The name of a segment in the caption language ("Label N" when the description lacks it).
    QString segmentName(int segment) const;

    // The share of the view a fitted slice fills while the view shows labels with leader lines.
    static constexpr double kLabelledFit = 0.7;

    double zoom() const { return m_zoom; }
    glm::dvec2 panMm() const { return m_panMm; }
    void resetZoom();
    // Zooms by `factor` keeping the world point under `anchorLogical` where it is.
    void zoomBy(double factor, QPointF anchorLogical);

    // The view with its overlays at `sizePx` device pixels (the widget's size when empty).
    QImage renderImage(QSize sizePx = {});
    // Slice images rendered so far (a paint that changed nothing reuses the last one).
    int renderCount() const { return m_renders; }

    // The colour of this orientation, as a QColor.
    static QColor orientationColor(SliceOrientation orientation);

signals:
    // A click (press and release without a drag): the structure under it, or -1.
    void segmentClicked(int segment);
    // The same with Alt held (the crosshair stays): the structure to hide.
    void segmentAltClicked(int segment);
    // The view moved the crosshair (click, drag) or stepped its own slice.
    void crosshairMoved();
    // A right-button drag changed the shared window.
    void windowChanged();
    // The view's menu turned its labels with leader lines on or off (SliceViewState::leaderLabels).
    void leaderLabelsToggled();
    // What lies under the cursor: structure, world position and CT value ("" when leaving).
    void hoverTextChanged(const QString& text);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;
    // The frame shows which view the keys act on.
    void focusInEvent(QFocusEvent* event) override;
    void focusOutEvent(QFocusEvent* event) override;

private:
    // What a slice image depends on: its frame, the window, the label display and the states of
    // the segments (a hash of visibility, colour, selection and highlights).
    struct ImageKey {
        int widthPx = 0, heightPx = 0;
        double zoom = 0.0, panX = 0.0, panY = 0.0, positionMm = 0.0;
        double widthHu = 0.0, levelHu = 0.0;
        SliceLabelMode labels = SliceLabelMode::Fill;
        bool leaderLabels = false;
        std::string language;
        std::uint64_t segmentsHash = 0;
        const Dataset* data = nullptr;
        bool operator==(const ImageKey&) const = default;
    };
    ImageKey keyFor(const SliceGeometry& geometry) const;
    std::uint64_t segmentsHash() const;
    // The view painted into `painter` over a `sizePx` device-pixel image with ratio `dpr`.
    void paintView(QPainter& painter, QSize sizePx, double dpr, bool cacheImage);
    void paintOverlays(QPainter& painter, const SliceGeometry& geometry, double dpr, QSizeF sizeLogical) const;
    // Labels with leader lines, laid out on `slice` (device px, `dpr` per logical px); `previous`
    // for coherence with the last layout.
    LabelLayout layoutLabels(const SliceImage& slice, double dpr, const LabelLayout* previous) const;
    static void paintLabels(QPainter& painter, const LabelLayout& layout, double dpr);
    // The captions' font at `dpr` device px per logical px.
    static QFont labelFont(double dpr);
    // Renders the slice of `geometry` (into the cache when `cacheImage`), and its labels into
    // `labels` when they are on (kept as m_labels with the cache).
    QImage sliceImage(const SliceGeometry& geometry, bool cacheImage, double dpr, LabelLayout& labels);
    SliceGeometry geometryAt(QSize sizePx) const;
    void moveCrosshairTo(QPointF positionLogical);
    void step(int slices);
    void updateHover(QPointF positionLogical);
    void showMenu(QPoint globalPosition);

    SliceOrientation m_orientation;
    Scene& m_scene;
    SliceViewState& m_state;
    const Dataset* m_data = nullptr;
    std::string m_language;
    bool m_hoverCaptions = true;
    QList<QAction*> m_menuActions;
    double m_zoom = 1.0;
    glm::dvec2 m_panMm{0.0};
    // The last slice image and what it was rendered from.
    QImage m_image;
    ImageKey m_imageKey;
    LabelLayout m_labels; // of m_image
    int m_renders = 0;
    // Mouse: what the pressed button does, where it went down and was last.
    enum class Drag { None, Crosshair, Pan, Window };
    Drag m_drag = Drag::None;
    QPointF m_pressMouse, m_lastMouse;
    bool m_dragged = false;
    CtWindow m_windowAtPress;
    int m_wheelRemainder = 0; // angle delta (1/8 degrees) not yet turned into a step
};

} // namespace ves
