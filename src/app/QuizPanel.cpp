#include "app/QuizPanel.hpp"

#include <algorithm>
#include <climits>
#include <iterator>
#include <random>

#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QKeySequence>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSizePolicy>
#include <QSpinBox>
#include <QVBoxLayout>

namespace ves {
namespace {

QString qs(const std::string& text)
{
    return QString::fromStdString(text); // captions are UTF-8
}

// Button texts treat '&' as a mnemonic marker; captions must show it as it is.
QString buttonText(const QString& text)
{
    QString escaped = text;
    return escaped.replace('&', "&&");
}

QLabel* plainLabel(const QString& objectName)
{
    auto* label = new QLabel;
    label->setObjectName(objectName);
    label->setTextFormat(Qt::PlainText); // captions come from data files, never rich text
    label->setWordWrap(true);
    return label;
}

} // namespace

QuizPanel::QuizPanel(const Scene& scene, const Anatomy& anatomy, std::string language, QWidget* parent)
    : QWidget(parent), m_scene(scene), m_anatomy(&anatomy), m_language(std::move(language))
{
    setObjectName("quizPanel");

    m_count = new QSpinBox;
    m_count->setObjectName("quizQuestionCount");
    m_count->setRange(1, 50);
    m_count->setValue(10);
    m_count->setToolTip(tr("How many questions the quiz asks. With fewer structures in view, they come up again "
                           "once every one was asked."));
    m_mode = new QComboBox;
    m_mode->setObjectName("quizMode");
    m_mode->addItem(tr("Names"), static_cast<int>(QuizMode::Names));
    m_mode->addItem(tr("Clicks"), static_cast<int>(QuizMode::Clicks));
    m_mode->addItem(tr("Mixed"), static_cast<int>(QuizMode::Mixed));
    m_mode->setCurrentIndex(2);
    m_mode->setToolTip(tr("Names: a structure is highlighted, pick its name. Clicks: a structure is named, click "
                          "it in the view. Mixed: both."));
    m_where = new QComboBox;
    m_where->setObjectName("quizWhere");
    m_where->addItem(tr("3D view"), static_cast<int>(Where::View3d));
    m_where->addItem(tr("Slices"), static_cast<int>(Where::Slices));
    m_where->addItem(tr("3D view and slices"), static_cast<int>(Where::Both));
    m_where->setCurrentIndex(2);
    m_where->setToolTip(tr("Where the questions are asked: in the 3D view, on CT slices through the structure "
                           "(the slice is shown large), or half of each."));
    m_setLabel = plainLabel("quizSetLabel");
    m_setLabel->setText(tr("All structures in view"));
    m_openSet = new QPushButton(tr("&Open..."));
    m_openSet->setObjectName("quizOpenSet");
    m_openSet->setToolTip(tr("Open a question set a teacher wrote: the structures to ask about, and how"));
    m_clearSet = new QPushButton(tr("C&lear"));
    m_clearSet->setObjectName("quizClearSet");
    m_clearSet->setToolTip(tr("Ask about every structure in view again"));
    m_clearSet->setEnabled(false);
    auto* setRow = new QHBoxLayout;
    setRow->addWidget(m_setLabel, 1);
    setRow->addWidget(m_openSet);
    setRow->addWidget(m_clearSet);
    connect(m_openSet, &QPushButton::clicked, this, [this] {
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Open question set"), {}, tr("Question sets (*.json)"));
        QString error;
        if (!path.isEmpty() && !openQuestionSet(path, &error))
            m_question->setText(error);
    });
    connect(m_clearSet, &QPushButton::clicked, this, [this] { setQuestionSet(std::nullopt); });
    auto* form = new QFormLayout;
    form->addRow(tr("Question set:"), setRow); // (a row of widgets has no buddy for a mnemonic)
    form->addRow(tr("&Questions:"), m_count);
    form->addRow(tr("&Ask for:"), m_mode);
    form->addRow(tr("&Where:"), m_where);

    m_start = new QPushButton(tr("&Start quiz"));
    m_start->setObjectName("quizStart");
    m_start->setToolTip(tr("Start a quiz on the structures visible in the view. Labels are hidden while it runs."));
    m_stop = new QPushButton(tr("S&top"));
    m_stop->setObjectName("quizStop");
    m_stop->setToolTip(tr("End the quiz now and review the answers given so far."));
    auto* startStop = new QHBoxLayout;
    startStop->addWidget(m_start);
    startStop->addWidget(m_stop);

    m_progress = plainLabel("quizProgress");
    m_question = plainLabel("quizQuestion");
    QFont bold = m_question->font();
    bold.setBold(true);
    m_question->setFont(bold);

    auto* choices = new QVBoxLayout;
    for (int i = 0; i < kChoiceButtons; ++i) {
        auto* button = new QPushButton;
        button->setObjectName(QString("quizChoice%1").arg(i));
        button->setToolTip(tr("Answer with this name (key %1).").arg(i + 1));
        connect(button, &QPushButton::clicked, this, [this, i] { answerChoice(i); });
        choices->addWidget(button);
        m_choices.push_back(button);
    }
    m_clickPrompt = plainLabel("quizClickPrompt");
    m_clickPrompt->setText(tr("Click the structure in the view."));

    m_skip = new QPushButton(tr("I don't &know"));
    m_skip->setObjectName("quizSkip");
    m_skip->setToolTip(tr("Give up on this question and see the answer (counts as a mistake)."));
    m_next = new QPushButton(tr("Next question"));
    m_next->setObjectName("quizNext");
    m_next->setToolTip(tr("Go on to the next question (Enter)."));
    auto* skipNext = new QHBoxLayout;
    skipNext->addWidget(m_skip);
    skipNext->addWidget(m_next);

    m_feedback = plainLabel("quizFeedback");
    // The answer's description wraps in the width the dock has, never widening the dock (and so
    // narrowing the view) to fit it on fewer lines.
    m_feedback->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    m_score = plainLabel("quizScore");
    m_learningLabel = plainLabel("quizLearning");
    m_forget = new QPushButton(tr("&Forget my progress"));
    m_forget->setObjectName("quizForget");
    m_forget->setToolTip(tr("Start afresh: forget which structures you knew and which you missed"));
    connect(m_forget, &QPushButton::clicked, this, [this] { setLearningProgress({}); });
    m_reviewTitle = plainLabel("quizReviewTitle");
    m_review = new QListWidget;
    m_review->setObjectName("quizReview");
    m_review->setToolTip(tr("Your mistakes. Select one to highlight the right structure in the view."));

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(startStop);
    layout->addWidget(m_learningLabel);
    layout->addWidget(m_forget, 0, Qt::AlignLeft);
    layout->addWidget(m_progress);
    layout->addWidget(m_question);
    layout->addLayout(choices);
    layout->addWidget(m_clickPrompt);
    layout->addLayout(skipNext);
    layout->addWidget(m_feedback);
    layout->addWidget(m_score);
    layout->addWidget(m_reviewTitle);
    layout->addWidget(m_review, 1);
    layout->addStretch(0);

    // Keyboard order follows the reading order of a question.
    QWidget* order[] = {m_count,      m_mode,       m_where,      m_start, m_stop, m_choices[0],
                        m_choices[1], m_choices[2], m_choices[3], m_skip,  m_next, m_review};
    for (std::size_t i = 1; i < std::size(order); ++i)
        setTabOrder(order[i - 1], order[i]);

    connect(m_start, &QPushButton::clicked, this, &QuizPanel::start);
    connect(m_stop, &QPushButton::clicked, this, &QuizPanel::stop);
    connect(m_skip, &QPushButton::clicked, this, &QuizPanel::skip);
    connect(m_next, &QPushButton::clicked, this, &QuizPanel::next);
    connect(m_review, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
        if (item && !active()) {
            // A mistake made on a slice is shown on that slice again.
            const int question = item->data(Qt::UserRole + 1).toInt();
            if (m_quiz && question >= 0 && question < m_quiz->questionCount())
                showPlaceOf(m_quiz->questions()[static_cast<std::size_t>(question)]);
            emit highlightSegment(item->data(Qt::UserRole).toInt());
            emit reviewSelected(item->data(Qt::UserRole).toInt());
        }
    });

