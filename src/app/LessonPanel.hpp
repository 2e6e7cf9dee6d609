#pragma once
// The Lessons dock (issue 17, item 3): plays a lesson step by step beside the view, and lets a
// teacher write one from the views shown ("Record step"). The panel holds the lessons and where the
// student is; the window shows the steps. It connects:
//   stepChanged()               -> show currentStep() of currentLesson() in the view (camera animated).
//   linkActivated(name)         -> a structure name in the step's text was clicked: select it.
//   answerRevealed(name)        -> a question was answered right or given up: select its answer.
//   questionActiveChanged(on)   -> a question waits for a click: hide the names (labels) meanwhile.
//   canvas segmentClicked       -> segmentClicked(s) while questionWaiting().
// The built-in lessons are always offered; the student's own (opened from files or recorded) are
// saved with sessions (ownLessons / setOwnLessons).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <QWidget>

#include "core/lesson/Lesson.hpp"

class QComboBox;
class QCheckBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QTextBrowser;

namespace ves {

class LessonPanel : public QWidget {
    Q_OBJECT
public:
    // Whether a click on `segment` answers `question` (answersLessonQuestion on the window's data).
    using AnswerCheck = std::function<bool(const LessonQuestion& question, int segment)>;
    // The name shown for a clicked structure ("That is the Liver").
    using SegmentName = std::function<QString(int segment)>;
    // A step showing the current view, its texts empty (recordLessonStep on the window's scene).
    using StepRecorder = std::function<LessonStep()>;

    explicit LessonPanel(QWidget* parent = nullptr);

    void setAnswerCheck(AnswerCheck check) { m_check = std::move(check); }
    void setSegmentName(SegmentName name) { m_name = std::move(name); }
    void setStepRecorder(StepRecorder recorder) { m_recorder = std::move(recorder); }
    // Whether a data set is shown: without one nothing can be played or recorded.
    void setDataAvailable(bool available);

    // The lessons offered: the built-in ones, then the student's own.
    const std::vector<Lesson>& ownLessons() const { return m_own; }
    // Replaces the student's own lessons (a session opened); stops a lesson of the old list.
    void setOwnLessons(std::vector<Lesson> lessons);
    // Adds (or, with the same id, replaces) one of the student's lessons and shows its first step.
    void addOwnLesson(Lesson lesson);
    // Opens a lesson file (as "Open lesson..." does); false and `error` with the message on failure.
    bool openLessonFile(const QString& path, QString* error = nullptr);
    // Saves the current lesson (as "Save lesson as..." does); false and `error` on failure.
    bool saveLessonFile(const QString& path, QString* error = nullptr);

    // The lesson shown and its step (from 0), or nullptr when none is.
    const Lesson* currentLesson() const;
    int currentStep() const { return m_step; }
    // Shows step `step` of the lesson with `id` (built-in or own); false when there is none. With
    // `play` false only the panel shows it (stepChanged is not emitted): the view already shows it.
    bool showLesson(const std::string& id, int step = 0, bool play = true);
    // Ends the lesson shown (a new data set); the view stays as it is.
    void stop();
    bool questionWaiting() const { return m_waiting; }
    // As wide as the other docks: the view keeps most of the window.
    QSize sizeHint() const override;

    // Teacher's tools, as the "Write a lesson" buttons do: the current view as a new step after the
    // current one (into the student's own lesson, a new one when a built-in lesson is shown), the
    // current step replaced by the view, the current step deleted. The writing fields (found by
    // object name: lessonTitleEdit, lessonStepTitleEdit, lessonStepTextEdit, lessonAskEdit,
    // lessonAnswerEdit) give the texts.
    void recordStep();
    void replaceStep();
    void deleteStep();

public slots:
    void next();
    void back();
    // A click in the view while a question waits; -1 is a click on nothing.
    void segmentClicked(int segment);
    void revealAnswer();

signals:
    void stepChanged();
    void linkActivated(const QString& name);
    void answerRevealed(const QString& name);
    void questionActiveChanged(bool waiting);
    // The student's own lessons changed (a session saved now would hold them).
    void ownLessonsChanged();

private:
    std::vector<const Lesson*> offered() const; // built-in first, then own
    Lesson* ownLesson(const std::string& id);
    void rebuildChooser(const std::string& selectId);
    void onChooserChanged(int index);
    void showStep(bool play = true); // the panel's texts for m_step, then (play) stepChanged()
    void setWaiting(bool waiting);
    void syncButtons();
    // The step the writing fields describe over `step` (its view): title, text and question.
    LessonStep withFields(LessonStep step) const;
    void fillFields(const LessonStep& step);
    // The student's lesson being written: the current one when it is theirs, else a new one.
    Lesson& lessonToWrite();

    std::vector<Lesson> m_own;
    std::string m_currentId; // "" = none
    int m_step = 0;
    bool m_waiting = false;
    bool m_dataAvailable = false;
    AnswerCheck m_check;
    SegmentName m_name;
    StepRecorder m_recorder;

    QComboBox* m_chooser = nullptr;
    QLabel* m_summary = nullptr;
    QLabel* m_stepTitle = nullptr;
    QLabel* m_progressText = nullptr;
    QProgressBar* m_progress = nullptr;
    QTextBrowser* m_text = nullptr;
    QLabel* m_question = nullptr;
    QLabel* m_feedback = nullptr;
    QPushButton* m_showAnswer = nullptr;
    QPushButton* m_back = nullptr;
    QPushButton* m_next = nullptr;
    QPushButton* m_open = nullptr;
    QPushButton* m_save = nullptr;
    QCheckBox* m_writeToggle = nullptr;
    QWidget* m_writeArea = nullptr;
    QLineEdit* m_lessonTitleEdit = nullptr;
    QLineEdit* m_stepTitleEdit = nullptr;
    QPlainTextEdit* m_stepTextEdit = nullptr;
    QLineEdit* m_askEdit = nullptr;
    QLineEdit* m_answerEdit = nullptr;
    QPushButton* m_record = nullptr;
    QPushButton* m_replace = nullptr;
    QPushButton* m_delete = nullptr;
};

} // namespace ves
