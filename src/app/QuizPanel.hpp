#pragma once
// The quiz panel (feature I9): runs a Quiz next to the view. The panel never touches the canvas;
// the window connects it:
//   highlightSegment(s)     -> highlight segment s in the view without revealing its name (no tree
//                              selection, no info text); -1 clears the highlight.
//   quizActiveChanged(on)   -> hide labels and hover captions while on, restore them when off.
//   questionOnSlice(slice)  -> emitted before a question asked on a slice (and before its
//                              highlight): show that slice large, through slice.pointMm.
//   questionIn3d()          -> emitted before a question asked in the 3D view.
//   canvas segmentClicked   -> segmentClicked(s), used while a click question waits for an answer.
//   reviewSelected(s)       -> after the quiz, a mistake chosen in the review: select segment s in
//                              the tree and show its description (the names may be shown again).
// A quiz is a snapshot of the scene and anatomy at start(); changing them later affects the next
// quiz only.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QMetaType>
#include <QWidget>

#include "core/quiz/QuestionSet.hpp"
#include "core/quiz/Quiz.hpp"
#include "core/quiz/QuizProgress.hpp"

class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace ves {

class QuizPanel : public QWidget {
    Q_OBJECT
public:
    // Pixels per segment of the current view (countVisiblePixels of the canvas's last ID map).
    using VisiblePixelsProvider = std::function<std::map<int, int>()>;
    // The largest sections of the given structures in the loaded data (largestSections), or
    // nullopt when there are no slices to ask on (no label map).
    using SectionsProvider =
        std::function<std::optional<std::map<int, std::array<SliceSection, 3>>>(const std::vector<int>& segments)>;
    // Where questions are asked (the "Where" box): the 3D view, slices, or both (half of each).
    using Where = QuizPlace;                 // the question sets' word for it (core/quiz/QuestionSet.hpp)
    static constexpr int kChoiceButtons = 4; // K, and the 1..4 keyboard shortcuts
    // A structure answered wrongly comes back this many questions later (QuizOptions).
    static constexpr int kRepeatMistakesAfter = 3;

    // Keeps references to scene and anatomy: they must outlive the panel, or be replaced through
    // setAnatomy before they die (the window's Scene is a member and stays the same object).
    QuizPanel(const Scene& scene, const Anatomy& anatomy, std::string language = {}, QWidget* parent = nullptr);
    ~QuizPanel() override;

    // A new data set: stops a running quiz.
    void setAnatomy(const Anatomy& anatomy);
    // Caption language of the next quiz ("" = default captions).
    void setLanguage(const std::string& language);
    // Asked at every start(); only segments with at least minPixels pixels are asked about. An empty
    // map means the view has no frame yet and filters nothing. Without a provider nothing is filtered.
    void setVisiblePixelsProvider(VisiblePixelsProvider provider, int minPixels = 50);
    // Without a provider (or when it gives nullopt) every question is asked in 3D. With "Slices",
    // the structures asked about are those with a large enough section, seen in 3D or not.
    void setSectionsProvider(SectionsProvider provider) { m_sections = std::move(provider); }
    // A fixed seed for every following quiz (tests); std::nullopt (the default) draws a fresh one each time.
    void setSeed(std::optional<std::uint32_t> seed) { m_seed = seed; }

    bool active() const { return m_state == State::Asking || m_state == State::Answered; }

    // Spaced repetition across quizzes: the structures missed before are asked first, and every
    // answer is recorded (learningProgressChanged: the window saves it in its settings).
    void setLearningProgress(QuizProgress progress);
    const QuizProgress& learningProgress() const { return m_learning; }
    // A teacher's question set: the next quizzes ask only about its structures, with its kind,
    // place and count set in the controls; nullopt returns to every structure in view.
    void setQuestionSet(std::optional<QuestionSet> set);
    const std::optional<QuestionSet>& questionSet() const { return m_set; }
    // Opens a question set file as "Open..." does; false and `error` with the message on failure.
    bool openQuestionSet(const QString& path, QString* error = nullptr);
    // The running or last quiz; nullptr before the first start.
    const Quiz* quiz() const { return m_quiz.get(); }

public slots:
    // Starts a quiz with the count and mode in the controls. Without a structure to ask about it
    // says so and stays inactive.
    void start();
    // Ends the quiz early and shows the review of the answers given so far.
    void stop();
    // A click in the view on segment s (-1: nothing); answers the current click question.
    void segmentClicked(int segment);

signals:
    void highlightSegment(int segment);
    void questionOnSlice(const ves::QuizSlice& slice);
    void questionIn3d();
    // A mistake was chosen in the review of a finished quiz; `segment` is the right structure.
    void reviewSelected(int segment);
    void quizActiveChanged(bool active);
    // Every question was answered; the review is shown.
    void quizFinished();
    void learningProgressChanged();

private:
    enum class State { Idle, Asking, Answered, Finished };

    void showQuestion();
    // Tells the window where question `q` is asked (questionOnSlice or questionIn3d).
    void showPlaceOf(const QuizQuestion& q);
    // The description of a structure in the quiz language ("" without one).
    std::string describedInfo(int segment) const;
    void showAnswer(bool correct);
    void next();
    void finish(bool completed);
    void setState(State state);
    void updateScore();
    void fillReview();
    void answerChoice(int choice);
    void skip();
    void showLearning(); // the progress line under the controls

    const Scene& m_scene;
    const Anatomy* m_anatomy;
    std::string m_language;
    VisiblePixelsProvider m_visiblePixels;
    SectionsProvider m_sections;
    int m_minPixels = 50;
    std::optional<std::uint32_t> m_seed;
    std::unique_ptr<Quiz> m_quiz;
    State m_state = State::Idle;

    QuizProgress m_learning;
    std::optional<QuestionSet> m_set;
    QLabel* m_setLabel = nullptr;
    QPushButton* m_openSet = nullptr;
    QPushButton* m_clearSet = nullptr;
    QLabel* m_learningLabel = nullptr;
    QPushButton* m_forget = nullptr;
    QSpinBox* m_count = nullptr;
    QComboBox* m_mode = nullptr;
    QComboBox* m_where = nullptr;
    QPushButton* m_start = nullptr;
    QPushButton* m_stop = nullptr;
    QLabel* m_progress = nullptr;
    QLabel* m_question = nullptr;
    std::vector<QPushButton*> m_choices;
    QLabel* m_clickPrompt = nullptr;
    QPushButton* m_skip = nullptr;
    QPushButton* m_next = nullptr;
    QLabel* m_feedback = nullptr;
    QLabel* m_score = nullptr;
    QLabel* m_reviewTitle = nullptr;
    QListWidget* m_review = nullptr;
};

} // namespace ves

Q_DECLARE_METATYPE(ves::QuizSlice)
