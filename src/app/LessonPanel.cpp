#include "app/LessonPanel.hpp"

#include <algorithm>

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSizePolicy>
#include <QTextBrowser>
#include <QUrl>
#include <QVBoxLayout>

#include "core/lesson/LessonPlayback.hpp"

namespace ves {
namespace {

QString qs(const std::string& text)
{
    return QString::fromStdString(text); // lesson files are UTF-8
}

QLabel* plainLabel(const QString& objectName)
{
    auto* label = new QLabel;
    label->setObjectName(objectName);
    label->setTextFormat(Qt::PlainText); // lesson texts come from files, never rich text
    label->setWordWrap(true);
    // Long texts wrap in the dock's width instead of widening the dock (and narrowing the view).
    label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    return label;
}

// A step's text as HTML: plain runs escaped, paragraphs at blank lines, links "link:N" to the
// N-th target of `targets`.
QString stepHtml(const std::string& text, QStringList& targets)
{
    targets.clear();
    QString html = "<p>";
    for (const LessonTextPart& part : parseLessonText(text)) {
        QString shown = qs(part.text).toHtmlEscaped();
        if (part.target.empty()) {
            shown.replace("\n\n", "</p><p>").replace('\n', "<br>");
            html += shown;
        } else {
            html += QString("<a href=\"link:%1\">%2</a>").arg(targets.size()).arg(shown);
            targets << qs(part.target);
        }
    }
    return html + "</p>";
}

} // namespace

LessonPanel::LessonPanel(QWidget* parent) : QWidget(parent)
{
    setObjectName("lessonPanel");
    m_chooser = new QComboBox;
    m_chooser->setObjectName("lessonChooser");
    // Long titles are elided rather than widening the dock (and narrowing the view).
    m_chooser->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_chooser->setMinimumContentsLength(14);
    m_chooser->setToolTip(tr("Choose a lesson: its steps guide you through the body, with the view set for each."));
    connect(m_chooser, &QComboBox::currentIndexChanged, this, &LessonPanel::onChooserChanged);
    m_open = new QPushButton(tr("&Open..."));
    m_open->setObjectName("lessonOpen");
    m_open->setToolTip(tr("Open a lesson file (.json) that a teacher wrote"));
    connect(m_open, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open lesson"), {}, tr("Lessons (*.json)"));
        QString error;
        if (!path.isEmpty() && !openLessonFile(path, &error))
            m_feedback->setText(error);
    });
    m_save = new QPushButton(tr("Save &as..."));
    m_save->setObjectName("lessonSave");
    m_save->setToolTip(tr("Save the lesson shown as a file, to share it or open it later"));
    connect(m_save, &QPushButton::clicked, this, [this] {
        QString path =
            QFileDialog::getSaveFileName(this, tr("Save lesson"), qs(m_currentId) + ".json", tr("Lessons (*.json)"));
        if (path.isEmpty())
            return;
        if (!path.endsWith(".json", Qt::CaseInsensitive))
            path += ".json";
        QString error;
        if (!saveLessonFile(path, &error))
            m_feedback->setText(error);
    });
    auto* chooseRow = new QHBoxLayout;
    chooseRow->addWidget(m_chooser, 1);
    chooseRow->addWidget(m_open);
    chooseRow->addWidget(m_save);

    m_summary = plainLabel("lessonSummary");
    QFont italic = m_summary->font();
    italic.setItalic(true);
    m_summary->setFont(italic);
    m_stepTitle = plainLabel("lessonStepTitle");
    QFont bold = m_stepTitle->font();
    bold.setBold(true);
    m_stepTitle->setFont(bold);
    m_progressText = plainLabel("lessonProgressText");
    m_progress = new QProgressBar;
    m_progress->setObjectName("lessonProgress");
    m_progress->setTextVisible(false);
    m_progress->setMaximumHeight(8);

    m_text = new QTextBrowser;
    m_text->setObjectName("lessonText");
    m_text->setOpenLinks(false); // a link selects its structure
    m_text->setMinimumHeight(120);
    m_text->setToolTip(tr("Click an underlined name to select that structure in the view and the tree."));
    connect(m_text, &QTextBrowser::anchorClicked, this, [this](const QUrl& url) {
        const QStringList targets = m_text->property("targets").toStringList();
        bool ok = false;
        const int i = url.path().toInt(&ok);
        if (url.scheme() == "link" && ok && i >= 0 && i < targets.size())
            emit linkActivated(targets[i]);
    });

