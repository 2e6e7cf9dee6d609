// The slice views in the real window: layouts switch from the actions; a click in a slice selects
// the structure under it in the tree (the point found from the label map's voxels, not through
// the view's picking) and moves the other slices through it; the wheel and PageUp / PageDown step
// one voxel (Shift: ten); a right drag sets window and level; the 3D view outlines the planes;
// sessions restore the slice state; export composes the views; quiz questions asked on slices show
// their slice large and take clicks in it; on the real CT the liver lies on the axial image's left
// (the patient's right).
#include <cmath>
#include <filesystem>

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTreeView>
#include <QWheelEvent>

#include "WindowTestSupport.hpp"
#include "app/AnatomyTree.hpp"
#include "app/QuizPanel.hpp"
#include "app/SliceView.hpp"
#include "app/ViewArea.hpp"

using namespace ves;

namespace {

// A voxel of `segment` on the slice of `view` whose in-plane neighbours within `radius` voxels all
// belong to it (so that a click a pixel off still lands on it), as a world point on the slice;
// nullopt when the slice holds none. Read from the label map's voxels directly.
std::optional<glm::dvec3> interiorPoint(const LabelMap& labels, const SliceView& view, int segment, int radius = 2)
{
    const std::optional<SliceGeometry> g = view.viewGeometry();
    if (!g)
        return std::nullopt;
    const glm::dmat4 toVoxel = glm::inverse(labels.grid.voxelToWorld);
    const glm::dvec3 onPlane = g->pixelToWorldMm({0.5 * g->widthPx(), 0.5 * g->heightPx()});
    const glm::ivec3 dims = labels.grid.dims;
    const int axis = normalWorldAxis(view.orientation()); // axis-aligned phantom: voxel axis = world axis
    const int slice = static_cast<int>(std::lround((toVoxel * glm::dvec4(onPlane, 1.0))[axis]));
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    for (int u = radius; u < dims[a] - radius; ++u)
        for (int v = radius; v < dims[b] - radius; ++v) {
            bool inside = true;
            for (int du = -radius; du <= radius && inside; ++du)
                for (int dv = -radius; dv <= radius && inside; ++dv) {
                    glm::ivec3 i(0);
                    i[axis] = slice;
                    i[a] = u + du;
                    i[b] = v + dv;
                    inside = labels.at(i.x, i.y, i.z) == segment;
                }
            if (inside) {
                glm::ivec3 i(0);
                i[axis] = slice;
                i[a] = u;
                i[b] = v;
                return labels.grid.worldOf(glm::dvec3(i));
            }
        }
    return std::nullopt;
}

// The mean world position of a segment's voxels.
glm::dvec3 centroidOf(const LabelMap& labels, int segment)
{
    glm::dvec3 sum(0.0);
    double n = 0;
    for (int k = 0; k < labels.grid.dims.z; ++k)
        for (int j = 0; j < labels.grid.dims.y; ++j)
            for (int i = 0; i < labels.grid.dims.x; ++i)
                if (labels.at(i, j, k) == segment) {
                    sum += labels.grid.worldOf(glm::dvec3(i, j, k));
                    n += 1;
                }
    return n > 0 ? sum / n : glm::dvec3(0.0);
}

void wheel(QWidget* w, int angleY, Qt::KeyboardModifiers modifiers = Qt::NoModifier)
{
    const QPointF at(w->width() / 2.0, w->height() / 2.0);
    QWheelEvent event(at, w->mapToGlobal(at), QPoint(), QPoint(0, angleY), Qt::NoButton, modifiers, Qt::NoScrollPhase,
                      false);
    QApplication::sendEvent(w, &event);
}

} // namespace

class SliceViewsWindowGuiTest : public QObject {
    Q_OBJECT
    std::unique_ptr<MainWindow> m_window;

