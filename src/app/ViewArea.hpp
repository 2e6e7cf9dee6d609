#pragma once
// The window's central area: the 3D canvas and the three slice views, arranged by the layout of
// SliceViewState (3D only, four-up, one slice large). The views are made once and shown or hidden,
// never re-parented (the canvas keeps its GL context).
#include <array>

#include <QImage>
#include <QWidget>

#include "core/io/Dataset.hpp"
#include "core/model/Scene.hpp"
#include "core/slice/SliceViewState.hpp"

class QGridLayout;

namespace ves {

class SceneCanvas;
class SliceView;

class ViewArea : public QWidget {
    Q_OBJECT
public:
    // `canvas` becomes a child of the area.
    ViewArea(SceneCanvas* canvas, Scene& scene, SliceViewState& state, QWidget* parent = nullptr);

    void setData(const Dataset* dataset);
    // Shows the views of state.layout (and state.largeSlice).
    void applyLayout();
    SliceView* sliceView(SliceOrientation orientation) const;
    // Repaints the slice views that are shown (each renders again only if what it shows changed).
    void updateSlices();
    // The views shown, composed as on screen, at `sizePx` device pixels (the area's size when
    // empty): the 3D view rendered at full quality with its labels, the slices with their overlays.
    // A null image when the 3D view fails to render.
    QImage renderImage(QSize sizePx = {});

private:
    SceneCanvas* m_canvas;
    SliceViewState& m_state;
    std::array<SliceView*, 3> m_slices{}; // axial, coronal, sagittal
    QGridLayout* m_grid = nullptr;
};

} // namespace ves