    m_question = plainLabel("lessonQuestion");
    m_question->setFont(bold);
    m_feedback = plainLabel("lessonFeedback");
    m_showAnswer = new QPushButton(tr("Show &answer"));
    m_showAnswer->setObjectName("lessonShowAnswer");
    m_showAnswer->setToolTip(tr("Give up and see the answer selected in the view."));
    connect(m_showAnswer, &QPushButton::clicked, this, &LessonPanel::revealAnswer);

    m_back = new QPushButton(tr("< &Back"));
    m_back->setObjectName("lessonBack");
    m_back->setToolTip(tr("The step before (Alt+B)"));
    connect(m_back, &QPushButton::clicked, this, &LessonPanel::back);
    m_next = new QPushButton(tr("&Next >"));
    m_next->setObjectName("lessonNext");
    m_next->setToolTip(tr("The next step (Alt+N)"));
    connect(m_next, &QPushButton::clicked, this, &LessonPanel::next);
    auto* navRow = new QHBoxLayout;
    navRow->addWidget(m_back);
    navRow->addStretch(1);
    navRow->addWidget(m_next);

    // Writing lessons: folded away until a teacher opens it.
    m_writeToggle = new QCheckBox(tr("&Write a lesson"));
    m_writeToggle->setObjectName("lessonWriteToggle");
    m_writeToggle->setToolTip(tr("Make your own lesson: set up the view, write what the student should read, then "
                                 "Record step. Repeat for every step, then Save as..."));
    m_lessonTitleEdit = new QLineEdit;
    m_lessonTitleEdit->setObjectName("lessonTitleEdit");
    m_lessonTitleEdit->setPlaceholderText(tr("My lesson"));
    m_lessonTitleEdit->setToolTip(tr("The title of your lesson, as the list of lessons shows it"));
    m_stepTitleEdit = new QLineEdit;
    m_stepTitleEdit->setObjectName("lessonStepTitleEdit");
    m_stepTitleEdit->setToolTip(tr("The heading of the step"));
    m_stepTextEdit = new QPlainTextEdit;
    m_stepTextEdit->setObjectName("lessonStepTextEdit");
    m_stepTextEdit->setPlaceholderText(tr("What the student reads. Write [[Liver]] to link a structure."));
    m_stepTextEdit->setToolTip(tr("What the student reads beside the view. A name in double brackets, [[Liver]], "
                                  "becomes a link that selects it; [[Liver|the liver]] shows other words."));
    m_stepTextEdit->setMaximumHeight(110);
    m_askEdit = new QLineEdit;
    m_askEdit->setObjectName("lessonAskEdit");
    m_askEdit->setPlaceholderText(tr("optional, e.g. Click the organ that stores bile."));
    m_askEdit->setToolTip(tr("A question the student answers by clicking a structure in the view (optional)"));
    m_answerEdit = new QLineEdit;
    m_answerEdit->setObjectName("lessonAnswerEdit");
    m_answerEdit->setPlaceholderText(tr("structure name, e.g. Gallbladder"));
    m_answerEdit->setToolTip(tr("The structure (or body system) that answers the question"));
    auto* form = new QFormLayout;
    form->addRow(tr("&Lesson title:"), m_lessonTitleEdit);
    form->addRow(tr("Step &heading:"), m_stepTitleEdit);
    form->addRow(tr("Step &text:"), m_stepTextEdit);
    form->addRow(tr("&Question:"), m_askEdit);
    form->addRow(tr("A&nswer:"), m_answerEdit);
    m_record = new QPushButton(tr("&Record step"));
    m_record->setObjectName("lessonRecord");
    m_record->setToolTip(tr("Add the view as it is now (camera, shown and hidden structures, selection, lens, cuts, "
                            "slices) as a new step after this one, with the text above"));
    connect(m_record, &QPushButton::clicked, this, &LessonPanel::recordStep);
    m_replace = new QPushButton(tr("Re&place step"));
    m_replace->setObjectName("lessonReplace");
    m_replace->setToolTip(tr("Replace this step of your lesson with the view as it is now and the text above"));
    connect(m_replace, &QPushButton::clicked, this, &LessonPanel::replaceStep);
    m_delete = new QPushButton(tr("&Delete step"));
    m_delete->setObjectName("lessonDelete");
    m_delete->setToolTip(tr("Remove this step from your lesson"));
    connect(m_delete, &QPushButton::clicked, this, &LessonPanel::deleteStep);
    auto* writeButtons = new QHBoxLayout;
    writeButtons->addWidget(m_record);
    writeButtons->addWidget(m_replace);
    writeButtons->addWidget(m_delete);
    m_writeArea = new QWidget;
    m_writeArea->setObjectName("lessonWriteArea");
    auto* writeLayout = new QVBoxLayout(m_writeArea);
    writeLayout->setContentsMargins(0, 0, 0, 0);
    writeLayout->addLayout(form);
    writeLayout->addLayout(writeButtons);
    m_writeArea->setVisible(false);
    connect(m_writeToggle, &QCheckBox::toggled, m_writeArea, &QWidget::setVisible);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(chooseRow);
    layout->addWidget(m_summary);
    layout->addWidget(m_stepTitle);
    layout->addWidget(m_progressText);
    layout->addWidget(m_progress);
    layout->addWidget(m_text, 1);
    layout->addWidget(m_question);
    layout->addWidget(m_feedback);
    layout->addWidget(m_showAnswer);
    layout->addLayout(navRow);
    layout->addWidget(m_writeToggle);
    layout->addWidget(m_writeArea);
    rebuildChooser({});
}