    SliceView* view(SliceOrientation o) const { return m_window->sliceView(o); }
    QAction* action(const char* name) const { return m_window->findChild<QAction*>(name); }
    int segmentOf(const char* name) const
    {
        return static_cast<int>(segmentsMatching(m_window->dataset()->anatomy, m_window->scene(), name).at(0));
    }
    double positionOf(SliceOrientation o) const { return view(o)->viewGeometry()->positionMm(); }
    double stepOf(SliceOrientation o) const { return view(o)->viewGeometry()->stepMm(); }
    void fourUp()
    {
        action("layoutFourUpAction")->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(
            view(SliceOrientation::Axial)->isVisible() && view(SliceOrientation::Axial)->width() > 150, 5000);
    }
    // Clicks `world` (a point on the slice of `o`) in that view.
    void clickWorld(SliceOrientation o, const glm::dvec3& world)
    {
        const std::optional<QPointF> at = view(o)->widgetPointOf(world);
        QVERIFY(at);
        QVERIFY(view(o)->rect().contains(at->toPoint()));
        QTest::mouseClick(view(o), Qt::LeftButton, Qt::NoModifier, at->toPoint());
    }

private slots:
    void initTestCase()
    {
        test::openPhantomWindow(m_window);
        m_window->resize(1280, 800); // room for four views of at least their minimum size
        QTRY_VERIFY_WITH_TIMEOUT(m_window->viewArea()->width() > 800, 5000);
    }

    void layoutsSwitchFromTheActions()
    {
        ViewArea* area = m_window->viewArea();
        QVERIFY(m_window->sliceState().layout == ViewLayout::Only3d);
        QVERIFY(m_window->canvas()->isVisible());
        for (const SliceOrientation o : kSliceOrientations)
            QVERIFY(!view(o)->isVisible());
        QVERIFY(action("layout3dAction")->isChecked());

        fourUp();
        QVERIFY(m_window->sliceState().layout == ViewLayout::FourUp);
        QVERIFY(m_window->canvas()->isVisible());
        for (const SliceOrientation o : kSliceOrientations) {
            QVERIFY(view(o)->isVisible());
            // A quarter of the area each (the grid has 2 px between the views), once laid out.
            QTRY_VERIFY2_WITH_TIMEOUT(std::abs(view(o)->width() - area->width() / 2) <= 3 &&
                                          std::abs(view(o)->height() - area->height() / 2) <= 3,
                                      qPrintable(QString("view %1 x %2 in an area of %3 x %4")
                                                     .arg(view(o)->width())
                                                     .arg(view(o)->height())
                                                     .arg(area->width())
                                                     .arg(area->height())),
                                      5000);
        }
        QVERIFY(action("layoutFourUpAction")->isChecked());

        action("layoutCoronalAction")->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(view(SliceOrientation::Coronal)->size() == area->size(), 5000);
        QVERIFY(!m_window->canvas()->isVisible());
        QVERIFY(!view(SliceOrientation::Axial)->isVisible());
        QVERIFY(!view(SliceOrientation::Sagittal)->isVisible());
        QVERIFY(m_window->sliceState().largeSlice == SliceOrientation::Coronal);

        action("layout3dAction")->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(m_window->canvas()->size() == area->size(), 5000);
        QVERIFY(!view(SliceOrientation::Coronal)->isVisible());
    }

