// Drives the quiz panel alone on the phantom's scene: a names round answered by mouse and by the
// number keys, a clicks round answered through the segmentClicked slot, the review, the signals the
// window relies on, and the empty state.
#include <clocale>
#include <set>

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QtTest>

#include "app/QuizPanel.hpp"
#include "core/phantom/Phantom.hpp"
#include "core/quiz/QuizProgress.hpp"

using namespace ves;

class QuizPanelGuiTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        std::setlocale(LC_NUMERIC, "C");
        m_phantom = std::make_unique<PhantomData>(generatePhantom(4.0));
        m_scene = Scene::forData(&m_phantom->labels, m_phantom->anatomy);
        m_panel = std::make_unique<QuizPanel>(m_scene, m_phantom->anatomy);
        m_panel->setSeed(7);
        m_panel->resize(360, 640);
        m_panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_panel.get()));
        m_panel->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(m_panel.get()));
        for (const char* name :
             {"quizQuestionCount", "quizMode", "quizWhere", "quizStart", "quizStop", "quizQuestion", "quizChoice0",
              "quizChoice3", "quizClickPrompt", "quizSkip", "quizNext", "quizFeedback", "quizScore", "quizReview"}) {
            QWidget* w = m_panel->findChild<QWidget*>(name);
            QVERIFY2(w, name);
            if (qobject_cast<QPushButton*>(w) || qobject_cast<QSpinBox*>(w) || qobject_cast<QComboBox*>(w))
                QVERIFY2(!w->toolTip().isEmpty(), name);
        }
        QVERIFY(!m_panel->active());
    }

    void namesRoundByMouseAndKeyboard()
    {
        QSignalSpy highlight(m_panel.get(), &QuizPanel::highlightSegment);
        QSignalSpy activeChanged(m_panel.get(), &QuizPanel::quizActiveChanged);
        QSignalSpy finished(m_panel.get(), &QuizPanel::quizFinished);
        setUp(3, QuizMode::Names);
        QTest::mouseClick(button("quizStart"), Qt::LeftButton);
        QVERIFY(m_panel->active());
        QCOMPARE(activeChanged.count(), 1);
        QCOMPARE(activeChanged.last().at(0).toBool(), true);
        QVERIFY(!button("quizStart")->isEnabled());
        QVERIFY(!m_panel->findChild<QSpinBox*>("quizQuestionCount")->isEnabled());

        // 1: the right choice, by mouse.
        const QuizQuestion first = *m_panel->quiz()->current();
        QCOMPARE(first.kind, QuestionKind::NameTheHighlighted);
        QCOMPARE(first.choices.size(), std::size_t(4));
        QCOMPARE(highlight.last().at(0).toInt(), first.segment);
        QVERIFY(!label("quizClickPrompt")->isVisible());
        for (int i = 0; i < 4; ++i) {
            QPushButton* choice = button(QString("quizChoice%1").arg(i));
            QVERIFY(choice->isVisible());
            QVERIFY(choice->text().contains(QString::fromStdString(first.choices[static_cast<std::size_t>(i)])));
        }
        QTest::mouseClick(button(QString("quizChoice%1").arg(first.correctChoice)), Qt::LeftButton);
        QVERIFY(label("quizFeedback")->text().startsWith("Correct"));
        QCOMPARE(label("quizScore")->text(), QString("Score: 1 of 1 right"));
        QVERIFY(button("quizNext")->isVisible());
        QVERIFY(!button("quizChoice0")->isEnabled()); // no second answer to the same question
        m_panel->segmentClicked(first.segment);       // a click in the view does not answer either
        QCOMPARE(m_panel->quiz()->answeredCount(), 1);
        QTest::mouseClick(button("quizNext"), Qt::LeftButton);

        // 2: a wrong choice.
        const QuizQuestion second = *m_panel->quiz()->current();
        QCOMPARE(highlight.last().at(0).toInt(), second.segment);
        QCOMPARE(label("quizProgress")->text(), QString("Question 2 of 3"));
        const int wrong = (second.correctChoice + 1) % static_cast<int>(second.choices.size());
        QTest::mouseClick(button(QString("quizChoice%1").arg(wrong)), Qt::LeftButton);
        QVERIFY(label("quizFeedback")->text().startsWith("Not quite"));
        QVERIFY(label("quizFeedback")->text().contains(QString::fromStdString(second.caption)));
        // The answer comes with the right structure's description, to learn from the mistake.
        const AnatomyLabel* described =
            m_phantom->anatomy.findLabel(m_scene.segments[static_cast<std::size_t>(second.segment)].labelValue);
        QVERIFY(described && !localized(described->info, "").empty());
        QVERIFY2(label("quizFeedback")->text().contains(QString::fromStdString(localized(described->info, ""))),
                 qPrintable(label("quizFeedback")->text()));
        QCOMPARE(label("quizScore")->text(), QString("Score: 1 of 2 right"));
        // Next from the keyboard; a button's shortcut clicks it after a short animation.
        QTest::keyClick(m_panel.get(), Qt::Key_Return);

        // 3: the right choice by its number key.
        QTRY_COMPARE(label("quizProgress")->text(), QString("Question 3 of 3"));
        const QuizQuestion third = *m_panel->quiz()->current();
        QCOMPARE(QApplication::focusWidget(), button("quizChoice0"));
        QTest::keyClick(m_panel.get(), static_cast<Qt::Key>(Qt::Key_1 + third.correctChoice));
        QTRY_VERIFY(m_panel->quiz()->finished());
        QCOMPARE(m_panel->quiz()->correctCount(), 2);

        QCOMPARE(finished.count(), 1);
        QCOMPARE(activeChanged.count(), 2);
        QCOMPARE(activeChanged.last().at(0).toBool(), false);
        QCOMPARE(highlight.last().at(0).toInt(), -1);
        QVERIFY(!m_panel->active());
        QCOMPARE(label("quizScore")->text(), QString("Final score: 2 of 3 right (67%)"));
        QListWidget* review = m_panel->findChild<QListWidget*>("quizReview");
        QVERIFY(review->isVisible());
        QCOMPARE(review->count(), 1);
        const QString entry = review->item(0)->text();
        QVERIFY2(entry.startsWith("2."), qPrintable(entry));
        QVERIFY2(entry.contains(QString::fromStdString(second.caption)), qPrintable(entry));
        QVERIFY2(entry.contains(QString::fromStdString(second.choices[static_cast<std::size_t>(wrong)])),
                 qPrintable(entry));
        // Selecting a mistake shows the right structure.
        review->setCurrentRow(0);
        QCOMPARE(highlight.last().at(0).toInt(), second.segment);
        QVERIFY(button("quizStart")->isEnabled());
    }

    void clicksRoundThroughTheSlot()
    {
        QSignalSpy highlight(m_panel.get(), &QuizPanel::highlightSegment);
        QSignalSpy finished(m_panel.get(), &QuizPanel::quizFinished);
        m_panel->setLanguage("la");
        setUp(2, QuizMode::Clicks);
        QTest::mouseClick(button("quizStart"), Qt::LeftButton);
        const QuizQuestion first = *m_panel->quiz()->current();
        QCOMPARE(first.kind, QuestionKind::FindTheNamed);
        QCOMPARE(highlight.last().at(0).toInt(), -1); // nothing highlighted: the name is the question
        QVERIFY(label("quizClickPrompt")->isVisible());
        QVERIFY(!button("quizChoice0")->isVisible());
        const AnatomyLabel* asked =
            m_phantom->anatomy.findLabel(m_scene.segments[static_cast<std::size_t>(first.segment)].labelValue);
        QVERIFY(asked);
        QVERIFY(label("quizQuestion")->text().contains(QString::fromStdString(localized(asked->caption, "la"))));
        m_panel->segmentClicked(first.segment);
        QVERIFY(label("quizFeedback")->text().startsWith("Correct"));
        QCOMPARE(label("quizScore")->text(), QString("Score: 1 of 1 right"));
        m_panel->segmentClicked(first.segment); // while the feedback shows: ignored
        QCOMPARE(m_panel->quiz()->answeredCount(), 1);
        QTest::mouseClick(button("quizNext"), Qt::LeftButton);

        const QuizQuestion second = *m_panel->quiz()->current();
        m_panel->segmentClicked(-1); // background
        QVERIFY(m_panel->quiz()->finished());
        QCOMPARE(finished.count(), 1);
        QListWidget* review = m_panel->findChild<QListWidget*>("quizReview");
        QCOMPARE(review->count(), 1);
        QVERIFY2(review->item(0)->text().contains("nothing"), qPrintable(review->item(0)->text()));
        QCOMPARE(review->item(0)->data(Qt::UserRole).toInt(), second.segment);
        QCOMPARE(label("quizScore")->text(), QString("Final score: 1 of 2 right (50%)"));
        m_panel->setLanguage("");
    }

    void onlyWhatTheViewShowsIsAsked()
    {
        // One structure on screen: no second name to choose from, so a names quiz asks for clicks.
        const int only = m_scene.segmentOfLabel(m_phantom->anatomy.root.groups.front().labels.front().id);
        QVERIFY(only > 0);
        m_panel->setVisiblePixelsProvider([only] { return std::map<int, int>{{0, 9000}, {only, 400}}; }, 50);
        setUp(3, QuizMode::Names);
        QTest::mouseClick(button("quizStart"), Qt::LeftButton);
        QVERIFY(m_panel->active());
        for (const QuizQuestion& q : m_panel->quiz()->questions()) {
            QCOMPARE(q.segment, only);
            QCOMPARE(q.kind, QuestionKind::FindTheNamed);
        }
        QVERIFY(label("quizClickPrompt")->isVisible());

        // Stopping early: inactive again, the review of what was answered, no quizFinished.
        QSignalSpy finished(m_panel.get(), &QuizPanel::quizFinished);
        QSignalSpy activeChanged(m_panel.get(), &QuizPanel::quizActiveChanged);
        QTest::mouseClick(button("quizSkip"), Qt::LeftButton);
        QTest::mouseClick(button("quizStop"), Qt::LeftButton);
        QVERIFY(!m_panel->active());
        QCOMPARE(finished.count(), 0);
        QCOMPARE(activeChanged.count(), 1);
        QCOMPARE(m_panel->findChild<QListWidget*>("quizReview")->count(), 1);
        QVERIFY(m_panel->findChild<QListWidget*>("quizReview")->item(0)->text().contains("no answer"));
        m_panel->setVisiblePixelsProvider({});
    }

    void aQuestionSetAndEarlierMistakesChooseTheQuestions()
    {
        const QString path = QDir::temp().filePath("vesalius-gui-question-set.json");
        {
            QFile file(path);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(R"({"format": "vesalius-question-set", "version": 1, "title": "Upper abdomen",
                "structures": ["Liver", "Stomach", "Spleen", "Urinary system", "Heart of gold"],
                "ask": "clicks", "where": "3d", "questions": 6})");
        }
        QString error;
        QVERIFY2(m_panel->openQuestionSet(path, &error), qPrintable(error));
        QCOMPARE(label("quizSetLabel")->text(), QString("Upper abdomen"));
        QCOMPARE(m_panel->findChild<QSpinBox*>("quizQuestionCount")->value(), 6);
        QCOMPARE(m_panel->findChild<QComboBox*>("quizMode")->currentData().toInt(), int(QuizMode::Clicks));
        QVERIFY(button("quizClearSet")->isEnabled());
        std::set<int> inSet;
        for (const char* name : {"Liver", "Stomach", "Spleen", "Urinary system"})
            for (const std::size_t s : segmentsMatching(m_phantom->anatomy, m_scene, name))
                inSet.insert(static_cast<int>(s));

        QSignalSpy progressChanged(m_panel.get(), &QuizPanel::learningProgressChanged);
        m_panel->setLearningProgress({});
        QTest::mouseClick(button("quizStart"), Qt::LeftButton);
        QVERIFY(m_panel->active());
        QCOMPARE(m_panel->quiz()->questionCount(), 6);
        for (const QuizQuestion& q : m_panel->quiz()->questions())
            QVERIFY2(inSet.count(q.segment), q.caption.c_str());
        QVERIFY(label("quizFeedback")->text().contains("Not in this data set, so not asked: Heart of gold"));
        // A mistake on the first question is remembered, under the structure's name.
        const QuizQuestion missed = *m_panel->quiz()->current();
        m_panel->segmentClicked(-1);
        QTest::mouseClick(button("quizStop"), Qt::LeftButton);
        QVERIFY(progressChanged.count() >= 2); // the quiz began, an answer was given
        const std::string key = progressKey(m_scene, m_phantom->anatomy, missed.segment);
        QVERIFY(m_panel->learningProgress().find(key));
        QCOMPARE(m_panel->learningProgress().find(key)->box, 1);
        QVERIFY(label("quizLearning")->text().contains("1 is due for review"));

        // The next quizzes ask it first, whatever the seed.
        for (const std::uint32_t seed : {7u, 8u, 9u}) {
            m_panel->setSeed(seed);
            QTest::mouseClick(button("quizStart"), Qt::LeftButton);
            QCOMPARE(m_panel->quiz()->questions().front().segment, missed.segment);
            QTest::mouseClick(button("quizStop"), Qt::LeftButton);
        }
        m_panel->setSeed(7);
        // Forgetting the progress and clearing the set return to the start.
        QTest::mouseClick(button("quizForget"), Qt::LeftButton);
        QVERIFY(m_panel->learningProgress().empty());
        QTest::mouseClick(button("quizClearSet"), Qt::LeftButton);
        QVERIFY(!m_panel->questionSet());
        QCOMPARE(label("quizSetLabel")->text(), QString("All structures in view"));
        // A broken file is refused with its reason; the set stays as it was.
        {
            QFile file(path);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(R"({"format": "vesalius-question-set", "version": 1, "title": "T", "structures": []})");
        }
        QVERIFY(!m_panel->openQuestionSet(path, &error));
        QVERIFY2(error.contains("\"structures\" must be a non-empty list"), qPrintable(error));
        QVERIFY(!m_panel->questionSet());
        QFile::remove(path);
    }

    void nothingToAskAboutDoesNotStart()
    {
        const Scene saved = m_scene;
        for (std::size_t s = 1; s < m_scene.segments.size(); ++s)
            m_scene.segments[s].visibility = SegmentVisibility::Hidden;
        QSignalSpy activeChanged(m_panel.get(), &QuizPanel::quizActiveChanged);
        QTest::mouseClick(button("quizStart"), Qt::LeftButton);
        QVERIFY(!m_panel->active());
        QCOMPARE(activeChanged.count(), 0);
        QVERIFY(m_panel->quiz()->empty());
        QVERIFY(label("quizQuestion")->text().contains("no labelled structure"));
        QVERIFY(button("quizStart")->isEnabled());
        QVERIFY(!button("quizChoice0")->isVisible());
        QVERIFY(!label("quizClickPrompt")->isVisible());
        m_scene = saved;
    }

    void cleanupTestCase() { m_panel.reset(); }

private:
    void setUp(int questions, QuizMode mode)
    {
        m_panel->findChild<QSpinBox*>("quizQuestionCount")->setValue(questions);
        auto* combo = m_panel->findChild<QComboBox*>("quizMode");
        combo->setCurrentIndex(combo->findData(static_cast<int>(mode)));
    }
    QPushButton* button(const QString& name) const { return m_panel->findChild<QPushButton*>(name); }
    QLabel* label(const QString& name) const { return m_panel->findChild<QLabel*>(name); }

    std::unique_ptr<PhantomData> m_phantom;
    Scene m_scene;
    std::unique_ptr<QuizPanel> m_panel;
};

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QuizPanelGuiTest test;
    return QTest::qExec(&test, argc, argv);
}
#include "QuizPanelGuiTest.moc"
