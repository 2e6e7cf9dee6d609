// The application as a student uses it (I1, I3, I4, I7, I8, language), driving the real window
// on the phantom: tree actions and search, the focus lens, standard views, opening a broken
// file, sessions, image export and the caption language.
#include <clocale>

#include <QAction>
#include <QComboBox>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QTreeView>
#include <QtTest>

#include "WindowTestSupport.hpp"
#include "app/AnatomyTree.hpp"
#include "app/MainWindow.hpp"
#include "app/QuizPanel.hpp"
#include "app/SceneCanvas.hpp"
#include "core/io/SessionFile.hpp"
#include "core/io/VolumeIO.hpp"
#include "core/model/VisibilityHistory.hpp"
#include "core/quiz/QuizProgress.hpp"

using namespace ves;

class AppWorkflowGuiTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { test::openPhantomWindow(m_window); }

    void searchFiltersTheTreeByCaptionSynonymAndLatin()
    {
        QLineEdit* search = m_window->searchField();
        search->setText("hepar"); // the liver's Latin caption
        QVERIFY(visibleCaptions().contains("Liver"));
        QVERIFY(!visibleCaptions().contains("Heart"));
        search->setText("digestive"); // a system: all of its organs stay
        QVERIFY(visibleCaptions().contains("Stomach"));
        QVERIFY(visibleCaptions().contains("Liver"));
        search->setText("no such structure 4711");
        QVERIFY(visibleCaptions().isEmpty());
        search->clear();
        QVERIFY(visibleCaptions().size() > 30);
    }

    void hideOthersShowsOnlyTheSelectionAndShowAllBringsEverythingBack()
    {
        selectCaption("Digestive system");
        const QImage before = render();
        m_window->findChild<QPushButton*>("hideOthersButton")->click();
        const Scene& scene = m_window->scene();
        const int liver = segmentOf("Liver"), heart = segmentOf("Heart");
        QVERIFY(scene.segments[static_cast<std::size_t>(liver)].visibility == SegmentVisibility::Visible);
        QVERIFY(scene.segments[static_cast<std::size_t>(heart)].visibility == SegmentVisibility::Hidden);
        QVERIFY(scene.segments[0].visibility == SegmentVisibility::Hidden);
        QCOMPARE(findItem("Heart")->checkState(), Qt::Unchecked);
        QCOMPARE(findItem("Liver")->checkState(), Qt::Checked);
        const QImage isolated = render();
        QVERIFY(test::changedPixels(before, isolated) > 500);
        m_window->findChild<QPushButton*>("showAllButton")->click();
        QVERIFY(scene.segments[static_cast<std::size_t>(heart)].visibility == SegmentVisibility::Visible);
        QCOMPARE(findItem("Heart")->checkState(), Qt::Checked);
    }

    void showHideAndGhostActOnItemsAndGroups()
    {
        selectCaption("Skeletal system");
        m_window->setCurrentVisibility(SegmentVisibility::Ghosted);
        const Scene& scene = m_window->scene();
        QVERIFY(scene.segments[static_cast<std::size_t>(segmentOf("Sternum"))].visibility ==
                SegmentVisibility::Ghosted);
        QVERIFY(findItem("Sternum")->font().italic());
        m_window->hideCurrent();
        QVERIFY(scene.segments[static_cast<std::size_t>(segmentOf("Sternum"))].visibility == SegmentVisibility::Hidden);
        QCOMPARE(findItem("Skeletal system")->checkState(), Qt::Unchecked);
        m_window->showCurrent();
        QVERIFY(scene.segments[static_cast<std::size_t>(segmentOf("Sternum"))].visibility ==
                SegmentVisibility::Visible);
        QCOMPARE(findItem("Skeletal system")->checkState(), Qt::Checked);
    }

    void undoAndRedoEveryVisibilityChangeAltClickHides()
    {
        QAction* undo = m_window->findChild<QAction*>("undoAction");
        QAction* redo = m_window->findChild<QAction*>("redoAction");
        QVERIFY(undo && redo);
        QCoreApplication::processEvents(); // what came before is recorded
        while (undo->isEnabled())
            undo->trigger(); // a clean start: back to the states the data opened with
        const VisibilityStates opened = visibilityOf(m_window->scene());
        const int liver = segmentOf("Liver"), heart = segmentOf("Heart");
        // 1: a body system hidden (each of its structures in turn): one step.
        selectCaption("Digestive system");
        m_window->hideCurrent();
        QCoreApplication::processEvents();
        const VisibilityStates noDigestive = visibilityOf(m_window->scene());
        QVERIFY(noDigestive[static_cast<std::size_t>(liver)] == SegmentVisibility::Hidden);
        QVERIFY(undo->isEnabled() && !redo->isEnabled());
        // 2: Alt + click hides the structure under the cursor (the heart, found in the ID map).
        render();
        const QPoint onHeart = pointOnSegment(heart);
        QVERIFY2(onHeart.x() >= 0, "the heart is not on screen");
        QTest::mouseClick(m_window->canvas(), Qt::LeftButton, Qt::AltModifier, onHeart);
        QVERIFY(m_window->scene().segments[static_cast<std::size_t>(heart)].visibility == SegmentVisibility::Hidden);
        QCOMPARE(findItem("Heart")->checkState(), Qt::Unchecked);
        QCoreApplication::processEvents();
        // Undo twice (the second by its key) walks back exactly; Redo forward again.
        undo->trigger();
        QCOMPARE(visibilityOf(m_window->scene()), noDigestive);
        QCOMPARE(findItem("Heart")->checkState(), Qt::Checked);
        m_window->activateWindow(); // shortcuts reach the active window
        QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
        QTest::keyClick(m_window->canvas(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(visibilityOf(m_window->scene()), opened);
        QCOMPARE(findItem("Liver")->checkState(), Qt::Checked);
        QVERIFY(!undo->isEnabled() && redo->isEnabled());
        QTest::keyClick(m_window->canvas(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(visibilityOf(m_window->scene()), noDigestive);
        redo->trigger();
        QVERIFY(m_window->scene().segments[static_cast<std::size_t>(heart)].visibility == SegmentVisibility::Hidden);
        QVERIFY(!redo->isEnabled());
        // A new change after undo drops what was undone; Show all is a step like any other.
        undo->trigger();
        m_window->findChild<QPushButton*>("showAllButton")->click();
        QCoreApplication::processEvents();
        QVERIFY(!redo->isEnabled());
        undo->trigger();
        QCOMPARE(visibilityOf(m_window->scene()), noDigestive);
        m_window->findChild<QPushButton*>("showAllButton")->click();
        QCoreApplication::processEvents();
    }

    void peelingTakesTheBodyAwayFromTheOutsideIn()
    {
        auto* slider = m_window->findChild<QSlider*>("peelSlider");
        auto* label = m_window->findChild<QLabel*>("peelLabel");
        QVERIFY(slider && label);
        QCOMPARE(slider->value(), 0);
        QCOMPARE(slider->maximum(), 10); // the phantom has all five layers: two steps each
        const VisibilityStates whole = visibilityOf(m_window->scene());
        const auto state = [&](const char* caption) {
            return m_window->scene().segments[static_cast<std::size_t>(segmentOf(caption))].visibility;
        };
        const QImage before = render();
        slider->setValue(2);               // the skin (and the unlabelled body wall) removed
        QCoreApplication::processEvents(); // one step a move, as a student moves it
        QCOMPARE(label->text(), QString("Skin removed"));
        QVERIFY(state("Skin") == SegmentVisibility::Hidden);
        QVERIFY(m_window->scene().segments[0].visibility == SegmentVisibility::Hidden);
        QVERIFY(state("Back muscles") == SegmentVisibility::Visible);
        QCOMPARE(findItem("Skin")->checkState(), Qt::Unchecked);
        slider->setValue(5);               // muscles ghosted
        QCoreApplication::processEvents(); // one step a move, as a student moves it
        QCOMPARE(label->text(), QString("Muscles ghosted"));
        QVERIFY(state("Back muscles") == SegmentVisibility::Ghosted);
        QVERIFY(state("Sternum") == SegmentVisibility::Visible);
        slider->setValue(8);               // the skeleton removed: the organs are what is left
        QCoreApplication::processEvents(); // one step a move, as a student moves it
        QVERIFY(state("Sternum") == SegmentVisibility::Hidden);
        QVERIFY(state("Back muscles") == SegmentVisibility::Hidden);
        QVERIFY(state("Liver") == SegmentVisibility::Visible);
        QVERIFY(test::changedPixels(before, render()) > 2000);
        QCoreApplication::processEvents();
        // Undo steps back through the peel, and the slider follows.
        m_window->findChild<QAction*>("undoAction")->trigger();
        QCoreApplication::processEvents();
        QCOMPARE(slider->value(), 5);
        QVERIFY(state("Back muscles") == SegmentVisibility::Ghosted);
        // Back to 0: the body as it was.
        slider->setValue(0);
        QCoreApplication::processEvents();
        QCOMPARE(visibilityOf(m_window->scene()), whole);
        QCOMPARE(label->text(), QString("Whole body"));
        // A change made elsewhere while peeled ends the peel: the slider goes back to 0 and
        // keeps what is shown.
        slider->setValue(2);
        QCoreApplication::processEvents();
        m_window->findChild<QPushButton*>("showAllButton")->click();
        QCoreApplication::processEvents();
        QCOMPARE(slider->value(), 0);
        QVERIFY(state("Skin") != SegmentVisibility::Hidden);    // shown again (ghosted, as it opened)
        m_window->findChild<QAction*>("undoAction")->trigger(); // Show all undone: skin removed again
        QCoreApplication::processEvents();
        m_window->findChild<QAction*>("undoAction")->trigger(); // and the peel undone
        QCoreApplication::processEvents();
        QCOMPARE(visibilityOf(m_window->scene()), whole);
    }

    void theUnlabelledTissueIsATreeItemToo()
    {
        QStandardItem* context = findItem("Unlabelled tissue");
        QVERIFY(context);
        Scene& scene = m_window->scene();
        QVERIFY(scene.segments[0].visibility == SegmentVisibility::Ghosted);
        QVERIFY(context->font().italic());
        const QImage before = render();
        context->setCheckState(Qt::Unchecked);
        QVERIFY(scene.segments[0].visibility == SegmentVisibility::Hidden);
        QVERIFY(test::changedPixels(before, render()) > 200);
        context->setCheckState(Qt::Checked);
        QVERIFY(scene.segments[0].visibility == SegmentVisibility::Ghosted); // back as context
        m_window->showAll();
        QVERIFY(scene.segments[0].visibility == SegmentVisibility::Ghosted);
    }

    void theLensIsDrawnMovedAndResizedWithTheMouse()
    {
        SceneCanvas* canvas = m_window->canvas();
        const QImage without = render();
        m_window->findChild<QAction*>("lensAction")->trigger();
        QVERIFY(m_window->scene().lens.enabled);
        // The lens composites importance-aware inside; the composition setting stays the user's.
        QVERIFY(m_window->scene().settings.composition == CompositionMode::FrontToBack);
        QVERIFY(m_window->scene().importanceCompositionActive());
        const QImage with = render();
        QVERIFY(test::changedPixels(without, with) > 100); // the ring at least
        // Drag from inside the lens: it follows the mouse.
        const QPointF centre = canvas->lensCentre();
        const QPoint start = centre.toPoint();
        const QPoint end = start + QPoint(60, -30);
        drag(start, end);
        QVERIFY(std::abs(canvas->lensCentre().x() - (centre.x() + 60)) < 2.0);
        QVERIFY(std::abs(canvas->lensCentre().y() - (centre.y() - 30)) < 2.0);
        // Drag the rim outwards: it grows to the mouse's distance from the centre.
        const double radius = canvas->lensRadius();
        const QPoint rim = (canvas->lensCentre() + QPointF(radius, 0)).toPoint();
        drag(rim, rim + QPoint(40, 0));
        QVERIFY(std::abs(canvas->lensRadius() - (radius + 40)) < 2.5);
        // Ctrl + wheel shrinks it.
        const double before = canvas->lensRadius();
        QWheelEvent wheel(canvas->lensCentre(), canvas->mapToGlobal(canvas->lensCentre()), {}, QPoint(0, -120),
                          Qt::NoButton, Qt::ControlModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(canvas, &wheel);
        QVERIFY(canvas->lensRadius() < before);
        m_window->findChild<QAction*>("lensAction")->trigger();
        QVERIFY(!m_window->scene().lens.enabled);
    }

    void standardViewsAnimateToTheCamera()
    {
        SceneCanvas* canvas = m_window->canvas();
        QKeySequence left(QString("Ctrl+3"));
        QAction* action = nullptr;
        for (QAction* a : m_window->findChildren<QAction*>())
            if (a->shortcut() == left)
                action = a;
        QVERIFY(action);
        action->trigger();
        QVERIFY(canvas->animating());
        QTRY_VERIFY_WITH_TIMEOUT(!canvas->animating(), 3000);
        const Dataset* data = m_window->dataset();
        glm::dvec3 centre;
        double radius = 1;
        boundingSphere(data->ct.grid, centre, radius);
        const Camera expected = standardViewCamera(StandardView::Left, centre, radius);
        QVERIFY(glm::length(m_window->scene().camera.forward() - expected.forward()) < 1e-6);
        QVERIFY(std::abs(m_window->scene().camera.distanceMm - expected.distanceMm) < 1e-6);
        QTRY_VERIFY_WITH_TIMEOUT(!canvas->interacting(), 3000);
    }

    void aBrokenFileGivesAnErrorAndKeepsTheScene()
    {
        QTemporaryDir dir;
        const QString broken = dir.filePath("broken.nii");
        QFile f(broken);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is not a NIfTI file at all, just text");
        f.close();
        const std::size_t segments = m_window->scene().segments.size();
        const std::string name = m_window->dataset()->name;
        QSignalSpy finished(m_window.get(), &MainWindow::loadFinished);
        DatasetSpec spec;
        spec.ct = broken.toStdString();
        m_window->openDataset(spec);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
        QCOMPARE(finished.first().first().toBool(), false);
        QVERIFY2(m_window->lastMessage().contains("broken.nii"), qPrintable(m_window->lastMessage()));
        QCOMPARE(m_window->scene().segments.size(), segments);
        QCOMPARE(m_window->dataset()->name, name);
        QVERIFY(!render().isNull());
    }

    void aSessionSavesAndReopensTheSameState()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("lesson.json");
        Scene& scene = m_window->scene();
        const int liver = segmentOf("Liver");
        scene.segments[static_cast<std::size_t>(liver)].visibility = SegmentVisibility::Ghosted;
        scene.segments[static_cast<std::size_t>(liver)].importance = 7.5;
        scene.settings.shading = ShadingMode::Tone;
        scene.camera.orbit({0, 0, 1}, 33.0);
        m_window->selectSegment(segmentOf("Heart"));
        QVERIFY(m_window->saveSession(path));
        const Camera saved = scene.camera;
        // Change everything, then reopen.
        scene.segments[static_cast<std::size_t>(liver)].visibility = SegmentVisibility::Visible;
        scene.segments[static_cast<std::size_t>(liver)].importance = 1.0;
        scene.settings.shading = ShadingMode::BlinnPhong;
        scene.camera.orbit({0, 0, 1}, 50.0);
        QVERIFY(m_window->openSession(path));
        QVERIFY(scene.segments[static_cast<std::size_t>(liver)].visibility == SegmentVisibility::Ghosted);
        QCOMPARE(scene.segments[static_cast<std::size_t>(liver)].importance, 7.5);
        QVERIFY(scene.settings.shading == ShadingMode::Tone);
        QVERIFY(glm::length(scene.camera.forward() - saved.forward()) < 1e-9);
        QCOMPARE(scene.selectedSegment, segmentOf("Heart"));
        QVERIFY(findItem("Liver")->font().italic());
        // A damaged session: an error, and nothing changes.
        const QString damaged = dir.filePath("damaged.json");
        QFile f(damaged);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"version\": 1, \"segments\": [ {\"label\": 5, \"state\": \"sideways\"");
        f.close();
        QVERIFY(!m_window->openSession(damaged));
        QVERIFY2(m_window->lastMessage().contains("damaged.json"), qPrintable(m_window->lastMessage()));
        QVERIFY(scene.segments[static_cast<std::size_t>(liver)].visibility == SegmentVisibility::Ghosted);
        QVERIFY(scene.settings.shading == ShadingMode::Tone);
        m_window->showAll();
        scene.settings.shading = ShadingMode::BlinnPhong;
    }

    void exportWritesTheViewWithLabelsAtAnySize()
    {
        const QImage view = m_window->exportImage();
        QVERIFY(!view.isNull());
        const qreal dpr = m_window->canvas()->devicePixelRatioF();
        QCOMPARE(view.width(), qRound(m_window->canvas()->width() * dpr));
        const QImage large = m_window->exportImage(QSize(1280, 800));
        QCOMPARE(large.size(), QSize(1280, 800));
        // Labels are drawn: light text pixels in the left and right margins beside the body.
        int light = 0;
        for (int y = 0; y < large.height(); ++y)
            for (int x = 0; x < large.width() / 4; ++x)
                light += qGray(large.pixel(x, y)) > 200;
        QVERIFY2(light > 100, qPrintable(QString("%1 light pixels").arg(light)));
    }

    void theCaptionLanguageAppliesToTreeInfoAndLabels()
    {
        m_window->setLanguage("la");
        QVERIFY(findItem("Hepar") != nullptr);
        m_window->selectSegment(segmentOf("Hepar"));
        QVERIFY(m_window->infoView()->toHtml().contains("Hepar"));
        render();
        const LabelLayout* layout = m_window->canvas()->labelLayout();
        QVERIFY(layout && !layout->labels.empty());
        int differsFromEnglish = 0;
        for (const PlacedLabel& l : layout->labels) {
            const AnatomyLabel* label =
                m_window->dataset()->anatomy.findLabel(m_window->scene().segments[l.segment].labelValue);
            QCOMPARE(QString::fromStdString(l.caption), QString::fromStdString(localized(label->caption, "la")));
            differsFromEnglish += l.caption != label->defaultCaption();
        }
        QVERIFY(differsFromEnglish > 5);
        m_window->setLanguage("");
        QVERIFY(findItem("Liver") != nullptr);
    }

    void germanFromTheLanguageMenuAppliesToTreeInfoAndSearch()
    {
        QAction* german = nullptr;
        for (QAction* a : m_window->findChildren<QAction*>())
            if (a->text() == "German (Deutsch)")
                german = a;
        QVERIFY2(german, "the caption-language menu offers no German");
        german->trigger();
        QVERIFY(german->isChecked());
        QVERIFY(findItem("Leber") != nullptr);
        QVERIFY(findItem("Verdauungssystem") != nullptr);
        m_window->selectSegment(segmentOf("Leber"));
        const QString info = m_window->infoView()->toPlainText();
        QVERIFY2(info.startsWith("Leber"), qPrintable(info));
        QVERIFY2(info.contains("The largest internal organ"), qPrintable(info)); // no German text: English
        QVERIFY2(info.contains("Also: Hepar"), qPrintable(info));                // the German synonyms
        // Search finds German and Swedish synonyms.
        QLineEdit* search = m_window->searchField();
        search->setText("zwerchfellmuskel");
        QCOMPARE(visibleCaptions().filter("Zwerchfell").size(), 1);
        QVERIFY(!visibleCaptions().contains("Leber"));
        search->setText("mellang\u00e4rdet");
        QVERIFY(visibleCaptions().contains("Zwerchfell"));
        search->clear();
        m_window->setLanguage("");
        QVERIFY(findItem("Liver") != nullptr);
        m_window->selectSegment(segmentOf("Liver"));
        QVERIFY2(m_window->infoView()->toPlainText().contains("Also: Hepar"),
                 qPrintable(m_window->infoView()->toPlainText()));
    }

    void aQuizRoundInTheWindowHidesNamesAndScoresClicks()
    {
        QuizPanel* quiz = m_window->quizPanel();
        quiz->setSeed(7);
        quiz->findChild<QSpinBox*>("quizQuestionCount")->setValue(2);
        QComboBox* mode = quiz->findChild<QComboBox*>("quizMode");
        mode->setCurrentIndex(mode->findData(static_cast<int>(QuizMode::Clicks)));
        QComboBox* where = quiz->findChild<QComboBox*>("quizWhere"); // the 3D view's questions
        where->setCurrentIndex(where->findData(static_cast<int>(QuizPanel::Where::View3d)));
        render();
        QVERIFY(m_window->canvas()->labelLayout() != nullptr);
        quiz->findChild<QPushButton*>("quizStart")->click();
        QVERIFY(quiz->active());
        QVERIFY2(m_window->canvas()->labelLayout() == nullptr, "labels would give the names away");
        // Question 1: click the named structure in the view (found through the canvas's ID map).
        const QuizQuestion* question = quiz->quiz()->current();
        QVERIFY(question && question->kind == QuestionKind::FindTheNamed);
        render();
        const QPoint at = pointOnSegment(question->segment);
        QVERIFY2(at.x() >= 0, "the asked structure is not on screen");
        QTest::mouseClick(m_window->canvas(), Qt::LeftButton, Qt::NoModifier, at);
        QCOMPARE(quiz->quiz()->correctCount(), 1);
        quiz->findChild<QPushButton*>("quizNext")->click();
        // Question 2: a click on the background is a mistake ("nothing").
        QTest::mouseClick(m_window->canvas(), Qt::LeftButton, Qt::NoModifier, QPoint(2, 2));
        QVERIFY(quiz->quiz()->finished());
        QCOMPARE(quiz->quiz()->correctCount(), 1);
        QCOMPARE(static_cast<int>(quiz->quiz()->mistakes().size()), 1);
        QVERIFY(quiz->findChild<QListWidget*>("quizReview")->count() == 1);
        QVERIFY(!quiz->active());
        QVERIFY2(m_window->canvas()->labelLayout() != nullptr, "labels come back after the quiz");
        // The next run remembers: a new window reads the progress from the settings, the
        // structure missed in box 1, the one known in box 2.
        const std::string missed = progressKey(m_window->scene(), m_window->dataset()->anatomy,
                                               quiz->quiz()->mistakes().front().correctSegment);
        const std::string known =
            progressKey(m_window->scene(), m_window->dataset()->anatomy, quiz->quiz()->questions().front().segment);
        MainWindow nextRun;
        const QuizProgress& remembered = nextRun.quizPanel()->learningProgress();
        QVERIFY(remembered.find(missed) && remembered.find(known));
        QCOMPARE(remembered.find(missed)->box, 1);
        QCOMPARE(remembered.find(known)->box, 2);
        QCOMPARE(remembered.quizzes(), quiz->learningProgress().quizzes());
    }

    void aReaderCrashIsReportedAndTheSceneSurvives()
    {
        // A small valid CT, so that only the injected crash can fail its load; a VTI file, read by
        // VTK's reader, which runs in the probe.
        QTemporaryDir dir;
        Volume ct;
        ct.grid.dims = {6, 5, 4};
        ct.grid.voxelToWorld = glm::dmat4(2.0);
        ct.grid.voxelToWorld[3][3] = 1.0;
        ct.values.assign(ct.grid.voxelCount(), 300.0f);
        const std::string path = dir.filePath("small.vti").toStdString();
        writeVolume(ct, path);
        DatasetSpec spec;
        spec.ct = path;
        const std::size_t segments = m_window->scene().segments.size();
        const std::string name = m_window->dataset()->name;
        QSignalSpy finished(m_window.get(), &MainWindow::loadFinished);
        qputenv("VES_PROBE_CRASH_FOR_TESTS", "1");
        m_window->openDataset(spec);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
        qunsetenv("VES_PROBE_CRASH_FOR_TESTS");
        QCOMPARE(finished.at(0).at(0).toBool(), false);
        QVERIFY2(m_window->lastMessage().contains("crashed") && m_window->lastMessage().contains("small.vti"),
                 qPrintable(m_window->lastMessage()));
        QCOMPARE(m_window->scene().segments.size(), segments);
        QCOMPARE(m_window->dataset()->name, name);
        // Without the crash the same file opens.
        m_window->openDataset(spec);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 20000);
        QCOMPARE(finished.at(1).at(0).toBool(), true);
        QVERIFY(m_window->dataset()->ct.grid.dims == glm::ivec3(6, 5, 4));
        // A data set named on the command line loads through the same probe (AppMain calls
        // loadDatasetIsolated): the crash ends only the probe, and the result says so.
        qputenv("VES_PROBE_CRASH_FOR_TESTS", "1");
        const LoadResult crashed = loadDatasetIsolated(spec);
        qunsetenv("VES_PROBE_CRASH_FOR_TESTS");
        QVERIFY(!crashed.dataset);
        QVERIFY2(QString::fromStdString(crashed.error).contains("crashed"), crashed.error.c_str());
        const LoadResult loaded = loadDatasetIsolated(spec);
        QVERIFY2(loaded.error.empty(), loaded.error.c_str());
        QVERIFY(loaded.dataset && loaded.dataset->ct.grid.dims == glm::ivec3(6, 5, 4));
        // A NIfTI file is decoded by our own code, in process: no probe runs for it, so the crash
        // injected into the probe cannot happen and the file opens.
        const std::string nifti = dir.filePath("small.nii").toStdString();
        writeVolume(ct, nifti);
        DatasetSpec niftiSpec;
        niftiSpec.ct = nifti;
        qputenv("VES_PROBE_CRASH_FOR_TESTS", "1");
        const LoadResult own = loadDatasetIsolated(niftiSpec);
        qunsetenv("VES_PROBE_CRASH_FOR_TESTS");
        QVERIFY2(own.error.empty(), own.error.c_str());
        QVERIFY(own.dataset && own.dataset->ct.grid.dims == glm::ivec3(6, 5, 4));
    }

    // The wheel zooms within limits that follow the data's size: a volume of 1e-3 mm voxels stays
    // in view and can be entered, as a CT in millimetres does.
    void wheelZoomFollowsTheScaleOfTheData()
    {
        Dataset tiny;
        tiny.name = "micro";
        tiny.ct.grid.dims = {16, 16, 16};
        tiny.ct.grid.voxelToWorld = glm::dmat4(1e-3);
        tiny.ct.grid.voxelToWorld[3] = glm::dvec4(-8e-3, -8e-3, -8e-3, 1.0);
        tiny.ct.values.assign(tiny.ct.grid.voxelCount(), -1000.0f);
        for (int k = 4; k < 12; ++k)
            for (int j = 4; j < 12; ++j)
                for (int i = 4; i < 12; ++i)
                    tiny.ct.values[tiny.ct.index(i, j, k)] = 1500.0f; // bone: opaque in the CT preset
        m_window->showDataset(std::move(tiny));
        SceneCanvas* canvas = m_window->canvas();
        glm::dvec3 centre;
        double radiusMm = 0.0;
        boundingSphere(m_window->dataset()->ct.grid, centre, radiusMm);
        const auto wheel = [canvas](int notches) {
            for (int n = 0; n < std::abs(notches); ++n) {
                const QPointF at(canvas->width() / 2.0, canvas->height() / 2.0);
                QWheelEvent e(at, canvas->mapToGlobal(at), {}, QPoint(0, notches > 0 ? 120 : -120), Qt::NoButton,
                              Qt::NoModifier, Qt::NoScrollPhase, false);
                QApplication::sendEvent(canvas, &e);
            }
        };
        wheel(-60); // far out
        QVERIFY2(m_window->scene().camera.distanceMm <= 20.0 * radiusMm + 1e-12,
                 qPrintable(QString::number(m_window->scene().camera.distanceMm)));
        QVERIFY(m_window->scene().camera.distanceMm > 2.0 * radiusMm);
        const QImage far = render();
        const QColor background = far.pixelColor(2, 2);
        int covered = 0;
        for (int y = 0; y < far.height(); y += 4)
            for (int x = 0; x < far.width(); x += 4)
                covered += far.pixelColor(x, y) != background;
        QVERIFY2(covered > 0, "the micro volume must still show when zoomed out");
        wheel(80); // all the way in: inside the volume, not 10 mm behind it
        QVERIFY(m_window->scene().camera.distanceMm >= 0.05 * radiusMm - 1e-12);
        QVERIFY2(m_window->scene().camera.distanceMm < radiusMm,
                 qPrintable(QString::number(m_window->scene().camera.distanceMm)));
    }

    void cleanupTestCase() { m_window.reset(); }

private:
    QImage render() { return m_window->canvas()->renderImage(); } // the full frame, never a preview

    void drag(QPoint from, QPoint to)
    {
        SceneCanvas* canvas = m_window->canvas();
        QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, from);
        for (int i = 1; i <= 4; ++i) {
            const QPoint p = from + (to - from) * i / 4;
            QMouseEvent move(QEvent::MouseMove, p, canvas->mapToGlobal(p), Qt::NoButton, Qt::LeftButton,
                             Qt::NoModifier);
            QApplication::sendEvent(canvas, &move);
        }
        QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, to);
    }

    // A widget point whose ID-map pixel shows `segment`, or (-1, -1).
    QPoint pointOnSegment(int segment) const
    {
        SceneCanvas* canvas = m_window->canvas();
        for (int y = 2; y < canvas->height(); y += 3)
            for (int x = 2; x < canvas->width(); x += 3) {
                // Skip label boxes: segmentAt prefers them, but the quiz hides labels anyway.
                if (canvas->segmentAt(QPointF(x, y)) == segment)
                    return {x, y};
            }
        return {-1, -1};
    }

    QStandardItem* findItem(const QString& caption) const
    {
        const QModelIndexList hits = m_window->treeModel()->match(m_window->treeModel()->index(0, 0), Qt::DisplayRole,
                                                                  caption, 1, Qt::MatchExactly | Qt::MatchRecursive);
        return hits.isEmpty() ? nullptr : m_window->treeModel()->itemFromIndex(hits.first());
    }

    int segmentOf(const QString& caption) const
    {
        QStandardItem* item = findItem(caption);
        return item ? m_window->scene().segmentOfLabel(item->data(AnatomyTreeModel::kLabelRole).toLongLong()) : -1;
    }

    void selectCaption(const QString& caption)
    {
        QStandardItem* item = findItem(caption);
        QVERIFY(item);
        QTreeView* tree = m_window->treeView();
        const auto* proxy = qobject_cast<const QAbstractProxyModel*>(tree->model());
        tree->setCurrentIndex(proxy->mapFromSource(item->index()));
    }

    // Captions of the label items the (filtered) tree shows.
    QStringList visibleCaptions() const
    {
        QStringList out;
        const QAbstractItemModel* model = m_window->treeView()->model();
        const std::function<void(const QModelIndex&)> visit = [&](const QModelIndex& parent) {
            for (int r = 0; r < model->rowCount(parent); ++r) {
                const QModelIndex i = model->index(r, 0, parent);
                if (i.data(AnatomyTreeModel::kLabelRole).isValid())
                    out << i.data().toString();
                visit(i);
            }
        };
        visit({});
        return out;
    }

    std::unique_ptr<MainWindow> m_window;
};

int main(int argc, char** argv)
{
    return ves::test::runWindowTest<AppWorkflowGuiTest>(argc, argv, "ves_gui_workflow_tests");
}

#include "AppWorkflowGuiTest.moc"