    void clickSelectsTheStructureInTheTreeAndMovesTheOtherSlices()
    {
        fourUp();
        const int liver = segmentOf("Liver");
        const std::optional<glm::dvec3> point =
            interiorPoint(*m_window->dataset()->labels, *view(SliceOrientation::Axial), liver);
        QVERIFY2(point, "the centre axial slice of the phantom cuts the liver");
        const double axialBefore = positionOf(SliceOrientation::Axial);
        clickWorld(SliceOrientation::Axial, *point);
        QCOMPARE(m_window->scene().selectedSegment, liver);
        const QModelIndex current = m_window->treeView()->currentIndex();
        QVERIFY(current.isValid());
        QCOMPARE(current.data(AnatomyTreeModel::kLabelRole).toLongLong(),
                 m_window->scene().segments[static_cast<std::size_t>(liver)].labelValue);
        // The coronal slice now passes through the point's y, the sagittal one through its x
        // (within half a voxel: slices lie on voxel centres); the axial one stayed.
        QVERIFY(std::abs(positionOf(SliceOrientation::Coronal) - point->y) <=
                0.5 * stepOf(SliceOrientation::Coronal) + 1e-6);
        QVERIFY(std::abs(positionOf(SliceOrientation::Sagittal) - point->x) <=
                0.5 * stepOf(SliceOrientation::Sagittal) + 1e-6);
        QCOMPARE(positionOf(SliceOrientation::Axial), axialBefore);
        // The liver lies on the patient's right: its centroid projects onto the axial image's left half.
        const glm::dvec3 liverCentre = centroidOf(*m_window->dataset()->labels, liver);
        QVERIFY(liverCentre.x > 0.0); // the phantom's liver is on the patient's right (RAS +x)
        QVERIFY(view(SliceOrientation::Axial)->widgetPointOf(liverCentre)->x() <
                0.5 * view(SliceOrientation::Axial)->width());
        // Clicking the black outside the body selects nothing new.
        QTest::mouseClick(view(SliceOrientation::Axial), Qt::LeftButton, Qt::NoModifier, QPoint(3, 3));
        QCOMPARE(m_window->scene().selectedSegment, liver);
    }

    void crosshairFromTheCoronalViewMovesTheAxialAndSagittalSlices()
    {
        fourUp();
        const int spleen = segmentOf("Spleen");
        const std::optional<glm::dvec3> point =
            interiorPoint(*m_window->dataset()->labels, *view(SliceOrientation::Coronal), spleen);
        if (!point) {
            // Move the coronal slice through the spleen first (its voxels' mean y).
            const glm::dvec3 centre = centroidOf(*m_window->dataset()->labels, spleen);
            clickWorld(SliceOrientation::Axial, {centre.x, centre.y, positionOf(SliceOrientation::Axial)});
        }
        const std::optional<glm::dvec3> p =
            interiorPoint(*m_window->dataset()->labels, *view(SliceOrientation::Coronal), spleen);
        QVERIFY(p);
        clickWorld(SliceOrientation::Coronal, *p);
        QCOMPARE(m_window->scene().selectedSegment, spleen);
        QVERIFY(std::abs(positionOf(SliceOrientation::Axial) - p->z) <= 0.5 * stepOf(SliceOrientation::Axial) + 1e-6);
        QVERIFY(std::abs(positionOf(SliceOrientation::Sagittal) - p->x) <=
                0.5 * stepOf(SliceOrientation::Sagittal) + 1e-6);
        // The spleen lies on the patient's left: the coronal image's right half.
        QVERIFY(view(SliceOrientation::Coronal)->widgetPointOf(*p)->x() >
                0.5 * view(SliceOrientation::Coronal)->width());
    }

    void showMeMovesTheSlicesIntoTheStructure()
    {
        fourUp();
        const int kidney = segmentOf("Left kidney");
        m_window->selectSegment(kidney);
        m_window->showMe();
        // The crosshair lies in the kidney: the voxel there (read from the label map) is one of it.
        const LabelMap& labels = *m_window->dataset()->labels;
        const glm::dvec3 p = crosshairPointMm(m_window->sliceState(), m_window->dataset()->ct.grid);
        const glm::dvec3 voxel = glm::dvec3(glm::inverse(labels.grid.voxelToWorld) * glm::dvec4(p, 1.0));
        const glm::ivec3 i(glm::round(voxel));
        QCOMPARE(int(labels.at(i.x, i.y, i.z)), kidney);
        // Every slice view shows it under the crosshair.
        for (const SliceOrientation o : kSliceOrientations) {
            const std::optional<QPointF> at = view(o)->widgetPointOf(p);
            QVERIFY(at);
            QCOMPARE(view(o)->segmentAt(*at), kidney);
        }
    }

