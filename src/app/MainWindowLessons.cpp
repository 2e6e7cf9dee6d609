// MainWindow: the Lessons dock (issue 17, item 3) and the Pins dock (item 4). A step is shown as the data set's initial
// scene with the student's render settings, changed by the step (core/lesson/LessonPlayback.hpp); the camera animates
// there from where the view is. While a step's question waits for a click, the labels are off (they would give the
// answer away) and clicks answer instead of selecting.
#include <QAction>
#include <QDockWidget>
#include <QItemSelectionModel>
#include <QMenu>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QTextBrowser>
#include <QTreeView>

#include "app/AnatomyTree.hpp"
#include "app/CutPanel.hpp"
#include "app/LessonPanel.hpp"
#include "app/MainWindow.hpp"
#include "app/PinPanel.hpp"
#include "app/QuizPanel.hpp"
#include "app/RenderSettingsPanel.hpp"
#include "app/SceneCanvas.hpp"
#include "app/SegmentCaption.hpp"
#include "app/ViewArea.hpp"
#include "core/lesson/LessonPlayback.hpp"

namespace ves {

void MainWindow::buildLessonDock()
{
    m_lessonPanel = new LessonPanel;
    QDockWidget* dock = addPanelDock(m_lessonPanel, tr("Lessons"), "lessonDock");
    m_lessonPanel->setAnswerCheck([this](const LessonQuestion& question, int segment) {
        return m_data && answersLessonQuestion(question, m_data->anatomy, m_scene, segment);
    });
    m_lessonPanel->setSegmentName(
        [this](int segment) { return segmentCaption(m_data.get(), m_scene, segment, m_language); });
    m_lessonPanel->setStepRecorder(
        [this] { return recordLessonStep(m_scene, m_data ? &m_data->anatomy : nullptr, &m_slices, {}, {}); });
    connect(m_lessonPanel, &LessonPanel::stepChanged, this, &MainWindow::playLessonStep);
    connect(m_lessonPanel, &LessonPanel::linkActivated, this, &MainWindow::selectByName);
    connect(m_lessonPanel, &LessonPanel::answerRevealed, this, &MainWindow::selectByName);
    connect(m_lessonPanel, &LessonPanel::questionActiveChanged, this, [this](bool waiting) {
        if (waiting) {
            m_labelsBeforeLessonQuestion = m_labelsAction->isChecked();
            m_labelsAction->setChecked(false);
        } else {
            m_labelsAction->setChecked(m_labelsBeforeLessonQuestion);
        }
    });

    addDockToggle(dock, tr("L&essons"), "lessonsAction", QKeySequence(tr("Ctrl+Shift+L")),
                  tr("Follow a lesson step by step, or write your own (Ctrl+Shift+L)"));
}

void MainWindow::playLessonStep()
{
    const Lesson* lesson = m_lessonPanel->currentLesson();
    if (!lesson || !m_data)
        return;
    if (m_quizPanel->active())
        m_quizPanel->stop(); // one teacher at a time
    const int k = m_lessonPanel->currentStep();
    LessonData where;
    where.anatomy = &m_data->anatomy;
    where.segmentBounds = &m_canvas->segmentBounds();
    boundingSphere(m_data->ct.grid, where.centreMm, where.radiusMm);
    where.aspect = static_cast<double>(std::max(1, m_canvas->width())) / std::max(1, m_canvas->height());
    Scene base = makeInitialScene(*m_data);
    base.settings = m_scene.settings; // the student's look
    base.pins = m_scene.pins;         // and their pins
    SliceViewState baseSlices;
    baseSlices.window = m_slices.window; // and their CT window
    Scene next;
    SliceViewState nextSlices;
    Diagnostics diagnostics;
    try {
        applyLessonStep(lesson->steps[static_cast<std::size_t>(k)], where, base, baseSlices, next, &nextSlices,
                        "lesson \"" + lesson->title + "\", step " + std::to_string(k + 1), diagnostics);
    } catch (const std::exception& e) {
        report(tr("Could not show the lesson step"), QString::fromStdString(e.what()));
        return;
    }
    const Camera target = next.camera;
    next.camera = m_scene.camera; // animated from where the view is
    next.revision = m_scene.revision + 1;
    m_scene = std::move(next);
    m_slices = nextSlices;
    showReplacedScene();
    resetPeeling(); // the slider peels from the step's states
    if (m_scene.selectedSegment > 0) {
        selectSegment(m_scene.selectedSegment); // in the tree, with its description
    } else {
        // No structure selected (or a system's members highlighted): the tree shows none, without
        // its change clearing the step's highlight.
        const QSignalBlocker block(m_tree->selectionModel());
        m_tree->setCurrentIndex({});
        m_info->setHtml(tr("<p><i>Select a structure to read about it.</i></p>"));
    }
    m_canvas->animateTo(target, 600);
    updateViews();
    if (!diagnostics.warnings.empty())
        statusBar()->showMessage(QString::fromStdString(diagnostics.warnings.front()), 10000);
}

void MainWindow::buildPinDock()
{
    m_pinPanel = new PinPanel(m_scene);
    QDockWidget* dock = addPanelDock(m_pinPanel, tr("Pins"), "pinDock");
    m_pinPanel->setStructureName([this](std::int64_t labelValue) {
        return segmentCaption(m_data.get(), m_scene, m_scene.segmentOfLabel(labelValue), m_language);
    });
    connect(m_pinPanel, &PinPanel::pinsChanged, this, &MainWindow::updateViews);
    connect(m_canvas, &SceneCanvas::pinRequested, this, &MainWindow::placePinAt);
    addDockToggle(dock, tr("&Pins"), "pinsAction", QKeySequence(tr("Ctrl+Shift+P")),
                  tr("Your numbered pins with their notes; Shift + click places one (Ctrl+Shift+P)"));
}

bool MainWindow::placePinAt(QPointF positionLogical)
{
    if (!m_data || m_quizPanel->active())
        return false;
    if (m_scene.pins.size() >= kMaxPins) {
        statusBar()->showMessage(tr("%1 pins is the most; remove one in the Pins dock first.").arg(kMaxPins), 5000);
        return false;
    }
    int segment = 0;
    const std::optional<glm::dvec3> point = m_canvas->surfacePointAt(positionLogical, &segment);
    if (!point) {
        statusBar()->showMessage(tr("No surface there: Shift + click on the body to place a pin."), 5000);
        return false;
    }
    Pin pin;
    pin.positionMm = *point;
    pin.labelValue = segment > 0 && static_cast<std::size_t>(segment) < m_scene.segments.size()
                         ? m_scene.segments[static_cast<std::size_t>(segment)].labelValue
                         : 0;
    m_scene.pins.push_back(pin);
    m_scene.touch();
    const int index = static_cast<int>(m_scene.pins.size()) - 1;
    m_pinPanel->refresh();
    findChild<QDockWidget*>("pinDock")->show();
    m_pinPanel->selectPin(index, true); // type its note now
    const QString on = segmentCaption(m_data.get(), m_scene, segment, m_language);
    statusBar()->showMessage(
        on.isEmpty() ? tr("Pin %1 placed: type its note in the Pins dock.").arg(index + 1)
                     : tr("Pin %1 placed on the %2: type its note in the Pins dock.").arg(index + 1).arg(on),
        8000);
    updateViews();
    return true;
}

void MainWindow::selectByName(const QString& name)
{
    if (!m_data)
        return;
    const std::vector<std::size_t> segments = lessonSegments(m_data->anatomy, m_scene, name.toStdString());
    if (segments.empty()) {
        statusBar()->showMessage(tr("\"%1\" is not in this data set.").arg(name), 5000);
        return;
    }
    if (segments.size() == 1) {
        selectSegment(static_cast<int>(segments.front()));
        return;
    }
    // A body system: its members highlighted, as when it is chosen in the tree.
    const QSignalBlocker block(m_tree->selectionModel());
    m_tree->setCurrentIndex({});
    m_scene.selectedSegment = -1;
    m_scene.highlightedSegments.assign(segments.begin(), segments.end());
    m_scene.touch();
    m_info->setHtml(QString("<h3>%1</h3>").arg(name.toHtmlEscaped()));
    updateViews();
}

} // namespace ves
