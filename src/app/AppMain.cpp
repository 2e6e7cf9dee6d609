// vesalius: the anatomy application. Opens the embedded phantom, or the data named on the
// command line: vesalius [CT] [--labels PATH] [--anatomy FILE] [--classes FILE] [--tf FILE]
// [--session FILE]. A session given here overrides the render settings the window remembers.
#include <clocale>
#include <cstdio>
#include <string_view>

#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <QTimer>

#include "app/DatasetLoader.hpp"
#include "app/GuideTour.hpp"
#include "app/MainWindow.hpp"
#include "app/SceneCanvas.hpp"
#include "core/Version.hpp"
#include "core/util/HugePageMalloc.hpp"

int main(int argc, char** argv)
{
    // --version answers before Qt starts, so that it works without a display (package scripts,
    // a terminal over ssh); QCommandLineParser lists it in --help.
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg == "--version" || arg == "-v") {
            std::printf("%.*s\n", static_cast<int>(ves::kVersionLine.size()), ves::kVersionLine.data());
            return 0;
        }
    }
    ves::reexecWithHugePageMalloc(argv);
    ves::useOpenGl45CoreByDefault();
    QApplication app(argc, argv);
    // VTK 9.1 parses numbers with the C library: keep them locale-independent (docs/RELIABILITY.md, "Locale").
    std::setlocale(LC_NUMERIC, "C");
    QApplication::setApplicationName("Vesalius");
    QApplication::setOrganizationName("Vesalius");
    QApplication::setApplicationVersion(QString::fromUtf8(ves::kVersion.data(), ves::kVersion.size()));

    QCommandLineParser parser;
    parser.setApplicationDescription(QString::fromUtf8(ves::kVersionLine.data(), ves::kVersionLine.size()) +
                                     ": illustrative anatomy from segmented CT");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("ct", "CT file or DICOM folder (default: the embedded torso phantom)");
    const QCommandLineOption labels("labels", "Label map file or folder of masks.", "path");
    const QCommandLineOption anatomy("anatomy", "Anatomy description XML.", "file");
    const QCommandLineOption classes("classes", "TotalSegmentator class list.", "file");
    const QCommandLineOption tf("tf", "Transfer function JSON for an unsegmented CT.", "file");
    const QCommandLineOption session("session",
                                     "Session to apply once the data is shown (camera, structures, settings; "
                                     "structures matched by name).",
                                     "file.json");
    const QCommandLineOption screenshot("screenshot", "Save a screenshot of the window once it has drawn, then quit.",
                                        "file.png");
    const QCommandLineOption guide("guide-screenshots", "Take the user guide's screenshots into a folder, then quit.",
                                   "folder");
    parser.addOptions({labels, anatomy, classes, tf, session, screenshot, guide});
    parser.process(app);

    ves::DatasetSpec spec;
    const QStringList positional = parser.positionalArguments();
    spec.phantom = positional.isEmpty();
    if (!positional.isEmpty())
        spec.ct = positional.first().toStdString();
    spec.labels = parser.value(labels).toStdString();
    spec.anatomy = parser.value(anatomy).toStdString();
    spec.classes = parser.value(classes).toStdString();
    spec.tf = parser.value(tf).toStdString();

    ves::MainWindow window;
    // Through the crash-isolating probe, as File > Open does: a reader crashing on the file
    // named here ends only the probe, and the student gets the message and the phantom.
    ves::LoadResult loaded = ves::loadDatasetIsolated(spec);
    if (!loaded.error.empty()) {
        QMessageBox::critical(nullptr, QObject::tr("Could not open the data"),
                              QString::fromStdString(loaded.error) +
                                  QObject::tr("\n\nShowing the torso phantom instead."));
        ves::DatasetSpec phantom;
        phantom.phantom = true;
        loaded = ves::loadDatasetIsolated(phantom);
        if (!loaded.dataset) { // the embedded phantom fails only short of memory; say so if it does
            QMessageBox::critical(nullptr, QObject::tr("Could not open the phantom"),
                                  QString::fromStdString(loaded.error));
            return 1;
        }
    }
    window.showDataset(std::move(*loaded.dataset));
    if (!loaded.warnings.empty()) {
        QString text;
        for (const std::string& w : loaded.warnings)
            text += QString::fromStdString(w) + "\n";
        QMessageBox::warning(&window, QObject::tr("Warnings while loading"), text);
    }
    if (parser.isSet(session))
        window.openSession(parser.value(session)); // errors and warnings in a dialog; the scene kept on error
    window.show();
    if (parser.isSet(guide)) {
        window.setDialogsEnabled(false);
        window.resize(1280, 800);
        ves::runGuideTour(window, parser.value(guide));
    } else if (parser.isSet(screenshot)) {
        // For documentation: wait until the canvas has painted, then grab the whole window.
        auto* poll = new QTimer(&window);
        QObject::connect(poll, &QTimer::timeout, &window, [&window, &parser, &screenshot, poll] {
            if (window.canvas()->frameCount() < 2) {
                window.canvas()->update();
                return;
            }
            poll->stop();
            const bool saved = window.grab().save(parser.value(screenshot));
            QApplication::exit(saved ? 0 : 1);
        });
        poll->start(200);
    }
    return app.exec();
}