    void wheelAndPageKeysStepOneVoxelShiftTen()
    {
        fourUp();
        SliceView* axial = view(SliceOrientation::Axial);
        const double step = stepOf(SliceOrientation::Axial);
        QCOMPARE(step, 4.0); // the phantom at 4 mm
        // Start at the middle slice, away from the ends, so that twenty steps either way fit.
        const int count = axial->viewGeometry()->sliceCount();
        QVERIFY(count > 50);
        for (int s = axial->viewGeometry()->sliceIndex(); s < count / 2; ++s)
            wheel(axial, 120);
        for (int s = axial->viewGeometry()->sliceIndex(); s > count / 2; --s)
            wheel(axial, -120);
        QCOMPARE(axial->viewGeometry()->sliceIndex(), count / 2);
        const double start = positionOf(SliceOrientation::Axial);
        const double coronal = positionOf(SliceOrientation::Coronal);
        wheel(axial, 120);
        QCOMPARE(positionOf(SliceOrientation::Axial), start + step);
        wheel(axial, -120, Qt::ShiftModifier);
        QCOMPARE(positionOf(SliceOrientation::Axial), start + step - 10 * step);
        // Half notches (touchpads) add up to one step.
        wheel(axial, 60);
        QCOMPARE(positionOf(SliceOrientation::Axial), start - 9 * step);
        wheel(axial, 60);
        QCOMPARE(positionOf(SliceOrientation::Axial), start - 8 * step);
        axial->setFocus();
        QTest::keyClick(axial, Qt::Key_PageUp);
        QCOMPARE(positionOf(SliceOrientation::Axial), start - 7 * step);
        QTest::keyClick(axial, Qt::Key_PageDown, Qt::ShiftModifier);
        QCOMPARE(positionOf(SliceOrientation::Axial), start - 17 * step);
        QCOMPARE(positionOf(SliceOrientation::Coronal), coronal); // the others stay
        // Ctrl + wheel zooms instead of stepping.
        const double pixelMm = axial->viewGeometry()->pixelSizeMm();
        wheel(axial, 120, Qt::ControlModifier);
        QCOMPARE(positionOf(SliceOrientation::Axial), start - 17 * step);
        QVERIFY(axial->viewGeometry()->pixelSizeMm() < 0.9 * pixelMm);
        axial->resetZoom();
        QCOMPARE(axial->viewGeometry()->pixelSizeMm(), pixelMm);
    }

    void rightDragSetsWindowAndLevel()
    {
        fourUp();
        action("windowSoftTissueAction")->trigger();
        SliceView* axial = view(SliceOrientation::Axial);
        QApplication::processEvents();
        const int renders = axial->renderCount();
        const QPoint from(axial->width() / 2, axial->height() / 2);
        QTest::mousePress(axial, Qt::RightButton, Qt::NoModifier, from);
        // QTest::mouseMove carries no buttons: send the drag's move as the platform would.
        const QPointF to = QPointF(from) + QPointF(64, 32);
        QMouseEvent move(QEvent::MouseMove, to, axial->mapToGlobal(to), Qt::NoButton, Qt::RightButton, Qt::NoModifier);
        QApplication::sendEvent(axial, &move);
        QTest::mouseRelease(axial, Qt::RightButton, Qt::NoModifier, to.toPoint());
        // 400 / 256 HU a pixel: width 400 + 64 * 1.5625 = 500, level 40 + 32 * 1.5625 = 90.
        QCOMPARE(m_window->sliceState().window.widthHu, 500.0);
        QCOMPARE(m_window->sliceState().window.levelHu, 90.0);
        QVERIFY(!action("windowSoftTissueAction")->isChecked());
        QTRY_VERIFY_WITH_TIMEOUT(axial->renderCount() > renders, 5000);
        action("windowBoneAction")->trigger();
        QCOMPARE(m_window->sliceState().window.widthHu, kBoneWindow.widthHu);
        QVERIFY(action("windowBoneAction")->isChecked());
    }

