// The Lessons dock in the real window (issue 17, item 3): a built-in lesson played step by step
// (states, camera, selection and progress as the step file says), a question answered by clicks in
// the view with the labels off meanwhile, a link in the text selecting its structure, and a lesson
// written in the window (Record step, Replace, Delete), saved, opened again and kept in a session.
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTextBrowser>
#include <QTreeView>
#include <QUrl>

#include "WindowTestSupport.hpp"
#include "app/LessonPanel.hpp"
#include "core/lesson/LessonPlayback.hpp"

using namespace ves;

class LessonsWindowGuiTest : public QObject {
    Q_OBJECT

private slots:
    void init()
    {
        ves::test::openPhantomWindow(m_window);
        m_window->findChild<QDockWidget*>("lessonDock")->show();
        QVERIFY(m_window->lessonPanel()->isVisible());
    }
    void cleanup() { m_window.reset(); }

    void aBuiltInLessonPlaysStepByStep()
    {
        LessonPanel* panel = m_window->lessonPanel();
        auto* chooser = panel->findChild<QComboBox*>("lessonChooser");
        const int index = chooser->findData(QString("upper-abdomen"));
        QVERIFY(index > 0);
        chooser->setCurrentIndex(index); // as the student picks it
        QVERIFY(panel->currentLesson());
        QCOMPARE(panel->currentLesson()->id, std::string("upper-abdomen"));
        QCOMPARE(panel->findChild<QLabel*>("lessonProgressText")->text(), QString("Step 1 of 6"));
        waitForStill();
        // Step 1: the upper abdominal organs shown, the rest ghosted, from the front.
        QVERIFY(state("Liver") == SegmentVisibility::Visible);
        QVERIFY(state("Right kidney") == SegmentVisibility::Visible);
        QVERIFY(state("Heart") == SegmentVisibility::Ghosted);
        QVERIFY(state("Right femur") == SegmentVisibility::Ghosted);
        QVERIFY(glm::dot(m_window->scene().camera.forward(), glm::dvec3(0, -1, 0)) > 0.999); // looking at the front
        QVERIFY(!panel->findChild<QPushButton*>("lessonBack")->isEnabled());

        // Step 2: the liver selected (tree and description), a question waiting, the labels off.
        QTest::mouseClick(panel->findChild<QPushButton*>("lessonNext"), Qt::LeftButton);
        QCOMPARE(panel->currentStep(), 1);
        QCOMPARE(m_window->treeView()->currentIndex().data().toString(), QString("Liver"));
        QVERIFY(m_window->infoView()->toPlainText().contains("largest internal organ"));
        QVERIFY(panel->questionWaiting());
        QVERIFY(!m_window->canvas()->labelsVisible());
        waitForStill();
        // A click on the liver is wrong and says what was clicked; the question still waits.
        QTest::mouseClick(m_window->canvas(), Qt::LeftButton, {}, pixelOf("Liver"));
        auto* feedback = panel->findChild<QLabel*>("lessonFeedback");
        QVERIFY2(feedback->text().contains("That is the Liver"), qPrintable(feedback->text()));
        QVERIFY(panel->questionWaiting());
        QCOMPARE(m_window->treeView()->currentIndex().data().toString(), QString("Liver")); // not a selection
        // The gallbladder is right: the explanation, the answer selected, the labels back.
        QTest::mouseClick(m_window->canvas(), Qt::LeftButton, {}, pixelOf("Gallbladder"));
        QVERIFY2(feedback->text().startsWith("Right: Gallbladder."), qPrintable(feedback->text()));
        QVERIFY(feedback->text().contains("concentrates bile"));
        QVERIFY(!panel->questionWaiting());
        QVERIFY(m_window->canvas()->labelsVisible());
        QCOMPARE(m_window->treeView()->currentIndex().data().toString(), QString("Gallbladder"));

        // Step 3, then back to step 2: each step shows the same whatever came before.
        QTest::mouseClick(panel->findChild<QPushButton*>("lessonNext"), Qt::LeftButton);
        QVERIFY(state("Stomach") == SegmentVisibility::Visible);
        QVERIFY(state("Gallbladder") == SegmentVisibility::Ghosted);
        QTest::mouseClick(panel->findChild<QPushButton*>("lessonBack"), Qt::LeftButton);
        QVERIFY(state("Gallbladder") == SegmentVisibility::Visible);
        QVERIFY(state("Stomach") == SegmentVisibility::Ghosted);
        // Giving up reveals the answer.
        QVERIFY(panel->questionWaiting());
        QTest::mouseClick(panel->findChild<QPushButton*>("lessonShowAnswer"), Qt::LeftButton);
        QVERIFY(feedback->text().startsWith("The answer: Gallbladder."));
        QCOMPARE(m_window->treeView()->currentIndex().data().toString(), QString("Gallbladder"));

        // The last step: from the back, Next disabled; a link in its text selects its structure.
        for (int k = 0; k < 10; ++k)
            panel->next();
        QCOMPARE(panel->currentStep(), 5);
        QVERIFY(!panel->findChild<QPushButton*>("lessonNext")->isEnabled());
        waitForStill();
        QVERIFY(glm::dot(m_window->scene().camera.forward(), glm::dvec3(0, 1, 0)) > 0.999); // from behind
        panel->revealAnswer();
        auto* text = panel->findChild<QTextBrowser*>("lessonText");
        QVERIFY(text->toPlainText().contains("the right kidney and the left kidney"));
        emit text->anchorClicked(QUrl("link:0")); // [[Right kidney]], the first link
        QCOMPARE(m_window->treeView()->currentIndex().data().toString(), QString("Right kidney"));
        // A new data set ends the lesson.
        DatasetSpec spec;
        spec.phantom = true;
        spec.phantomVoxelMm = 6.0;
        Diagnostics d;
        m_window->showDataset(loadDataset(spec, d));
        QVERIFY(!panel->currentLesson());
        QCOMPARE(chooser->currentIndex(), 0);
    }