QSize LessonPanel::sizeHint() const
{
    return {320, QWidget::sizeHint().height()};
}

void LessonPanel::setDataAvailable(bool available)
{
    m_dataAvailable = available;
    syncButtons();
}

std::vector<const Lesson*> LessonPanel::offered() const
{
    std::vector<const Lesson*> out;
    for (const Lesson& lesson : builtInLessons())
        out.push_back(&lesson);
    for (const Lesson& lesson : m_own)
        out.push_back(&lesson);
    return out;
}

Lesson* LessonPanel::ownLesson(const std::string& id)
{
    const auto it = std::find_if(m_own.begin(), m_own.end(), [&](const Lesson& l) { return l.id == id; });
    return it == m_own.end() ? nullptr : &*it;
}

const Lesson* LessonPanel::currentLesson() const
{
    if (m_currentId.empty())
        return nullptr;
    // The student's lessons first: one they saved under a built-in id replaces it for them.
    if (const Lesson* own = findLesson(m_own, m_currentId))
        return own;
    return findLesson(builtInLessons(), m_currentId);
}

void LessonPanel::rebuildChooser(const std::string& selectId)
{
    const QSignalBlocker block(m_chooser);
    m_chooser->clear();
    m_chooser->addItem(tr("Choose a lesson..."), QString());
    const std::size_t builtIn = builtInLessons().size();
    const std::vector<const Lesson*> lessons = offered();
    for (std::size_t i = 0; i < lessons.size(); ++i) {
        const QString title = qs(lessons[i]->title);
        m_chooser->addItem(i < builtIn ? title : tr("%1 (yours)").arg(title), qs(lessons[i]->id));
        m_chooser->setItemData(m_chooser->count() - 1, qs(lessons[i]->summary), Qt::ToolTipRole);
    }
    // The own lesson of an id wins (currentLesson): select its entry, the last with that id.
    int index = 0;
    for (int i = 1; i < m_chooser->count(); ++i)
        if (!selectId.empty() && m_chooser->itemData(i).toString() == qs(selectId))
            index = i;
    m_chooser->setCurrentIndex(index);
}

void LessonPanel::onChooserChanged(int index)
{
    const std::string id = m_chooser->itemData(index).toString().toStdString();
    if (id.empty()) {
        stop();
        return;
    }
    showLesson(id, 0);
}

bool LessonPanel::showLesson(const std::string& id, int step, bool play)
{
    const std::string previous = m_currentId;
    m_currentId = id;
    const Lesson* lesson = currentLesson();
    if (!lesson) {
        m_currentId = previous;
        return false;
    }
    m_step = std::clamp(step, 0, static_cast<int>(lesson->steps.size()) - 1);
    if (m_chooser->itemData(m_chooser->currentIndex()).toString() != qs(id))
        rebuildChooser(id);
    m_summary->setText(qs(lesson->summary));
    m_summary->setVisible(!lesson->summary.empty());
    if (!ownLesson(id))
        m_lessonTitleEdit->clear(); // recording starts a new lesson of the student's own
    else
        m_lessonTitleEdit->setText(qs(lesson->title));
    showStep(play);
    return true;
}

void LessonPanel::stop()
{
    m_currentId.clear();
    m_step = 0;
    setWaiting(false);
    rebuildChooser({});
    m_summary->clear();
    m_summary->setVisible(false);
    m_stepTitle->clear();
    m_progressText->setText(tr("Choose a lesson above. Each step sets the view and tells you what you see."));
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_text->clear();
    m_text->setProperty("targets", QStringList());
    m_question->clear();
    m_question->setVisible(false);
    m_feedback->clear();
    syncButtons();
}