    void theThreeDViewOutlinesTheSlicePlanes()
    {
        fourUp();
        SceneCanvas* canvas = m_window->canvas();
        const int frames = canvas->frameCount();
        canvas->update();
        QTRY_VERIFY_WITH_TIMEOUT(canvas->frameCount() > frames && !canvas->refining(), 20000);
        QCOMPARE(canvas->slicePlaneOutlinesPx().size(), std::size_t(3));
        // From the front the coronal plane faces the camera: its outline is a wide rectangle
        // inside the view, the other two edge-on (thin).
        const auto& coronal = canvas->slicePlaneOutlinesPx()[1];
        QVERIFY(std::abs(coronal[1].x - coronal[0].x) > 50.0f);
        action("slicePlanesAction")->trigger(); // off
        QVERIFY(!m_window->sliceState().planesIn3d);
        const int before = canvas->frameCount();
        canvas->update();
        QTRY_VERIFY_WITH_TIMEOUT(canvas->frameCount() > before, 20000);
        QVERIFY(canvas->slicePlaneOutlinesPx().empty());
        action("slicePlanesAction")->trigger();
        QVERIFY(m_window->sliceState().planesIn3d);
    }

    void sessionsRestoreTheSliceState()
    {
        fourUp();
        wheel(view(SliceOrientation::Sagittal), 120);
        action("windowLungAction")->trigger();
        action("sliceLabelsOutlineAction")->trigger();
        const SliceViewState saved = m_window->sliceState();
        QTemporaryDir dir;
        const QString path = dir.filePath("slices.json");
        QVERIFY(m_window->saveSession(path));

        action("layoutSagittalAction")->trigger();
        action("windowBoneAction")->trigger();
        action("sliceLabelsOffAction")->trigger();
        wheel(view(SliceOrientation::Sagittal), 120, Qt::ShiftModifier);
        QVERIFY(m_window->sliceState().crosshairMm != saved.crosshairMm);

        QVERIFY(m_window->openSession(path));
        const SliceViewState& s = m_window->sliceState();
        QVERIFY(s.layout == ViewLayout::FourUp);
        QVERIFY(s.crosshairMm && saved.crosshairMm && *s.crosshairMm == *saved.crosshairMm);
        QCOMPARE(s.window.widthHu, kLungWindow.widthHu);
        QVERIFY(s.labels == SliceLabelMode::Outline);
        QVERIFY(action("layoutFourUpAction")->isChecked());
        QVERIFY(action("windowLungAction")->isChecked());
        QVERIFY(action("sliceLabelsOutlineAction")->isChecked());
        QTRY_VERIFY_WITH_TIMEOUT(view(SliceOrientation::Axial)->isVisible(), 5000);
        QVERIFY(m_window->canvas()->isVisible());
    }

    void exportComposesTheViewsShown()
    {
        fourUp();
        const QImage image = m_window->exportImage(QSize(1000, 700));
        QCOMPARE(image.size(), QSize(1000, 700));
        // The axial quadrant (top right) holds the axial view as it renders itself at that size.
        SliceView* axial = view(SliceOrientation::Axial);
        const QRect g = axial->geometry();
        const double sx = 1000.0 / m_window->viewArea()->width(), sy = 700.0 / m_window->viewArea()->height();
        const QRect r(
            static_cast<int>(std::lround(g.left() * sx)), static_cast<int>(std::lround(g.top() * sy)),
            static_cast<int>(std::lround((g.left() + g.width()) * sx)) - static_cast<int>(std::lround(g.left() * sx)),
            static_cast<int>(std::lround((g.top() + g.height()) * sy)) - static_cast<int>(std::lround(g.top() * sy)));
        const QImage own = axial->renderImage(r.size()).convertToFormat(QImage::Format_RGB32);
        const QImage part = image.copy(r).convertToFormat(QImage::Format_RGB32);
        QCOMPARE(part.size(), own.size());
        QCOMPARE(part.pixel(own.width() / 2, own.height() / 2), own.pixel(own.width() / 2, own.height() / 2));
        QCOMPARE(part.pixel(own.width() / 3, own.height() / 4), own.pixel(own.width() / 3, own.height() / 4));
        action("layout3dAction")->trigger();
        QCOMPARE(m_window->exportImage(QSize(320, 200)).size(), QSize(320, 200));
    }