    m_question->setText(tr("Test yourself on the structures in the view."));
    showLearning();
    setState(State::Idle);
}

void QuizPanel::setLearningProgress(QuizProgress progress)
{
    m_learning = std::move(progress);
    showLearning();
    emit learningProgressChanged();
}

void QuizPanel::showLearning()
{
    if (m_learning.empty()) {
        m_learningLabel->setText(tr("Structures you miss come back sooner, in this quiz and the next ones."));
        m_forget->setVisible(false);
        return;
    }
    const int practised = static_cast<int>(m_learning.structures().size()), due = m_learning.dueCount();
    const QString first =
        practised == 1 ? tr("You have practised 1 structure") : tr("You have practised %1 structures").arg(practised);
    const QString second = due == 0   ? tr("none is due for review.")
                           : due == 1 ? tr("1 is due for review and asked first.")
                                      : tr("%1 are due for review and asked first.").arg(due);
    m_learningLabel->setText(first + "; " + second);
    m_forget->setVisible(true);
}

void QuizPanel::setQuestionSet(std::optional<QuestionSet> set)
{
    stop();
    m_set = std::move(set);
    m_clearSet->setEnabled(m_set.has_value());
    if (!m_set) {
        m_setLabel->setText(tr("All structures in view"));
        m_setLabel->setToolTip({});
        return;
    }
    m_setLabel->setText(qs(m_set->title));
    QStringList names;
    for (const std::string& n : m_set->structures)
        names << qs(n);
    m_setLabel->setToolTip(names.join(", "));
    if (m_set->mode)
        m_mode->setCurrentIndex(m_mode->findData(static_cast<int>(*m_set->mode)));
    if (m_set->where)
        m_where->setCurrentIndex(m_where->findData(static_cast<int>(*m_set->where)));
    if (m_set->questionCount)
        m_count->setValue(std::min(*m_set->questionCount, m_count->maximum()));
}