    void aTeacherWritesALessonInTheWindow()
    {
        LessonPanel* panel = m_window->lessonPanel();
        auto* toggle = panel->findChild<QCheckBox*>("lessonWriteToggle");
        QVERIFY(!panel->findChild<QWidget*>("lessonWriteArea")->isVisible());
        toggle->setChecked(true);
        QVERIFY(panel->findChild<QWidget*>("lessonWriteArea")->isVisible());
        // Step 1: the stomach hidden, the spleen selected, the camera turned.
        Scene& scene = m_window->scene();
        const int stomach = segment("Stomach"), spleen = segment("Spleen");
        scene.segments[static_cast<std::size_t>(stomach)].visibility = SegmentVisibility::Hidden;
        m_window->selectSegment(spleen);
        scene.camera.orbit({0, 0, 1}, 70.0);
        const Camera first = scene.camera;
        panel->findChild<QLineEdit*>("lessonTitleEdit")->setText("Left upper quadrant");
        panel->findChild<QLineEdit*>("lessonStepTitleEdit")->setText("Spleen");
        panel->findChild<QPlainTextEdit*>("lessonStepTextEdit")->setPlainText("The [[Spleen]] lies here.");
        panel->findChild<QLineEdit*>("lessonAskEdit")->setText("Click the spleen.");
        panel->findChild<QLineEdit*>("lessonAnswerEdit")->setText("Spleen");
        QTest::mouseClick(panel->findChild<QPushButton*>("lessonRecord"), Qt::LeftButton);
        QCOMPARE(panel->ownLessons().size(), std::size_t(1));
        const Lesson& own = panel->ownLessons().front();
        QCOMPARE(own.id, std::string("left-upper-quadrant"));
        QCOMPARE(own.steps.size(), std::size_t(1));
        QVERIFY(own.steps[0].question);
        auto* chooser = panel->findChild<QComboBox*>("lessonChooser");
        QCOMPARE(chooser->currentText(), QString("Left upper quadrant (yours)"));
        panel->revealAnswer();

        // Step 2: everything shown again from the front, recorded after step 1.
        for (SegmentState& s : scene.segments)
            s.visibility = SegmentVisibility::Visible;
        scene.camera = first;
        scene.camera.orbit({0, 0, 1}, -70.0);
        panel->findChild<QLineEdit*>("lessonStepTitleEdit")->setText("Everything");
        panel->findChild<QPlainTextEdit*>("lessonStepTextEdit")->setPlainText("All of it.");
        panel->findChild<QLineEdit*>("lessonAskEdit")->clear();
        panel->recordStep();
        QCOMPARE(panel->ownLessons().front().steps.size(), std::size_t(2));
        QCOMPARE(panel->currentStep(), 1);

        // Back to step 1: the recorded view comes back.
        panel->back();
        waitForStill();
        QVERIFY(state("Stomach") == SegmentVisibility::Hidden);
        QCOMPARE(m_window->treeView()->currentIndex().data().toString(), QString("Spleen"));
        QVERIFY(std::abs(glm::dot(scene.camera.orientation, first.orientation)) > 1.0 - 1e-9);

        // Saved as a file and opened again: the same lesson.
        const QString path = QDir::temp().filePath("vesalius-gui-lesson.json");
        QString error;
        QVERIFY2(panel->saveLessonFile(path, &error), qPrintable(error));
        QVERIFY2(panel->openLessonFile(path, &error), qPrintable(error));
        QCOMPARE(panel->ownLessons().size(), std::size_t(1)); // same id: replaced, not doubled
        // Delete step 2, replace step 1 with the view now.
        panel->showLesson("left-upper-quadrant", 1);
        panel->deleteStep();
        QCOMPARE(panel->ownLessons().front().steps.size(), std::size_t(1));
        QVERIFY(!panel->findChild<QPushButton*>("lessonDelete")->isEnabled()); // the last step stays
        panel->revealAnswer();
        scene.segments[static_cast<std::size_t>(stomach)].visibility = SegmentVisibility::Ghosted;
        panel->findChild<QPlainTextEdit*>("lessonStepTextEdit")->setPlainText("Ghosted stomach.");
        panel->replaceStep();
        QCOMPARE(panel->ownLessons().front().steps[0].text, std::string("Ghosted stomach."));

        // Kept in a session: saved with it and brought back by opening it.
        const QString session = QDir::temp().filePath("vesalius-gui-lesson-session.json");
        QVERIFY(m_window->saveSession(session));
        panel->setOwnLessons({});
        QVERIFY(!panel->currentLesson());
        QVERIFY(m_window->openSession(session));
        QCOMPARE(panel->ownLessons().size(), std::size_t(1));
        QCOMPARE(panel->ownLessons().front().steps[0].text, std::string("Ghosted stomach."));
        // A broken lesson file is refused with its reason; nothing changes.
        QFile broken(QDir::temp().filePath("vesalius-gui-lesson-broken.json"));
        QVERIFY(broken.open(QIODevice::WriteOnly));
        broken.write(R"({"format": "vesalius-lesson", "version": 1, "title": "T", "steps": [{"text": 5}]})");
        broken.close();
        QVERIFY(!panel->openLessonFile(broken.fileName(), &error));
        QVERIFY2(error.contains("\"steps[0].text\" must be a string"), qPrintable(error));
        QCOMPARE(panel->ownLessons().size(), std::size_t(1));
        QFile::remove(path);
        QFile::remove(session);
        QFile::remove(broken.fileName());
    }

private:
    int segment(const char* name) const
    {
        const std::vector<std::size_t> s = lessonSegments(m_window->dataset()->anatomy, m_window->scene(), name);
        return s.size() == 1 ? static_cast<int>(s.front()) : -1;
    }
    SegmentVisibility state(const char* name) const
    {
        return m_window->scene().segments[static_cast<std::size_t>(segment(name))].visibility;
    }
    // Waits until the camera animation is over and a frame of the final view is shown.
    void waitForStill()
    {
        QTRY_VERIFY_WITH_TIMEOUT(!m_window->canvas()->animating(), 10000);
        const auto frames = m_window->canvas()->frameCount();
        m_window->canvas()->update(); // a frame comes even when the last one already showed the view
        QTRY_VERIFY_WITH_TIMEOUT(m_window->canvas()->frameCount() > frames, 20000);
        QTRY_VERIFY_WITH_TIMEOUT(!m_window->canvas()->interacting(), 20000);
    }
    // A pixel of the canvas where the named structure is shown (from the last frame's ID map).
    QPoint pixelOf(const char* name) const
    {
        const int wanted = segment(name);
        SceneCanvas* canvas = m_window->canvas();
        for (int y = 4; y < canvas->height(); y += 4)
            for (int x = 4; x < canvas->width(); x += 4)
                if (canvas->segmentAt(QPointF(x, y)) == wanted && canvas->segmentAt(QPointF(x + 2, y)) == wanted &&
                    canvas->segmentAt(QPointF(x, y + 2)) == wanted)
                    return {x, y};
        qWarning("%s is not shown", name);
        return {-1, -1};
    }

    std::unique_ptr<MainWindow> m_window;
};

int main(int argc, char** argv)
{
    return ves::test::runWindowTest<LessonsWindowGuiTest>(argc, argv, "ves_gui_lessons_tests");
}

#include "LessonsWindowGuiTest.moc"
