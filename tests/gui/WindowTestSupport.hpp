#pragma once
// Shared set-up of the tests that drive the real main window: the phantom at 4 mm in a window of
// 900 x 600 with dialogs off, and a main() with a GL 4.5 core context and settings of their own.
#include <clocale>
#include <memory>

#include <QApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QtTest>

#include "app/MainWindow.hpp"
#include "app/SceneCanvas.hpp"

namespace ves::test {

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
    Test test;
    return QTest::qExec(&test, argc, argv);
}

} // namespace ves::test
