// In the real window: the Cuts panel (src/app/CutPanel) cuts the phantom open, the cap at the
// centre of the view shows the CT grey of the cut point under the panel's window, the label face
// colours it, the crop sliders never make an invalid box, and a session restores the cuts in the
// panel.
#include <cmath>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QMouseEvent>
#include <QSlider>
#include <QTemporaryDir>

#include "WindowTestSupport.hpp"
#include "app/CutPanel.hpp"
#include "core/slice/SliceGeometry.hpp"
#include "core/slice/SliceImage.hpp"

using namespace ves;

class CutPanelGuiTest : public QObject {
    Q_OBJECT
    std::unique_ptr<MainWindow> m_window;

    CutPanel* panel() const { return m_window->cutPanel(); }
    // A click on a check box's indicator (at its left end, where a user clicks).
    static void click(QWidget* checkBox)
    {
        QTest::mouseClick(checkBox, Qt::LeftButton, {}, QPoint(8, checkBox->height() / 2));
    }
    QImage render() const { return m_window->canvas()->renderImage(); }
    static int differingPixels(const QImage& a, const QImage& b)
    {
        int n = 0;
        for (int y = 0; y < a.height(); ++y)
            for (int x = 0; x < a.width(); ++x)
                n += a.pixel(x, y) != b.pixel(x, y);
        return n;
    }
    // The world point where the ray through the centre of the view meets the first cut plane.
    glm::dvec3 centreHit() const
    {
        const Scene& scene = m_window->scene();
        const CutPlane& plane = scene.cuts.planes.at(0);
        const glm::dvec3 eye = scene.camera.positionMm(), forward = scene.camera.forward();
        const double t = glm::dot(plane.normal, plane.pointMm - eye) / glm::dot(plane.normal, forward);
        return eye + forward * t;
    }

private slots:
    void init()
    {
        ves::test::openPhantomWindow(m_window);
        m_window->canvas()->setLabelsVisible(false); // the labels would cover the cap
        m_window->findChild<QAction*>("cutsAction")->trigger();
        QVERIFY(panel()->isVisible());
    }
    void cleanup() { m_window.reset(); }

    void cuttingShowsTheCtGreyOnTheCap()
    {
        const QImage uncut = render();
        QCOMPARE(panel()->orientationCombo()->currentIndex(), 1); // coronal: the view is anterior
        click(panel()->cutCheck());
        QVERIFY(panel()->cutCheck()->isChecked());
        QCOMPARE(m_window->scene().cuts.planes.size(), std::size_t(1));
        const QImage cut = render();
        QVERIFY2(differingPixels(uncut, cut) > cut.width() * cut.height() / 10, "the cut changed little");

        // The centre pixel's ray meets the plane over tissue: grey, the CT's under the window.
        const glm::dvec3 hit = centreHit();
        const std::optional<double> hu = sampleCtHu(m_window->dataset()->ct, hit);
        QVERIFY(hu && *hu > kCapMinHu + 200.0);
        const int expected = windowedGrey(*hu, m_window->scene().cuts.window);
        const QRgb centre = cut.pixel(cut.width() / 2, cut.height() / 2);
        QCOMPARE(qRed(centre), qGreen(centre));
        QCOMPARE(qGreen(centre), qBlue(centre));
        QVERIFY2(std::abs(qRed(centre) - expected) <= 4,
                 qPrintable(QString("cap %1, CT grey %2").arg(qRed(centre)).arg(expected)));

        // Bone window: the same point under another window.
        panel()->windowCombo()->setCurrentIndex(2);
        const QRgb bone = render().pixel(cut.width() / 2, cut.height() / 2);
        QVERIFY(std::abs(qRed(bone) - windowedGrey(*hu, kBoneWindow)) <= 4);

        // The label face: where a visible structure is cut, its colour.
        panel()->windowCombo()->setCurrentIndex(0);
        panel()->faceCombo()->setCurrentIndex(1);
        QVERIFY(m_window->scene().cuts.face == CutFace::Labels);
        const QImage labels = render();
        int coloured = 0;
        for (int y = 0; y < labels.height(); y += 2)
            for (int x = 0; x < labels.width(); x += 2) {
                const QRgb p = labels.pixel(x, y), q = cut.pixel(x, y);
                coloured += p != q && !(qRed(p) == qGreen(p) && qGreen(p) == qBlue(p));
            }
        QVERIFY2(coloured > 200, qPrintable(QString("%1 coloured cap pixels").arg(coloured)));

        // Moving the slider moves the plane by voxels.
        const double before = m_window->scene().cuts.planes.at(0).positionMm();
        panel()->positionSlider()->setValue(panel()->positionSlider()->value() - 5);
        QCOMPARE(m_window->scene().cuts.planes.at(0).positionMm(), before - 5 * 4.0); // 4 mm voxels

        // Unchecking restores the uncut view.
        click(panel()->cutCheck());
        QVERIFY(!m_window->scene().cuts.active());
        QCOMPARE(differingPixels(uncut, render()), 0);
    }

