#pragma once
// The Cuts panel: a cut plane along the axial, coronal or sagittal slice planes at a position
// (slider, one voxel a step, shown in mm), which side it removes (the side facing the camera, or
// a fixed one), what the cut faces show (the CT under a window, or the label colours), and a crop
// box with six sliders in world mm. It edits `scene.cuts` (core/model/Cuts.hpp), which the
// renderer, the sessions and the CLI share; the crop box's handles are these sliders (no handles
// are drawn in the 3D view).
//
// Invariants: every control writes the scene's cuts, bumps scene.touch() and emits cutsChanged()
// once; refresh() shows the scene's cuts without writing or emitting; the panel never produces
// cuts that invalidReason refuses (a crop box keeps min < max along every axis).
#include <array>

#include <QWidget>

#include "core/model/Scene.hpp"
#include "core/model/Volume.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;

namespace ves {

class CutPanel : public QWidget {
    Q_OBJECT
public:
    explicit CutPanel(Scene& scene, QWidget* parent = nullptr);

    // The volume whose extent the sliders span (null: no data, controls disabled). Resets the
    // slider ranges; the scene's cuts are shown as they are.
    void setVolume(const VolumeGrid* grid);

    QCheckBox* cutCheck() const { return m_cut; }
    QComboBox* orientationCombo() const { return m_orientation; }
    QSlider* positionSlider() const { return m_position; }
    QComboBox* sideCombo() const { return m_side; }
    QComboBox* faceCombo() const { return m_face; }
    QComboBox* windowCombo() const { return m_window; }
    QCheckBox* cropCheck() const { return m_crop; }
    // Crop sliders in order x min, x max, y min, y max, z min, z max (whole mm).
    QSlider* cropSlider(int index) const { return m_cropSliders.at(static_cast<std::size_t>(index)); }

public slots:
    // Shows the scene's cuts (after a session load or a new data set); writes and emits nothing.
    void refresh();

signals:
    void cutsChanged();

private:
    void writeCut();
    void writeCrop(int movedSlider);
    void writeFace();
    void updateRanges();
    void updateLabels();
    double slicePositionMm(int orientation, int index) const;

    Scene& m_scene;
    const VolumeGrid* m_grid = nullptr;
    QCheckBox* m_cut = nullptr;
    QComboBox* m_orientation = nullptr;
    QSlider* m_position = nullptr;
    QLabel* m_positionLabel = nullptr;
    QComboBox* m_side = nullptr;
    QComboBox* m_face = nullptr;
    QComboBox* m_window = nullptr;
    QCheckBox* m_crop = nullptr;
    std::array<QSlider*, 6> m_cropSliders{};
    std::array<QLabel*, 6> m_cropLabels{};
    bool m_refreshing = false;
};

} // namespace ves
