#pragma once
// Shared set-up of the tests that drive the real main window: the phantom at 4 mm in a window of
// 900 x 600 with dialogs off, and a main() with a GL 4.5 core context and settings of their own.
#include <clocale>
#include <cstdlib>
#include <memory>

#include <QApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QtTest>

#include "app/MainWindow.hpp"
#include "app/SceneCanvas.hpp"
#include "core/io/SessionFile.hpp"

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

namespace ves::test {

// Runs LeakSanitizer's check now, once, instead of at exit. At exit Mesa's and Qt's threads are
// being torn down while LSan stops the world, and its tracer sometimes crashes on a thread that is
// half gone ("Tracer caught signal 11", google/sanitizers#1353): a failure that says nothing about
// our code. Here every thread is idle and everything still alive is reachable from the stack
// (the application object) or globals, so the check reports exactly the leaks of the test's run.
inline void checkForLeaksWhileThreadsAreIdle()
{
#if defined(__SANITIZE_ADDRESS__)
    __lsan_do_leak_check(); // later calls and the at-exit check are then skipped
#endif
}

// Opens the window on the phantom and waits for its first frame (QVERIFY fails the calling slot).
inline void openPhantomWindow(std::unique_ptr<MainWindow>& window)
{
    std::setlocale(LC_NUMERIC, "C");
    QSettings().clear(); // start from the defaults, whatever an earlier run remembered
    DatasetSpec spec;
    spec.phantom = true;
    spec.phantomVoxelMm = 4.0;
    Diagnostics d;
    window = std::make_unique<MainWindow>();
    window->setDialogsEnabled(false);
    window->showDataset(loadDataset(spec, d));
    window->resize(900, 600);
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    QTRY_VERIFY_WITH_TIMEOUT(window->canvas()->frameCount() > 0, 20000);
    QVERIFY2(window->canvas()->lastError().isEmpty(), qPrintable(window->canvas()->lastError()));
}

// Runs a QTest object with a GL 4.5 core default format. `applicationName` gives the program
// settings of its own (in test mode), so that parallel test programs never share them.
template <typename Test> int runWindowTest(int argc, char** argv, const char* applicationName)
{
    QStandardPaths::setTestModeEnabled(true); // QSettings and recent files stay out of the user's config
    useOpenGl45CoreByDefault();
    QApplication app(argc, argv);
    QApplication::setApplicationName(applicationName);
    int status = 0;
    {
        Test test;
        status = QTest::qExec(&test, argc, argv);
    }
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
    checkForLeaksWhileThreadsAreIdle();
    return status;
}

// Opens `spec` in `window` as File > Open data set does and checks the outcome a corpus table
// states for the file `name`: it opens with the size `detail` ("COLUMNSxROWSxSLICES"), or, when
// `opens` is false, it is refused with a message holding `detail` and `name`, and the open data
// set and its scene stay as they were. Returns "" when it did, else what went wrong.
inline QString openCorpusCase(MainWindow& window, const DatasetSpec& spec, const std::string& name, bool opens,
                              const std::string& detail)
{
    const std::string before = window.dataset()->name;
    const std::string scene = writeSessionJson(window.scene());
    QSignalSpy finished(&window, &MainWindow::loadFinished);
    window.openDataset(spec);
    if (finished.isEmpty() && !finished.wait(60000))
        return QString::fromStdString(name) + ": the load did not finish within 60 s";
    const bool ok = finished.first().first().toBool();
    const QString context = QString::fromStdString(name) + ": " + window.lastMessage();
    if (ok != opens)
        return context + (ok ? " (opened; the table says refused)" : " (refused; the table says it opens)");
    if (ok) {
        const glm::ivec3 d = window.dataset()->ct.grid.dims;
        const std::string dims = std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
        return dims == detail ? QString() : context + " opened as " + QString::fromStdString(dims);
    }
    if (!window.lastMessage().contains(QString::fromStdString(detail)) ||
        !window.lastMessage().contains(QString::fromStdString(name)))
        return context + " (the message lacks \"" + QString::fromStdString(detail) + "\" or the file's name)";
    if (window.lastMessage().contains("vesalius-probe"))
        return context + " (the probe's protocol line leaked into the message)";
    if (window.dataset()->name != before || writeSessionJson(window.scene()) != scene)
        return context + " (the refused file changed the open data set or its scene)";
    return {};
}

// Pixels whose colour differs by more than `threshold` (sum over RGB) between two images; -1
// when the sizes differ.
inline int changedPixels(const QImage& a, const QImage& b, int threshold = 30)
{
    if (a.size() != b.size())
        return -1;
    int changed = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QColor p = a.pixelColor(x, y), q = b.pixelColor(x, y);
            changed += std::abs(p.red() - q.red()) + std::abs(p.green() - q.green()) + std::abs(p.blue() - q.blue()) >
                       threshold;
        }
    return changed;
}

} // namespace ves::test
