// vesalius: the anatomy application. Opens the embedded phantom, or the data named on the
// command line: vesalius [CT] [--labels PATH] [--anatomy FILE] [--classes FILE] [--tf FILE]
// [--sample NAME] [--session FILE] [--lesson ID|FILE [--step K]]. A session given here overrides the render settings
// the window remembers. --version and --help answer without a display (package scripts, help2man, ssh).
#include <clocale>
#include <cstdio>
#include <string_view>

#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDockWidget>
#include <QMessageBox>
#include <QSettings>
#include <QTimer>

#include "app/DatasetLoader.hpp"
#include "app/GuideTour.hpp"
#include "app/LessonPanel.hpp"
#include "app/MainWindow.hpp"
#include "app/SceneCanvas.hpp"
#include "app/Translations.hpp"
#include "core/Version.hpp"
#include "core/io/Samples.hpp"
#include "core/util/HugePageMalloc.hpp"

namespace {

// The command line of the window, for the parser of the window and for --help alone.
void describeCommandLine(QCommandLineParser& parser)
{
    parser.setApplicationDescription(QString::fromUtf8(ves::kVersionLine.data(), ves::kVersionLine.size()) +
                                     ": illustrative anatomy from segmented CT");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("ct", "CT file or DICOM folder (default: the embedded torso phantom)", "[ct]");
    parser.addOptions({
        {"labels", "Label map file or folder of masks.", "path"},
        {"anatomy", "Anatomy description XML.", "file"},
        {"classes", "TotalSegmentator class list.", "file"},
        {"tf", "Transfer function JSON for an unsegmented CT.", "file"},
        {"sample",
         "Open a sample data set instead of a CT: abdomen-ct (TotalSegmentator's abdominal CT with its labels, "
         "installed with the package) or phantom.",
         "name"},
        {"session",
         "Session to apply once the data is shown (camera, structures, settings; structures matched by name).",
         "file.json"},
        {"lesson",
         "Open the Lessons dock at a lesson: a built-in one by id (vesalius-render --list-lessons lists them) or a "
         "lesson file.",
         "id|file.json"},
        {"step", "The step of --lesson to start at, from 1 (default 1).", "K"},
        {"screenshot", "Save a screenshot of the window once it has drawn, then quit.", "file.png"},
        {"guide-screenshots", "Take the user guide's screenshots into a folder, then quit.", "folder"},
    });
}

// The data set the command line names. Exits with a message on standard error when it names a
// sample that is unknown (status 2) or not installed (status 1), or a sample with a CT.
ves::DatasetSpec datasetFromCommandLine(const QCommandLineParser& parser)
{
    ves::DatasetSpec spec;
    const QStringList positional = parser.positionalArguments();
    if (parser.isSet("sample")) {
        const std::string name = parser.value("sample").toStdString();
        const auto fail = [](const std::string& message, int status) {
            std::fprintf(stderr, "vesalius: %s\n", message.c_str());
            std::exit(status);
        };
        if (!positional.isEmpty() || parser.isSet("labels") || parser.isSet("anatomy") || parser.isSet("classes") ||
            parser.isSet("tf"))
            fail("--sample opens a data set of its own; give either --sample or a CT (with --labels, --anatomy, "
                 "--classes, --tf)",
                 2);
        if (!ves::findSampleInfo(name))
            fail("unknown sample '" + name + "': the samples are " + ves::sampleNames(), 2);
        const ves::SampleLookup found = ves::locateSample(name, ves::sampleRootsBesideExecutable());
        if (!found.spec)
            fail(found.error, 1);
        return *found.spec;
    }
    spec.phantom = positional.isEmpty();
    if (!positional.isEmpty())
        spec.ct = positional.first().toStdString();
    spec.labels = parser.value("labels").toStdString();
    spec.anatomy = parser.value("anatomy").toStdString();
    spec.classes = parser.value("classes").toStdString();
    spec.tf = parser.value("tf").toStdString();
    return spec;
}

// --lesson and --step: the Lessons dock shown at that step. A lesson that cannot be opened is said
// on standard error (false: the program ends with status 2, as for a bad argument).
bool openLessonFromCommandLine(ves::MainWindow& window, const QCommandLineParser& parser)
{
    const QString lesson = parser.value("lesson");
    bool numeric = true;
    const int step = parser.isSet("step") ? parser.value("step").toInt(&numeric) : 1;
    if (!numeric || step < 1) {
        std::fprintf(stderr, "vesalius: --step needs a step number from 1, got '%s'\n",
                     parser.value("step").toLocal8Bit().constData());
        return false;
    }
    ves::LessonPanel* panel = window.lessonPanel();
    QString error;
    if (lesson.endsWith(".json", Qt::CaseInsensitive)) {
        if (!panel->openLessonFile(lesson, &error)) {
            std::fprintf(stderr, "vesalius: %s\n", error.toLocal8Bit().constData());
            return false;
        }
    }
    const std::string id = panel->currentLesson() && lesson.endsWith(".json", Qt::CaseInsensitive)
                               ? panel->currentLesson()->id
                               : lesson.toStdString();
    if (!panel->showLesson(id, step - 1)) {
        std::string ids;
        for (const ves::Lesson& l : ves::builtInLessons())
            ids += (ids.empty() ? "" : ", ") + l.id;
        std::fprintf(stderr, "vesalius: unknown lesson '%s': the built-in lessons are %s (or give a lesson file)\n",
                     id.c_str(), ids.c_str());
        return false;
    }
    if (const ves::Lesson* shown = panel->currentLesson(); step > static_cast<int>(shown->steps.size()))
        std::fprintf(stderr, "vesalius: lesson '%s' has %zu steps; showing the last\n", id.c_str(),
                     shown->steps.size());
    if (auto* dock = window.findChild<QDockWidget*>("lessonDock"))
        dock->show();
    return true;
}

} // namespace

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
        if (arg == "--help" || arg == "-h" || arg == "--help-all") {
            QCoreApplication core(argc, argv); // no display needed
            QCoreApplication::setApplicationName("vesalius");
            QCommandLineParser help;
            describeCommandLine(help);
            help.process(core); // prints the help and exits
        }
    }
    // A sample that is unknown or not installed is named before Qt starts, without a display.
    // parse() needs no application object; Qt's own options (-platform, ...) are unknown to it and
    // left to process() below.
    // The session is read here too: QGuiApplication takes "-session" (and "--session") for X
    // session management and removes it from the arguments before process() sees them.
    QString session;
    {
        QStringList arguments;
        for (int i = 0; i < argc; ++i)
            arguments << QString::fromLocal8Bit(argv[i]);
        QCommandLineParser early;
        describeCommandLine(early);
        (void)early.parse(arguments);
        if (early.isSet("sample"))
            (void)datasetFromCommandLine(early); // exits with the message when it cannot be opened
        if (early.isSet("session"))
            session = early.value("session");
    }
    ves::reexecWithHugePageMalloc(argv);
    ves::useOpenGl45CoreByDefault();
    QApplication app(argc, argv);
    // VTK 9.1 parses numbers with the C library: keep them locale-independent (docs/RELIABILITY.md, "Locale").
    std::setlocale(LC_NUMERIC, "C");
    QApplication::setApplicationName("Vesalius");
    QApplication::setOrganizationName("Vesalius");
    QApplication::setApplicationVersion(QString::fromUtf8(ves::kVersion.data(), ves::kVersion.size()));

    // The interface language the student chose (View > Interface language), else the system's.
    ves::applyInterfaceLanguage(
        ves::resolveInterfaceLanguage(QSettings().value(ves::kInterfaceLanguageKey).toString()));

    QCommandLineParser parser;
    describeCommandLine(parser);
    parser.process(app);
    const ves::DatasetSpec spec = datasetFromCommandLine(parser);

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
    const bool screenshot = parser.isSet("screenshot") || parser.isSet("guide-screenshots");
    if (!session.isEmpty()) {
        // Errors and warnings in a dialog, the scene kept on error; when taking screenshots
        // unattended, on standard error instead.
        window.setDialogsEnabled(!screenshot);
        const bool opened = window.openSession(session);
        if (screenshot && (!opened || !window.lastMessage().isEmpty()))
            std::fprintf(stderr, "vesalius: %s\n", window.lastMessage().toLocal8Bit().constData());
        window.setDialogsEnabled(true);
    }
    window.show();
    if (parser.isSet("lesson") && !openLessonFromCommandLine(window, parser)) // framed for the shown view
        return 2;
    if (parser.isSet("guide-screenshots")) {
        window.setDialogsEnabled(false);
        window.resize(1280, 800);
        ves::runGuideTour(window, parser.value("guide-screenshots"));
    } else if (parser.isSet("screenshot")) {
        // For documentation: wait until the canvas has painted, then grab the whole window.
        auto* poll = new QTimer(&window);
        QObject::connect(poll, &QTimer::timeout, &window, [&window, &parser, poll] {
            // (A layout of one slice hides the 3D view: the slice paints at once.)
            if (window.canvas()->isVisible() && window.canvas()->frameCount() < 2) {
                window.canvas()->update();
                return;
            }
            poll->stop();
            const bool saved = window.grab().save(parser.value("screenshot"));
            QApplication::exit(saved ? 0 : 1);
        });
        poll->start(200);
    }
    return app.exec();
}
