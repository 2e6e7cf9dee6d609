// The window on a context below OpenGL 4.5 (run with MESA_GL_VERSION_OVERRIDE=3.3 by ctest): no
// crash inside libepoxy, the view says what is missing, the error is reported once, and the rest
// of the window (tree, selection, sessions) keeps working.
#include <QImage>
#include <QtTest>

#include "WindowTestSupport.hpp"
#include "app/MainWindow.hpp"
#include "app/SceneCanvas.hpp"

using namespace ves;

class GlFaultWindowGuiTest : public QObject {
    Q_OBJECT
private slots:
    void aContextBelowGl45IsNamedAndTheWindowLives()
    {
        QVERIFY2(qEnvironmentVariableIsSet("MESA_GL_VERSION_OVERRIDE"), "run through ctest (gui.gl_below_4_5)");
        DatasetSpec spec;
        spec.phantom = true;
        spec.phantomVoxelMm = 6.0;
        Diagnostics d;
        MainWindow window;
        window.setDialogsEnabled(false);
        window.showDataset(loadDataset(spec, d));
        window.resize(800, 500);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        SceneCanvas* canvas = window.canvas();
        QTRY_VERIFY_WITH_TIMEOUT(!canvas->lastError().isEmpty(), 20000);
        QVERIFY2(canvas->lastError().contains("needs OpenGL 4.5") && canvas->lastError().contains("offers OpenGL 3.3"),
                 qPrintable(canvas->lastError()));
        QVERIFY2(window.lastMessage().contains("OpenGL 4.5"), qPrintable(window.lastMessage()));
        QCOMPARE(canvas->frameCount(), 0);
        // The view shows the message instead of staying black: light text on the dark fill.
        const QImage view = canvas->grabFramebuffer();
        QVERIFY(!view.isNull());
        int light = 0;
        for (int y = 0; y < view.height(); ++y)
            for (int x = 0; x < view.width(); ++x)
                light += qGray(view.pixel(x, y)) > 180;
        QVERIFY2(light > 200, qPrintable(QString("only %1 light pixels").arg(light)));
        if (const QByteArray out = qgetenv("VES_SCREENSHOT"); !out.isEmpty())
            window.grab().save(QString::fromLocal8Bit(out));
        // The rest of the window works without a view.
        window.selectSegment(1);
        QCOMPARE(window.scene().selectedSegment, 1);
        window.hideCurrent();
        window.showAll();
    }
};

int main(int argc, char** argv)
{
    return ves::test::runWindowTest<GlFaultWindowGuiTest>(argc, argv, "ves_gui_gl_fault_tests");
}

#include "GlFaultWindowGuiTest.moc"