    // Starts a quiz of `count` questions asked `where` ("quizWhere" index: 0 3D, 1 slices, 2 both)
    // of the kind `mode` ("quizMode" index: 0 names, 1 clicks, 2 mixed), with a fixed seed.
    QuizPanel* startQuiz(int count, int where, int mode)
    {
        auto* panel = m_window->findChild<QuizPanel*>("quizPanel");
        panel->setSeed(7);
        panel->findChild<QSpinBox*>("quizQuestionCount")->setValue(count);
        panel->findChild<QComboBox*>("quizWhere")->setCurrentIndex(where);
        panel->findChild<QComboBox*>("quizMode")->setCurrentIndex(mode);
        panel->findChild<QPushButton*>("quizStart")->click();
        return panel;
    }

    void quizOnSlicesShowsTheSliceAndTakesClicksInIt()
    {
        action("layout3dAction")->trigger();
        action("sliceLabelsOffAction")->trigger();
        const SliceViewState before = m_window->sliceState();
        QuizPanel* panel = startQuiz(3, 1, 1);
        QVERIFY(panel->active());
        const LabelMap& labels = *m_window->dataset()->labels;
        for (int asked = 0; asked < 3; ++asked) {
            const QuizQuestion* q = panel->quiz()->current();
            QVERIFY(q && q->slice);
            QCOMPARE(q->kind, QuestionKind::FindTheNamed);
            // The slice of the question fills the view, through the question's point, with the
            // structures outlined (they were off), and the question names the orientation.
            const SliceViewState& shown = m_window->sliceState();
            QVERIFY(shown.layout == ViewLayout::OneSlice);
            QVERIFY(shown.largeSlice == q->slice->orientation);
            QVERIFY(shown.labels == SliceLabelMode::Outline);
            SliceView* v = view(q->slice->orientation);
            QTRY_VERIFY_WITH_TIMEOUT(v->isVisible() && v->size() == m_window->viewArea()->size(), 5000);
            QVERIFY(std::abs(positionOf(q->slice->orientation) -
                             q->slice->pointMm[normalWorldAxis(q->slice->orientation)]) <=
                    0.5 * stepOf(q->slice->orientation) + 1e-6);
            QVERIFY(panel->findChild<QLabel*>("quizQuestion")
                        ->text()
                        .contains(QString::fromStdString(toString(q->slice->orientation))));
            // A click on the structure in that slice (found from the label map) is the right answer.
            // The most interior voxel there is: a thin structure may have no 5 x 5 patch.
            std::optional<glm::dvec3> point;
            for (int radius = 2; radius >= 0 && !point; --radius)
                point = interiorPoint(labels, *v, q->segment, radius);
            QVERIFY2(point, qPrintable(QString("the slice of question %1 cuts %2")
                                           .arg(asked + 1)
                                           .arg(QString::fromStdString(q->caption))));
            const int selectedBefore = m_window->scene().selectedSegment;
            clickWorld(q->slice->orientation, *point);
            QCOMPARE(panel->quiz()->correctCount(), asked + 1);
            // The structure is outlined now, as the answer (after the last one the quiz is over).
            if (asked < 2)
                QCOMPARE(m_window->scene().selectedSegment, q->segment);
            QCOMPARE(selectedBefore, -1); // a question to find a structure highlights none
            if (asked < 2)
                panel->findChild<QPushButton*>("quizNext")->click();
        }
        // The quiz is over: the layout, the crosshair and the label display are as before.
        QVERIFY(!panel->active());
        QVERIFY(m_window->sliceState().layout == before.layout);
        QVERIFY(m_window->sliceState().labels == SliceLabelMode::None);
        QVERIFY(m_window->sliceState().crosshairMm == before.crosshairMm);
        QTRY_VERIFY_WITH_TIMEOUT(m_window->canvas()->isVisible(), 5000);
        action("sliceLabelsFillAction")->trigger();
    }