void LessonPanel::showStep(bool play)
{
    const Lesson* lesson = currentLesson();
    if (!lesson)
        return;
    const LessonStep& step = lesson->steps[static_cast<std::size_t>(m_step)];
    const int count = static_cast<int>(lesson->steps.size());
    m_stepTitle->setText(qs(step.title));
    m_stepTitle->setVisible(!step.title.empty());
    m_progressText->setText(tr("Step %1 of %2").arg(m_step + 1).arg(count));
    m_progress->setRange(0, count);
    m_progress->setValue(m_step + 1);
    QStringList targets;
    m_text->setHtml(stepHtml(step.text, targets));
    m_text->setProperty("targets", targets);
    m_feedback->clear();
    if (step.question) {
        m_question->setText(tr("Question: %1").arg(qs(step.question->ask)));
        m_feedback->setText(tr("Click your answer in the view."));
    }
    m_question->setVisible(step.question.has_value());
    fillFields(step);
    if (play)
        emit stepChanged(); // the view first, then the question takes the clicks
    setWaiting(step.question.has_value() && m_dataAvailable);
    syncButtons();
}

void LessonPanel::next()
{
    const Lesson* lesson = currentLesson();
    if (!lesson || m_step + 1 >= static_cast<int>(lesson->steps.size()))
        return;
    ++m_step;
    showStep();
}

void LessonPanel::back()
{
    if (!currentLesson() || m_step == 0)
        return;
    --m_step;
    showStep();
}

void LessonPanel::setWaiting(bool waiting)
{
    if (waiting == m_waiting)
        return;
    m_waiting = waiting;
    emit questionActiveChanged(waiting);
}

void LessonPanel::segmentClicked(int segment)
{
    const Lesson* lesson = currentLesson();
    if (!m_waiting || !lesson)
        return;
    const LessonQuestion& question = *lesson->steps[static_cast<std::size_t>(m_step)].question;
    if (m_check && m_check(question, segment)) {
        setWaiting(false);
        QString text = tr("Right: %1.").arg(m_name ? m_name(segment) : qs(question.answer));
        if (!question.explanation.empty())
            text += " " + qs(question.explanation);
        m_feedback->setText(text);
        emit answerRevealed(qs(question.answer));
        syncButtons();
        return;
    }
    const QString clicked = m_name ? m_name(segment) : QString();
    m_feedback->setText(clicked.isEmpty() ? tr("Nothing there. Click a structure, or press Show answer.")
                                          : tr("That is the %1. Try again, or press Show answer.").arg(clicked));
}

void LessonPanel::revealAnswer()
{
    const Lesson* lesson = currentLesson();
    if (!m_waiting || !lesson)
        return;
    const LessonQuestion& question = *lesson->steps[static_cast<std::size_t>(m_step)].question;
    setWaiting(false);
    QString text = tr("The answer: %1.").arg(qs(question.answer));
    if (!question.explanation.empty())
        text += " " + qs(question.explanation);
    m_feedback->setText(text);
    emit answerRevealed(qs(question.answer));
    syncButtons();
}

void LessonPanel::syncButtons()
{
    const Lesson* lesson = currentLesson();
    const int count = lesson ? static_cast<int>(lesson->steps.size()) : 0;
    m_back->setEnabled(lesson && m_step > 0);
    m_next->setEnabled(lesson && m_step + 1 < count);
    m_showAnswer->setVisible(m_waiting);
    m_save->setEnabled(lesson != nullptr);
    const bool own = lesson && findLesson(m_own, m_currentId);
    m_record->setEnabled(m_dataAvailable && m_recorder);
    m_replace->setEnabled(m_dataAvailable && m_recorder && own);
    m_delete->setEnabled(own && count > 1); // a lesson keeps at least one step
}

void LessonPanel::fillFields(const LessonStep& step)
{
    m_stepTitleEdit->setText(qs(step.title));
    m_stepTextEdit->setPlainText(qs(step.text));
    m_askEdit->setText(step.question ? qs(step.question->ask) : QString());
    m_answerEdit->setText(step.question ? qs(step.question->answer) : QString());
}