bool QuizPanel::openQuestionSet(const QString& path, QString* error)
{
    try {
        Diagnostics diagnostics;
        QuestionSet set = loadQuestionSetFile(path.toStdString(), diagnostics);
        setQuestionSet(std::move(set));
        if (!diagnostics.warnings.empty())
            m_question->setText(qs(diagnostics.warnings.front()));
        return true;
    } catch (const std::exception& e) {
        if (error)
            *error = tr("Could not open the question set: %1").arg(qs(e.what()));
        return false;
    }
}

QuizPanel::~QuizPanel() = default;

void QuizPanel::setAnatomy(const Anatomy& anatomy)
{
    stop();
    m_anatomy = &anatomy;
}

void QuizPanel::setLanguage(const std::string& language)
{
    m_language = language;
}

void QuizPanel::setVisiblePixelsProvider(VisiblePixelsProvider provider, int minPixels)
{
    m_visiblePixels = std::move(provider);
    m_minPixels = minPixels;
}

void QuizPanel::start()
{
    if (active())
        stop();
    QuizOptions options;
    options.mode = static_cast<QuizMode>(m_mode->currentData().toInt());
    options.questionCount = m_count->value();
    options.choiceCount = kChoiceButtons;
    options.language = m_language;
    options.seed = m_seed ? *m_seed : std::random_device{}();
    options.repeatMistakesAfter = kRepeatMistakesAfter;
    const auto where = static_cast<Where>(m_where->currentData().toInt());
    options.urgency = quizUrgency(m_learning, m_scene, *m_anatomy);
    std::vector<std::string> missing;
    if (m_set) {
        options.onlySegments = questionSetSegments(*m_set, *m_anatomy, m_scene, missing);
        if (options.onlySegments->empty()) {
            m_question->setText(tr("None of the structures of \"%1\" is in this data set.").arg(qs(m_set->title)));
            setState(State::Idle);
            return;
        }
    }
    if (m_visiblePixels) {
        std::map<int, int> pixels = m_visiblePixels();
        if (!pixels.empty())
            options.visiblePixels = std::move(pixels);
        options.minVisiblePixels = m_minPixels;
    }
    if (where != Where::View3d && m_sections) {
        // Sections of every structure shown; for questions on slices only, the structures with a
        // large section are the candidates, whether the 3D view shows them or not.
        QuizOptions shown = options;
        shown.visiblePixels.reset();
        options.sections = m_sections(quizCandidates(m_scene, *m_anatomy, shown));
        if (options.sections) {
            options.sliceShare = where == Where::Slices ? 1.0 : 0.5;
            if (where == Where::Slices) {
                std::map<int, int> largest;
                for (const auto& [segment, sections] : *options.sections)
                    for (const SliceSection& section : sections)
                        largest[segment] = std::max(largest[segment],
                                                    static_cast<int>(std::min<std::size_t>(section.voxels, INT_MAX)));
                options.visiblePixels = std::move(largest);
                options.minVisiblePixels = static_cast<int>(options.minSectionVoxels);
            }
        }
    }
    m_quiz = std::make_unique<Quiz>(m_scene, *m_anatomy, options);
    m_review->clear();
    m_feedback->clear();
    m_score->clear();
    m_progress->clear();
    if (m_quiz->empty()) {
        m_question->setText(
            where == Where::Slices
                ? tr("There is no labelled structure large enough on a slice to ask about. Show some structures "
                     "and start again.")
                : tr("There is no labelled structure in the view to ask about. Show some structures and start "
                     "again."));
        setState(State::Idle);
        return;
    }
    m_learning.beginQuiz();
    emit learningProgressChanged();
    emit quizActiveChanged(true); // labels off before anything is highlighted
    showQuestion();
    if (!missing.empty()) {
        QStringList names;
        for (const std::string& n : missing)
            names << qs(n);
        m_feedback->setText(tr("Not in this data set, so not asked: %1.").arg(names.join(", ")));
    }
}