    void quizOnBothAsksHalfOnSlicesAndShowsThe3dViewForTheRest()
    {
        fourUp();
        QuizPanel* panel = startQuiz(6, 2, 0);
        int onSlices = 0;
        for (int asked = 0; asked < 6; ++asked) {
            const QuizQuestion* q = panel->quiz()->current();
            QVERIFY(q);
            if (q->slice) {
                ++onSlices;
                QVERIFY(m_window->sliceState().layout == ViewLayout::OneSlice);
                QVERIFY(m_window->sliceState().largeSlice == q->slice->orientation);
                QVERIFY(panel->findChild<QLabel*>("quizQuestion")->text().contains("outlined"));
            } else {
                // Back to the layout of before the quiz, which shows the 3D view.
                QVERIFY(m_window->sliceState().layout == ViewLayout::FourUp);
                QVERIFY(panel->findChild<QLabel*>("quizQuestion")->text().contains("highlighted"));
            }
            QCOMPARE(m_window->scene().selectedSegment, q->segment); // highlighted or outlined
            // Answered right, so that no mistake comes back in place of a planned question.
            panel->findChild<QPushButton*>(QString("quizChoice%1").arg(q->correctChoice))->click();
            if (asked < 5)
                panel->findChild<QPushButton*>("quizNext")->click();
        }
        QCOMPARE(onSlices, 3);
        QVERIFY(!panel->active());
        QVERIFY(m_window->sliceState().layout == ViewLayout::FourUp);
    }

    void leaderLabelsNameTheSliceStructuresAndSelectOnClick()
    {
        m_window->selectSegment(segmentOf("Liver"));
        m_window->showMe(); // the slices through the liver
        m_window->selectSegment(segmentOf("Stomach"));
        action("layoutAxialAction")->trigger();
        SliceView* axial = view(SliceOrientation::Axial);
        QTRY_VERIFY_WITH_TIMEOUT(axial->isVisible() && axial->size() == m_window->viewArea()->size(), 5000);
        QVERIFY(axial->labelLayout().labels.empty()); // off by default
        action("sliceLeaderLabelsAction")->trigger();
        QVERIFY(m_window->sliceState().leaderLabels == (std::array<bool, 3>{true, true, true}));
        QTRY_VERIFY_WITH_TIMEOUT(axial->labelLayout().labels.size() >= 4, 5000);
        // Every dot lies on its structure (read from the label map, not the view), every box beside
        // the body, on the side of the image the structure is on.
        const LabelMap& labels = *m_window->dataset()->labels;
        const SliceGeometry g = *axial->viewGeometry();
        const double dpr = axial->devicePixelRatioF();
        const PlacedLabel* liver = nullptr;
        for (const PlacedLabel& l : axial->labelLayout().labels) {
            QCOMPARE(static_cast<int>(sampleSegment(labels, g.pixelToWorldMm(l.anchorPx))),
                     static_cast<int>(l.segment));
            QCOMPARE(sampleSegment(labels, g.pixelToWorldMm(l.boxPx.centre())), std::uint16_t(0));
            if (l.caption == "Liver")
                liver = &l;
        }
        QVERIFY(liver);
        QVERIFY(liver->boxPx.centre().x < 0.5 * g.widthPx()); // the patient's right: the image's left
        // A click on the liver's label selects the liver and leaves the crosshair where it was.
        const std::optional<glm::dvec3> crosshair = m_window->sliceState().crosshairMm;
        const int liverSegment = static_cast<int>(liver->segment);
        const QPoint at(static_cast<int>(liver->boxPx.centre().x / dpr),
                        static_cast<int>(liver->boxPx.centre().y / dpr));
        QTest::mouseClick(axial, Qt::LeftButton, Qt::NoModifier, at);
        QCOMPARE(m_window->scene().selectedSegment, liverSegment);
        QVERIFY(m_window->sliceState().crosshairMm == crosshair);
        // The selected structure's label stays; one view's menu turns its own labels off, and the
        // menu's all-views action shows that not all of them are on now.
        QTRY_VERIFY_WITH_TIMEOUT(!axial->labelLayout().labels.empty(), 5000);
        axial->setLeaderLabels(false);
        QVERIFY(!action("sliceLeaderLabelsAction")->isChecked());
        QTRY_VERIFY_WITH_TIMEOUT(axial->labelLayout().labels.empty(), 5000);
        action("sliceLeaderLabelsAction")->trigger();
        QVERIFY(action("sliceLeaderLabelsAction")->isChecked());
        // A quiz turns them off (they would name the answers) and brings them back afterwards.
        QuizPanel* panel = startQuiz(2, 0, 0);
        QVERIFY(panel->active());
        QVERIFY(m_window->sliceState().leaderLabels == (std::array<bool, 3>{false, false, false}));
        QVERIFY(!action("sliceLeaderLabelsAction")->isEnabled());
        panel->findChild<QPushButton*>("quizStop")->click();
        QVERIFY(m_window->sliceState().leaderLabels == (std::array<bool, 3>{true, true, true}));
        action("sliceLeaderLabelsAction")->trigger(); // off again for the tests that follow
        action("layout3dAction")->trigger();
    }