LessonStep LessonPanel::withFields(LessonStep step) const
{
    step.title = m_stepTitleEdit->text().trimmed().toStdString();
    step.text = m_stepTextEdit->toPlainText().trimmed().toStdString();
    if (step.text.empty())
        step.text = step.title.empty() ? tr("(No text yet.)").toStdString() : step.title;
    const QString ask = m_askEdit->text().trimmed(), answer = m_answerEdit->text().trimmed();
    if (!ask.isEmpty() && !answer.isEmpty())
        step.question = LessonQuestion{ask.toStdString(), answer.toStdString(), {}};
    else
        step.question.reset();
    return step;
}

Lesson& LessonPanel::lessonToWrite()
{
    const QString title = m_lessonTitleEdit->text().trimmed();
    if (Lesson* own = ownLesson(m_currentId)) {
        if (!title.isEmpty())
            own->title = title.toStdString();
        return *own;
    }
    Lesson lesson;
    lesson.title = title.isEmpty() ? tr("My lesson").toStdString() : title.toStdString();
    // A fresh id: the title's, numbered when a lesson already has it.
    const std::string stem = lessonIdFromTitle(lesson.title);
    lesson.id = stem;
    for (int n = 2; findLesson(m_own, lesson.id) || findLesson(builtInLessons(), lesson.id); ++n)
        lesson.id = stem.substr(0, 60) + "-" + std::to_string(n);
    m_own.push_back(std::move(lesson));
    m_currentId = m_own.back().id;
    m_step = -1; // the recorded step becomes the first
    return m_own.back();
}

void LessonPanel::recordStep()
{
    if (!m_recorder || !m_dataAvailable)
        return;
    const LessonStep step = withFields(m_recorder());
    const bool wasOwn = ownLesson(m_currentId) != nullptr;
    Lesson& lesson = lessonToWrite();
    const int at = wasOwn ? m_step + 1 : 0;
    lesson.steps.insert(lesson.steps.begin() + at, step);
    emit ownLessonsChanged();
    rebuildChooser(lesson.id);
    showLesson(lesson.id, at);
}

void LessonPanel::replaceStep()
{
    Lesson* lesson = ownLesson(m_currentId);
    if (!lesson || !m_recorder || !m_dataAvailable)
        return;
    lesson->steps[static_cast<std::size_t>(m_step)] = withFields(m_recorder());
    const QString title = m_lessonTitleEdit->text().trimmed();
    if (!title.isEmpty())
        lesson->title = title.toStdString();
    emit ownLessonsChanged();
    rebuildChooser(lesson->id);
    showLesson(lesson->id, m_step);
}

void LessonPanel::deleteStep()
{
    Lesson* lesson = ownLesson(m_currentId);
    if (!lesson || lesson->steps.size() < 2)
        return;
    lesson->steps.erase(lesson->steps.begin() + m_step);
    emit ownLessonsChanged();
    showLesson(lesson->id, std::min(m_step, static_cast<int>(lesson->steps.size()) - 1));
}

void LessonPanel::setOwnLessons(std::vector<Lesson> lessons)
{
    m_own = std::move(lessons);
    if (!currentLesson())
        stop();
    else
        rebuildChooser(m_currentId);
    emit ownLessonsChanged();
}

void LessonPanel::addOwnLesson(Lesson lesson)
{
    const std::string id = lesson.id;
    if (Lesson* same = ownLesson(id))
        *same = std::move(lesson);
    else
        m_own.push_back(std::move(lesson));
    emit ownLessonsChanged();
    rebuildChooser(id);
    showLesson(id, 0);
}

bool LessonPanel::openLessonFile(const QString& path, QString* error)
{
    try {
        Diagnostics diagnostics;
        Lesson lesson = loadLessonFile(path.toStdString(), diagnostics);
        addOwnLesson(std::move(lesson));
        if (!diagnostics.warnings.empty())
            m_feedback->setText(qs(diagnostics.warnings.front()));
        return true;
    } catch (const std::exception& e) {
        if (error)
            *error = tr("Could not open the lesson: %1").arg(qs(e.what()));
        return false;
    }
}

bool LessonPanel::saveLessonFile(const QString& path, QString* error)
{
    const Lesson* lesson = currentLesson();
    if (!lesson) {
        if (error)
            *error = tr("Choose or record a lesson first.");
        return false;
    }
    try {
        ves::saveLessonFile(*lesson, path.toStdString());
        m_feedback->setText(tr("Saved %1.").arg(path));
        return true;
    } catch (const std::exception& e) {
        if (error)
            *error = tr("Could not save the lesson: %1").arg(qs(e.what()));
        return false;
    }
}

} // namespace ves