    void cropSlidersKeepAValidBox()
    {
        const QImage whole = render();
        click(panel()->cropCheck());
        QVERIFY(m_window->scene().cuts.crop.enabled);
        QCOMPARE(differingPixels(whole, render()), 0); // the box starts around the whole volume
        QSlider* xMax = panel()->cropSlider(1);
        QSlider* xMin = panel()->cropSlider(0);
        xMax->setValue((xMin->value() + xMax->value()) / 2);
        QVERIFY(differingPixels(whole, render()) > 1000);
        // Dragging the lower face past the upper one pushes it along: never an inverted box.
        xMin->setValue(xMax->maximum());
        QVERIFY(invalidReason(m_window->scene().cuts).empty());
        QVERIFY(m_window->scene().cuts.crop.minMm.x < m_window->scene().cuts.crop.maxMm.x);
        xMax->setValue(xMax->minimum());
        QVERIFY(invalidReason(m_window->scene().cuts).empty());
        QVERIFY(m_window->canvas()->lastError().isEmpty());
    }

    // Drags with the left button from `from` by `by` (logical px) in ten steps.
    void dragOnCanvas(QPointF from, QPointF by)
    {
        SceneCanvas* canvas = m_window->canvas();
        const QPoint start = from.toPoint();
        QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, start);
        QPoint at = start;
        for (int s = 1; s <= 10; ++s) {
            at = start + (by * s / 10.0).toPoint();
            QMouseEvent move(QEvent::MouseMove, at, canvas->mapToGlobal(at), Qt::NoButton, Qt::LeftButton,
                             Qt::NoModifier);
            QApplication::sendEvent(canvas, &move);
        }
        QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, at);
    }
    static const SceneCanvas::CutHandle* handleOf(const std::vector<SceneCanvas::CutHandle>& handles, int plane,
                                                  int axis, bool upper)
    {
        for (const SceneCanvas::CutHandle& h : handles)
            if (h.plane == plane && h.axis == axis && (plane >= 0 || h.upperFace == upper))
                return &h;
        return nullptr;
    }

    void handlesDragTheCutPlaneAndTheCropFaces()
    {
        // An axial cut seen from the front: its handle's bar runs up the screen (superior is up).
        panel()->orientationCombo()->setCurrentIndex(0);
        click(panel()->cutCheck());
        QCOMPARE(m_window->scene().cuts.planes.at(0).worldAxis(), 2);
        const QImage before = render();
        const std::vector<SceneCanvas::CutHandle> handles = m_window->canvas()->cutHandles();
        const SceneCanvas::CutHandle* axial = handleOf(handles, 0, 2, false);
        QVERIFY2(axial, "the axial cut has a handle");
        QVERIFY(axial->pxPerMm.y < 0.0 && std::abs(axial->pxPerMm.x) < 0.1 * std::abs(axial->pxPerMm.y));
        // The coronal crop faces, seen face on, have none; there is no crop box yet anyway.
        QCOMPARE(handles.size(), std::size_t(1));
        // Dragging it 40 px up moves the plane up by 40 px worth of mm (as the screen shows a mm
        // there; perspective changes that a little along the way).
        const double startMm = m_window->scene().cuts.planes.at(0).positionMm();
        const double expectedMm = 40.0 / std::abs(axial->pxPerMm.y);
        dragOnCanvas(QPointF(axial->centreLogical.x, axial->centreLogical.y), QPointF(0.0, -40.0));
        const double movedMm = m_window->scene().cuts.planes.at(0).positionMm() - startMm;
        QVERIFY2(std::abs(movedMm - expectedMm) <= 0.15 * expectedMm,
                 qPrintable(QString("moved %1 mm, expected %2").arg(movedMm).arg(expectedMm)));
        QVERIFY(differingPixels(before, render()) > 1000);
        // The panel follows: its slider shows the plane's slice.
        const SliceGeometry g = SliceGeometry::atCentre(m_window->dataset()->ct.grid, SliceOrientation::Axial);
        QCOMPARE(panel()->positionSlider()->value(),
                 g.atPositionMm(m_window->scene().cuts.planes.at(0).positionMm()).sliceIndex());
        click(panel()->cutCheck());

        // The crop box: the patient's right face (+x) shows on the screen's left in a front view;
        // dragged 30 px to the right it moves in, to the left it stops at the volume's edge.
        click(panel()->cropCheck());
        const std::vector<SceneCanvas::CutHandle> cropHandles = m_window->canvas()->cutHandles();
        const SceneCanvas::CutHandle* right = handleOf(cropHandles, -1, 0, true);
        QVERIFY2(right, "the crop box's +x face has a handle");
        QVERIFY(right->pxPerMm.x < 0.0);
        const double maxBefore = m_window->scene().cuts.crop.maxMm.x;
        const double inMm = 30.0 / std::abs(right->pxPerMm.x);
        dragOnCanvas(QPointF(right->centreLogical.x, right->centreLogical.y), QPointF(30.0, 0.0));
        const double movedIn = maxBefore - m_window->scene().cuts.crop.maxMm.x;
        QVERIFY2(std::abs(movedIn - inMm) <= 0.15 * inMm,
                 qPrintable(QString("the face moved %1 mm in, expected %2").arg(movedIn).arg(inMm)));
        const std::vector<SceneCanvas::CutHandle> movedHandles = m_window->canvas()->cutHandles();
        const SceneCanvas::CutHandle* again = handleOf(movedHandles, -1, 0, true);
        QVERIFY(again);
        dragOnCanvas(QPointF(again->centreLogical.x, again->centreLogical.y), QPointF(-300.0, 0.0));
        QCOMPARE(m_window->scene().cuts.crop.maxMm.x, maxBefore);
        QVERIFY(invalidReason(m_window->scene().cuts).empty());
        // No handle under the cursor: a drag still turns the body.
        const glm::dquat orientation = m_window->scene().camera.orientation;
        dragOnCanvas(QPointF(10.0, 10.0), QPointF(40.0, 0.0));
        QVERIFY(m_window->scene().camera.orientation != orientation);
    }

    void aSessionRestoresTheCuts()
    {
        click(panel()->cutCheck());
        panel()->orientationCombo()->setCurrentIndex(0); // axial
        panel()->sideCombo()->setCurrentIndex(2);        // always the inferior side
        const Cuts saved = m_window->scene().cuts;
        QTemporaryDir dir;
        const QString path = dir.filePath("cut.json");
        QVERIFY(m_window->saveSession(path));
        click(panel()->cutCheck());
        QVERIFY(!m_window->scene().cuts.active());
        QVERIFY(m_window->openSession(path));
        QVERIFY(panel()->cutCheck()->isChecked());
        QCOMPARE(panel()->orientationCombo()->currentIndex(), 0);
        QCOMPARE(panel()->sideCombo()->currentIndex(), 2);
        QCOMPARE(m_window->scene().cuts.planes.size(), std::size_t(1));
        QCOMPARE(m_window->scene().cuts.planes[0].pointMm.z, saved.planes[0].pointMm.z);
        QVERIFY(m_window->scene().cuts.planes[0].removes == CutSide::Negative);
    }
};

int main(int argc, char** argv)
{
    return ves::test::runWindowTest<CutPanelGuiTest>(argc, argv, "ves_gui_cut_panel_tests");
}

#include "CutPanelGuiTest.moc"