void QuizPanel::stop()
{
    if (active())
        finish(false);
}

void QuizPanel::segmentClicked(int segment)
{
    if (m_state != State::Asking || !m_quiz || !m_quiz->current() ||
        m_quiz->current()->kind != QuestionKind::FindTheNamed)
        return;
    showAnswer(m_quiz->answerSegment(segment));
}

void QuizPanel::answerChoice(int choice)
{
    const QuizQuestion* q = m_quiz && m_state == State::Asking ? m_quiz->current() : nullptr;
    if (!q || q->kind != QuestionKind::NameTheHighlighted || choice >= static_cast<int>(q->choices.size()))
        return;
    showAnswer(m_quiz->answerChoice(choice));
}

void QuizPanel::skip()
{
    if (m_state != State::Asking || !m_quiz)
        return;
    showAnswer(m_quiz->skip());
}

void QuizPanel::showQuestion()
{
    const QuizQuestion* q = m_quiz->current();
    m_progress->setText(tr("Question %1 of %2").arg(m_quiz->currentIndex() + 1).arg(m_quiz->questionCount()));
    m_feedback->clear();
    showPlaceOf(*q);
    const QString slice = !q->slice                                            ? QString()
                          : q->slice->orientation == SliceOrientation::Axial   ? tr("axial")
                          : q->slice->orientation == SliceOrientation::Coronal ? tr("coronal")
                                                                               : tr("sagittal");
    if (q->kind == QuestionKind::NameTheHighlighted) {
        m_question->setText(q->slice ? tr("What is the structure outlined in this %1 slice?").arg(slice)
                                     : tr("What is the highlighted structure?"));
        for (int i = 0; i < kChoiceButtons; ++i) {
            QPushButton* button = m_choices[static_cast<std::size_t>(i)];
            if (i < static_cast<int>(q->choices.size())) {
                button->setText(
                    QString("%1. %2").arg(i + 1).arg(buttonText(qs(q->choices[static_cast<std::size_t>(i)]))));
                button->setShortcut(QKeySequence(Qt::Key_1 + i)); // after setText, which resets it
            }
        }
        emit highlightSegment(q->segment);
    } else {
        m_question->setText(q->slice ? tr("Find in this %1 slice: %2").arg(slice, qs(q->caption))
                                     : tr("Find: %1").arg(qs(q->caption)));
        emit highlightSegment(-1);
    }
    setState(State::Asking);
    if (q->kind == QuestionKind::NameTheHighlighted)
        m_choices.front()->setFocus(Qt::OtherFocusReason);
}

void QuizPanel::showPlaceOf(const QuizQuestion& q)
{
    if (q.slice)
        emit questionOnSlice(*q.slice);
    else
        emit questionIn3d();
}

std::string QuizPanel::describedInfo(int segment) const
{
    if (segment <= 0 || static_cast<std::size_t>(segment) >= m_scene.segments.size())
        return {};
    const AnatomyLabel* label = m_anatomy->findLabel(m_scene.segments[static_cast<std::size_t>(segment)].labelValue);
    return label ? localized(label->info, m_language) : std::string();
}

