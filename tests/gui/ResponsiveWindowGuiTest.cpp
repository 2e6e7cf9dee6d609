// A window that never freezes (R10): each paint ray casts within a budget. These tests
// do not time anything (timings are the bench's, `vesalius-bench --interaction`); they shrink the
// budget so that the progressive path runs on any machine, and check what it promises: the full
// frame is built over several paints with the event loop running in between, it equals the frame
// rendered whole, previews are not counted as frames, and drags pick their resolution from it.
#include <memory>

#include <QMouseEvent>
#include <QTimer>

#include "WindowTestSupport.hpp"

using namespace ves;

class ResponsiveWindowGuiTest : public QObject {
    Q_OBJECT
    std::unique_ptr<MainWindow> m_window;
    SceneCanvas* canvas() const { return m_window->canvas(); }

    // Hides or shows the first structure, as the tree does: a new state to render.
    void changeScene()
    {
        Scene& scene = m_window->scene();
        SegmentState& s = scene.segments.at(1);
        s.visibility =
            s.visibility == SegmentVisibility::Hidden ? SegmentVisibility::Visible : SegmentVisibility::Hidden;
        scene.touch();
        canvas()->update();
    }

    void drag(QPoint from, QPoint to)
    {
        QTest::mousePress(canvas(), Qt::LeftButton, Qt::NoModifier, from);
        QMouseEvent move(QEvent::MouseMove, to, canvas()->mapToGlobal(to), Qt::NoButton, Qt::LeftButton,
                         Qt::NoModifier);
        QApplication::sendEvent(canvas(), &move);
    }

private slots:
    void init()
    {
        ves::test::openPhantomWindow(m_window);
        canvas()->setLabelsVisible(false); // the comparison is of the volume image
    }
    void cleanup() { m_window.reset(); }

    void aFullFrameIsBuiltOverSeveralPaintsAndEqualsTheWholeFrame()
    {
        canvas()->setFrameBudgetMs(0.05); // far below any frame's cost: bands, a few rows each
        int paintsWhileRefining = 0, timerTicksWhileRefining = 0, framesCountedWhileRefining = 0;
        int framesAtRefinement = -1;
        connect(canvas(), &QOpenGLWidget::frameSwapped, this, [&] {
            if (!canvas()->refining())
                return;
            ++paintsWhileRefining;
            if (framesAtRefinement < 0)
                framesAtRefinement = canvas()->frameCount();
            framesCountedWhileRefining = canvas()->frameCount() - framesAtRefinement;
        });
        QTimer ticker;
        ticker.setInterval(0);
        connect(&ticker, &QTimer::timeout, this, [&] { timerTicksWhileRefining += canvas()->refining() ? 1 : 0; });
        ticker.start();
        const int frames = canvas()->frameCount();
        changeScene();
        QTRY_VERIFY_WITH_TIMEOUT(canvas()->refining(), 10000);
        QCOMPARE(canvas()->frameCount(), frames); // the preview is not a frame
        QTRY_VERIFY_WITH_TIMEOUT(canvas()->frameCount() > frames, 60000);
        QVERIFY(!canvas()->refining());
        QCOMPARE(framesCountedWhileRefining, 0); // previews and partial images are not frames
        QVERIFY2(paintsWhileRefining >= 3, qPrintable(QString::number(paintsWhileRefining)));
        QVERIFY2(timerTicksWhileRefining > 0, "the event loop did not run between the bands");
        QCOMPARE(canvas()->lastResolutionScale(),
                 SceneCanvas::kMinInteractionScaleForTests()); // the preview, within the budget
        // The bands add up to the frame rendered whole.
        canvas()->setFrameBudgetMs(1e9);
        const QImage banded = canvas()->grabFramebuffer();
        const qreal dpr = canvas()->devicePixelRatioF();
        const QImage whole =
            canvas()->renderImage(QSize(qRound(canvas()->width() * dpr), qRound(canvas()->height() * dpr)));
        QCOMPARE(banded.size(), whole.size());
        QVERIFY(banded.convertToFormat(QImage::Format_RGB32) == whole.convertToFormat(QImage::Format_RGB32));
    }

    void aFrameThatFitsTheBudgetIsRenderedWhole()
    {
        canvas()->setFrameBudgetMs(1e9);
        changeScene();
        const int frames = canvas()->frameCount();
        QTRY_VERIFY_WITH_TIMEOUT(canvas()->frameCount() > frames, 30000);
        changeScene(); // with the cost measured, the next one fits: no preview, no bands
        int refiningPaints = 0;
        connect(canvas(), &QOpenGLWidget::frameSwapped, this, [&] { refiningPaints += canvas()->refining() ? 1 : 0; });
        const int again = canvas()->frameCount();
        QTRY_VERIFY_WITH_TIMEOUT(canvas()->frameCount() > again, 30000);
        QCOMPARE(refiningPaints, 0);
        QCOMPARE(canvas()->lastResolutionScale(), 1.0);
    }

    void dragsPickTheirResolutionFromTheBudget()
    {
        const QPoint c = canvas()->rect().center();
        // A budget no frame meets: the smallest interaction resolution.
        canvas()->setFrameBudgetMs(0.01);
        drag(c, c + QPoint(30, 5));
        const int frames = canvas()->frameCount();
        QTRY_VERIFY_WITH_TIMEOUT(canvas()->frameCount() > frames + 1, 20000);
        QMouseEvent move(QEvent::MouseMove, c + QPoint(60, 10), canvas()->mapToGlobal(c + QPoint(60, 10)), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(canvas(), &move);
        const int moved = canvas()->frameCount();
        QTRY_VERIFY_WITH_TIMEOUT(canvas()->frameCount() > moved, 20000);
        QVERIFY(canvas()->interacting());
        QCOMPARE(canvas()->lastResolutionScale(), SceneCanvas::kMinInteractionScaleForTests());
        // A budget every frame meets: the interaction resolution setting is the upper bound.
        canvas()->setFrameBudgetMs(1e9);
        QApplication::sendEvent(canvas(), &move);
        canvas()->update();
        const int later = canvas()->frameCount();
        QTRY_VERIFY_WITH_TIMEOUT(canvas()->frameCount() > later, 20000);
        QCOMPARE(canvas()->lastResolutionScale(), m_window->scene().settings.interactionResolution);
        QTest::mouseRelease(canvas(), Qt::LeftButton, Qt::NoModifier, c + QPoint(60, 10));
        QTRY_VERIFY_WITH_TIMEOUT(!canvas()->interacting() && !canvas()->refining(), 30000);
    }
};

int main(int argc, char** argv)
{
    return ves::test::runWindowTest<ResponsiveWindowGuiTest>(argc, argv, "ves_gui_responsive_tests");
}

#include "ResponsiveWindowGuiTest.moc"