    void realCtLiverIsOnTheAxialImagesLeft()
    {
        const std::filesystem::path dir = std::filesystem::path(VES_TEST_DATA_DIR) / "totalseg-abdomen";
        if (!std::filesystem::exists(dir / "ct.nii.gz") || !std::filesystem::exists(dir / "labels.nii.gz"))
            QSKIP(qPrintable(QString("no real CT under %1").arg(QString::fromStdString(dir.string()))));
        DatasetSpec spec;
        spec.ct = dir / "ct.nii.gz";
        spec.labels = dir / "labels.nii.gz";
        spec.classes = dir / "classes.tsv";
        Diagnostics d;
        m_window->showDataset(loadDataset(spec, d));
        fourUp();
        const int liver = segmentOf("liver");
        const glm::dvec3 centroid = centroidOf(*m_window->dataset()->labels, liver);
        SliceView* axial = view(SliceOrientation::Axial);
        // Step the axial slice to the centroid's z, then count the liver's pixels in each half.
        const int steps = static_cast<int>(
            std::lround((centroid.z - positionOf(SliceOrientation::Axial)) / stepOf(SliceOrientation::Axial)));
        for (int s = 0; s < std::abs(steps); ++s)
            wheel(axial, steps > 0 ? 120 : -120);
        int left = 0, right = 0;
        for (int y = 0; y < axial->height(); y += 3)
            for (int x = 0; x < axial->width(); x += 3)
                if (axial->segmentAt(QPointF(x, y)) == liver)
                    (x < axial->width() / 2 ? left : right) += 1;
        QVERIFY2(left > 50, qPrintable(QString("liver pixels: %1 left, %2 right").arg(left).arg(right)));
        QVERIFY2(left > 4 * right, qPrintable(QString("liver pixels: %1 left, %2 right").arg(left).arg(right)));
    }

    void cleanupTestCase() { m_window.reset(); }
};

int main(int argc, char** argv)
{
    return test::runWindowTest<SliceViewsWindowGuiTest>(argc, argv, "vesalius-slice-views-gui-test");
}

#include "SliceViewsWindowGuiTest.moc"