void QuizPanel::showAnswer(bool correct)
{
    const QuizAnswer& a = *m_quiz->lastAnswer();
    const QuizQuestion& q = m_quiz->questions()[static_cast<std::size_t>(a.question)];
    m_learning.record(progressKey(m_scene, *m_anatomy, q.segment), correct);
    showLearning();
    emit learningProgressChanged();
    const QString right = qs(q.caption);
    QString text;
    if (correct)
        text = tr("Correct: %1.").arg(right);
    else if (a.skipped)
        text = tr("The answer: %1.").arg(right);
    else if (q.kind == QuestionKind::NameTheHighlighted)
        text = tr("Not quite: this is %1, not %2.").arg(right, qs(a.givenCaption));
    else if (a.nothing())
        text = tr("Not quite: the click hit no structure. %1 is highlighted now.").arg(right);
    else
        text = tr("Not quite: you clicked %1. %2 is highlighted now.").arg(qs(a.givenCaption), right);
    // What the right structure is: its description, to learn from every answer.
    const std::string info = describedInfo(q.segment);
    if (!info.empty())
        text += "\n\n" + qs(info);
    m_feedback->setText(text);
    // A click question shows where the structure was; a names question keeps its highlight.
    if (q.kind == QuestionKind::FindTheNamed)
        emit highlightSegment(q.segment);
    updateScore();
    if (m_quiz->finished()) {
        finish(true);
        return;
    }
    setState(State::Answered);
    m_next->setFocus(Qt::OtherFocusReason);
}

void QuizPanel::next()
{
    if (m_state != State::Answered)
        return;
    showQuestion();
}

void QuizPanel::finish(bool completed)
{
    setState(State::Finished);
    m_progress->setText(completed ? tr("Quiz finished.") : tr("Quiz stopped."));
    m_question->setText(tr("Start again for a new set of questions."));
    updateScore();
    fillReview();
    emit highlightSegment(-1);
    emit quizActiveChanged(false);
    m_start->setFocus(Qt::OtherFocusReason);
    if (completed)
        emit quizFinished();
}

void QuizPanel::updateScore()
{
    const int right = m_quiz->correctCount(), answered = m_quiz->answeredCount();
    if (m_state == State::Finished)
        m_score->setText(
            tr("Final score: %1 of %2 right (%3%)").arg(right).arg(answered).arg(qRound(100.0 * m_quiz->score())));
    else
        m_score->setText(tr("Score: %1 of %2 right").arg(right).arg(answered));
}

void QuizPanel::fillReview()
{
    m_review->clear();
    const std::vector<QuizMistake> mistakes = m_quiz->mistakes();
    if (m_quiz->answeredCount() == 0)
        m_reviewTitle->setText(tr("No question was answered."));
    else if (mistakes.empty())
        m_reviewTitle->setText(tr("No mistakes: well done."));
    else
        m_reviewTitle->setText(tr("Mistakes to review:"));
    for (const QuizMistake& m : mistakes) {
        const QString right = qs(m.correctCaption);
        QString given;
        if (m.skipped)
            given = tr("no answer");
        else if (m.kind == QuestionKind::FindTheNamed && m.givenSegment < 0)
            given = tr("nothing");
        else
            given = qs(m.givenCaption);
        const QString text = m.kind == QuestionKind::NameTheHighlighted
                                 ? tr("%1. Highlighted: %2. Your answer: %3.").arg(m.question + 1).arg(right, given)
                                 : tr("%1. Find: %2. You clicked: %3.").arg(m.question + 1).arg(right, given);
        auto* item = new QListWidgetItem(text, m_review);
        item->setData(Qt::UserRole, m.correctSegment);
        item->setData(Qt::UserRole + 1, m.question);
    }
}

void QuizPanel::setState(State state)
{
    m_state = state;
    const bool running = active();
    const QuizQuestion* q = running && m_quiz ? m_quiz->current() : nullptr;
    // While answered, the question shown is the one just answered (current() moved on).
    if (state == State::Answered && m_quiz && m_quiz->lastAnswer())
        q = &m_quiz->questions()[static_cast<std::size_t>(m_quiz->lastAnswer()->question)];
    const bool names = q && q->kind == QuestionKind::NameTheHighlighted;

    m_count->setEnabled(!running);
    m_mode->setEnabled(!running);
    m_where->setEnabled(!running);
    m_start->setEnabled(!running);
    m_stop->setEnabled(running);
    for (std::size_t i = 0; i < m_choices.size(); ++i) {
        m_choices[i]->setVisible(names && i < q->choices.size());
        m_choices[i]->setEnabled(state == State::Asking);
    }
    m_clickPrompt->setVisible(q && !names && state == State::Asking);
    m_skip->setVisible(state == State::Asking);
    m_next->setVisible(state == State::Answered);
    m_next->setShortcut(state == State::Answered ? QKeySequence(Qt::Key_Return) : QKeySequence());
    m_reviewTitle->setVisible(state == State::Finished);
    m_review->setVisible(state == State::Finished);
}

} // namespace ves
