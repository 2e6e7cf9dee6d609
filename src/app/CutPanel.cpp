#include "app/CutPanel.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include "core/slice/SliceGeometry.hpp"

namespace ves {

namespace {

// The orientations in the combo's order, with the world axis of their normal.
constexpr SliceOrientation kOrientations[] = {SliceOrientation::Axial, SliceOrientation::Coronal,
                                              SliceOrientation::Sagittal};
constexpr CutSide kSides[] = {CutSide::FacingCamera, CutSide::Positive, CutSide::Negative};
constexpr CtWindow kWindows[] = {kSoftTissueWindow, kLungWindow, kBoneWindow};

QString mm(double value)
{
    return QString::number(value, 'f', 1) + QStringLiteral(" mm");
}

} // namespace

CutPanel::CutPanel(Scene& scene, QWidget* parent) : QWidget(parent), m_scene(scene)
{
    auto* layout = new QVBoxLayout(this);

    auto* cutBox = new QGroupBox(tr("Cut plane"), this);
    auto* cutForm = new QFormLayout(cutBox);
    m_cut = new QCheckBox(tr("&Cut the body open"), cutBox);
    m_cut->setObjectName("cutEnabled");
    m_cut->setToolTip(tr("Removes everything on one side of a slice plane; the cut face shows the CT"));
    cutForm->addRow(m_cut);
    m_orientation = new QComboBox(cutBox);
    m_orientation->setObjectName("cutOrientation");
    m_orientation->addItems(
        {tr("Axial (across the body)"), tr("Coronal (front to back)"), tr("Sagittal (left to right)")});
    m_orientation->setCurrentIndex(1);
    m_orientation->setToolTip(tr("The slice plane to cut along"));
    cutForm->addRow(tr("&Plane:"), m_orientation);
    m_position = new QSlider(Qt::Horizontal, cutBox);
    m_position->setObjectName("cutPosition");
    m_position->setToolTip(tr("Where the plane lies, one voxel a step (mm along the plane's world axis, RAS)"));
    m_positionLabel = new QLabel(cutBox);
    auto* positionRow = new QHBoxLayout;
    positionRow->addWidget(m_position, 1);
    positionRow->addWidget(m_positionLabel);
    cutForm->addRow(tr("Position:"), positionRow);
    m_side = new QComboBox(cutBox);
    m_side->setObjectName("cutSide");
    m_side->addItems({tr("The side facing the camera"), tr("Superior / anterior / right side"),
                      tr("Inferior / posterior / left side")});
    m_side->setToolTip(tr("Which half goes: the one towards the camera (orbit to open the body from "
                          "elsewhere), or always the same one (flip)"));
    cutForm->addRow(tr("&Remove:"), m_side);
    layout->addWidget(cutBox);

    auto* faceBox = new QGroupBox(tr("Cut faces"), this);
    auto* faceForm = new QFormLayout(faceBox);
    m_face = new QComboBox(faceBox);
    m_face->setObjectName("cutFace");
    m_face->addItems({tr("CT grey values"), tr("Structure colours")});
    m_face->setToolTip(tr("What the cut faces show: the CT under the window, or the colours of the "
                          "structures cut (CT grey where none is shown)"));
    faceForm->addRow(tr("&Show:"), m_face);
    m_window = new QComboBox(faceBox);
    m_window->setObjectName("cutWindow");
    m_window->addItems({tr("Soft tissue (W400 L40)"), tr("Lung (W1500 L-600)"), tr("Bone (W1800 L400)")});
    m_window->setToolTip(tr("The CT window of the cut faces (width and level in HU)"));
    faceForm->addRow(tr("&Window:"), m_window);
    layout->addWidget(faceBox);

    auto* cropBox = new QGroupBox(tr("Crop box"), this);
    auto* cropForm = new QFormLayout(cropBox);
    m_crop = new QCheckBox(tr("&Keep only a box"), cropBox);
    m_crop->setObjectName("cropEnabled");
    m_crop->setToolTip(tr("Removes everything outside a box; its faces show the CT like cuts"));
    cropForm->addRow(m_crop);
    const QString names[] = {tr("Right from:"),  tr("Right to:"),      tr("Anterior from:"),
                             tr("Anterior to:"), tr("Superior from:"), tr("Superior to:")};
    for (int i = 0; i < 6; ++i) {
        auto* slider = new QSlider(Qt::Horizontal, cropBox);
        slider->setObjectName(QStringLiteral("crop%1%2").arg(QChar("xyz"[i / 2])).arg(i % 2 ? "Max" : "Min"));
        slider->setToolTip(tr("A face of the crop box, in whole mm along world %1 (RAS)").arg(QChar("xyz"[i / 2])));
        auto* label = new QLabel(cropBox);
        auto* row = new QHBoxLayout;
        row->addWidget(slider, 1);
        row->addWidget(label);
        cropForm->addRow(names[i], row);
        m_cropSliders[static_cast<std::size_t>(i)] = slider;
        m_cropLabels[static_cast<std::size_t>(i)] = label;
        connect(slider, &QSlider::valueChanged, this, [this, i] { writeCrop(i); });
    }
    layout->addWidget(cropBox);
    layout->addStretch(1);

    connect(m_cut, &QCheckBox::toggled, this, [this] { writeCut(); });
    connect(m_orientation, &QComboBox::currentIndexChanged, this, [this] {
        if (m_refreshing)
            return;
        updateRanges(); // a new plane starts at the volume's centre
        writeCut();
    });
    connect(m_position, &QSlider::valueChanged, this, [this] { writeCut(); });
    connect(m_side, &QComboBox::currentIndexChanged, this, [this] { writeCut(); });
    connect(m_face, &QComboBox::currentIndexChanged, this, [this] { writeFace(); });
    connect(m_window, &QComboBox::currentIndexChanged, this, [this] { writeFace(); });
    connect(m_crop, &QCheckBox::toggled, this, [this] { writeCrop(-1); });
    setVolume(nullptr);
}

double CutPanel::slicePositionMm(int orientation, int index) const
{
    if (!m_grid)
        return 0.0;
    const SliceGeometry g = SliceGeometry::atCentre(*m_grid, kOrientations[orientation]);
    return g.positionOfSliceMm(std::clamp(index, 0, g.sliceCount() - 1));
}

void CutPanel::setVolume(const VolumeGrid* grid)
{
    m_grid = grid;
    setEnabled(grid != nullptr);
    updateRanges();
    const QSignalBlocker blockCrop(m_crop);
    glm::dvec3 low(0.0), high(0.0);
    if (m_grid)
        voxelBoxMm(*m_grid, low, high);
    for (int i = 0; i < 6; ++i) {
        QSlider* s = m_cropSliders[static_cast<std::size_t>(i)];
        const QSignalBlocker block(s);
        s->setRange(static_cast<int>(std::floor(low[i / 2])), static_cast<int>(std::ceil(high[i / 2])));
        s->setValue(i % 2 ? s->maximum() : s->minimum());
    }
    refresh();
}

void CutPanel::updateRanges()
{
    const QSignalBlocker block(m_position);
    if (!m_grid) {
        m_position->setRange(0, 0);
        return;
    }
    const SliceGeometry g = SliceGeometry::atCentre(*m_grid, kOrientations[m_orientation->currentIndex()]);
    m_position->setRange(0, g.sliceCount() - 1);
    m_position->setValue(g.sliceIndex());
    updateLabels();
}

void CutPanel::updateLabels()
{
    m_positionLabel->setText(mm(slicePositionMm(m_orientation->currentIndex(), m_position->value())));
    for (int i = 0; i < 6; ++i)
        m_cropLabels[static_cast<std::size_t>(i)]->setText(mm(m_cropSliders[static_cast<std::size_t>(i)]->value()));
}

void CutPanel::refresh()
{
    m_refreshing = true;
    const Cuts& cuts = m_scene.cuts;
    {
        const QSignalBlocker b1(m_cut), b2(m_orientation), b3(m_position), b4(m_side);
        // The panel edits the first plane when it lies along a slice plane.
        const bool shown = !cuts.planes.empty() && cuts.planes.front().worldAxis() >= 0;
        m_cut->setChecked(shown);
        if (shown) {
            const CutPlane& plane = cuts.planes.front();
            for (int o = 0; o < 3; ++o)
                if (normalWorldAxis(kOrientations[o]) == plane.worldAxis())
                    m_orientation->setCurrentIndex(o);
            if (m_grid) {
                const SliceGeometry g = SliceGeometry::atCentre(*m_grid, kOrientations[m_orientation->currentIndex()]);
                m_position->setRange(0, g.sliceCount() - 1);
                m_position->setValue(g.atPositionMm(plane.positionMm()).sliceIndex());
            }
            // A plane with a flipped normal removes the other fixed side.
            CutSide side = plane.removes;
            if (plane.normal[plane.worldAxis()] < 0.0 && side != CutSide::FacingCamera)
                side = side == CutSide::Positive ? CutSide::Negative : CutSide::Positive;
            m_side->setCurrentIndex(
                static_cast<int>(std::find(std::begin(kSides), std::end(kSides), side) - std::begin(kSides)));
        }
    }
    {
        const QSignalBlocker b1(m_face), b2(m_window);
        m_face->setCurrentIndex(cuts.face == CutFace::Labels ? 1 : 0);
        for (int w = 0; w < 3; ++w)
            if (kWindows[w].widthHu == cuts.window.widthHu && kWindows[w].levelHu == cuts.window.levelHu)
                m_window->setCurrentIndex(w);
    }
    {
        const QSignalBlocker b(m_crop);
        m_crop->setChecked(cuts.crop.enabled);
        if (cuts.crop.enabled)
            for (int i = 0; i < 6; ++i) {
                QSlider* s = m_cropSliders[static_cast<std::size_t>(i)];
                const QSignalBlocker block(s);
                const double v = i % 2 ? cuts.crop.maxMm[i / 2] : cuts.crop.minMm[i / 2];
                s->setValue(static_cast<int>(i % 2 ? std::ceil(v) : std::floor(v)));
            }
    }
    updateLabels();
    m_refreshing = false;
}

void CutPanel::writeCut()
{
    if (m_refreshing)
        return;
    std::vector<CutPlane>& planes = m_scene.cuts.planes;
    // The panel's plane is the first; planes beyond it (from a session or the CLI) are kept.
    if (!planes.empty() && planes.front().worldAxis() >= 0)
        planes.erase(planes.begin());
    if (m_cut->isChecked()) {
        const int o = m_orientation->currentIndex();
        planes.insert(planes.begin(), CutPlane::alongWorldAxis(normalWorldAxis(kOrientations[o]),
                                                               slicePositionMm(o, m_position->value()),
                                                               kSides[m_side->currentIndex()]));
        if (planes.size() > kMaxCutPlanes)
            planes.resize(kMaxCutPlanes);
    }
    updateLabels();
    m_scene.touch();
    emit cutsChanged();
}

void CutPanel::writeCrop(int movedSlider)
{
    if (m_refreshing)
        return;
    // Keep min < max: a face dragged past its opposite pushes that one along.
    if (movedSlider >= 0) {
        QSlider* moved = m_cropSliders[static_cast<std::size_t>(movedSlider)];
        QSlider* other = m_cropSliders[static_cast<std::size_t>(movedSlider ^ 1)];
        const bool isMax = movedSlider % 2 == 1;
        const QSignalBlocker block(other);
        if (isMax && other->value() >= moved->value())
            other->setValue(moved->value() - 1);
        if (!isMax && other->value() <= moved->value())
            other->setValue(moved->value() + 1);
        if (other->value() == moved->value()) { // at the end of the range: the moved one yields
            const QSignalBlocker blockMoved(moved);
            moved->setValue(isMax ? other->value() + 1 : other->value() - 1);
        }
    }
    CropBox& box = m_scene.cuts.crop;
    box.enabled = m_crop->isChecked();
    for (int a = 0; a < 3; ++a) {
        box.minMm[a] = m_cropSliders[static_cast<std::size_t>(2 * a)]->value();
        box.maxMm[a] = m_cropSliders[static_cast<std::size_t>(2 * a + 1)]->value();
    }
    updateLabels();
    m_scene.touch();
    emit cutsChanged();
}

void CutPanel::writeFace()
{
    if (m_refreshing)
        return;
    m_scene.cuts.face = m_face->currentIndex() == 1 ? CutFace::Labels : CutFace::Ct;
    m_scene.cuts.window = kWindows[m_window->currentIndex()];
    m_scene.touch();
    emit cutsChanged();
}

} // namespace ves
