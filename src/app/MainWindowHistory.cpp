// MainWindow: Edit > Undo / Redo of the structures' visibility, and Alt + click to hide a structure.
// Every visibility change ends in updateViews(); the states are recorded once the event that made
// them is done (a zero-time timer), so a group ticked in the tree, which changes each of its
// structures in turn, is one step.
#include "app/MainWindow.hpp"

#include <algorithm>

#include <QAction>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QSlider>
#include <QStatusBar>
#include <QTimer>

#include "app/AnatomyTree.hpp"
#include "app/QuizPanel.hpp"
#include "app/SegmentCaption.hpp"

namespace ves {

void MainWindow::buildEditMenu()
{
    // File, Edit, View, ..., Help: before the View menu.
    auto* edit = new QMenu(tr("&Edit"), this);
    menuBar()->insertMenu(m_viewMenu ? m_viewMenu->menuAction() : nullptr, edit);
    m_undoAction = edit->addAction(tr("&Undo"), QKeySequence(tr("Ctrl+Z")), this, &MainWindow::undoVisibility);
    m_undoAction->setObjectName("undoAction");
    m_undoAction->setToolTip(tr("Undo the last change of what is shown, ghosted or hidden (Ctrl+Z)"));
    m_redoAction = edit->addAction(tr("&Redo"), QKeySequence(tr("Ctrl+Shift+Z")), this, &MainWindow::redoVisibility);
    m_redoAction->setObjectName("redoAction");
    m_redoAction->setToolTip(tr("Redo what Undo took back (Ctrl+Shift+Z)"));
    m_historyTimer = new QTimer(this);
    m_historyTimer->setSingleShot(true);
    m_historyTimer->setInterval(0);
    connect(m_historyTimer, &QTimer::timeout, this, &MainWindow::recordVisibility);
    syncUndoActions();
}

void MainWindow::recordVisibility()
{
    m_historyTimer->stop();
    const VisibilityStates now = visibilityOf(m_scene);
    followPeelingOf(now);
    if (m_history.record(now))
        syncUndoActions();
}

void MainWindow::undoVisibility()
{
    recordVisibility(); // a change still waiting to be recorded is the one to undo
    if (const std::optional<VisibilityStates> states = m_history.undo()) {
        applyVisibility(m_scene, *states);
        m_treeModel->refreshStates();
        updateViews();
        statusBar()->showMessage(tr("Undone (Ctrl+Shift+Z redoes it)"), 3000);
    }
    syncUndoActions();
}

void MainWindow::redoVisibility()
{
    recordVisibility();
    if (const std::optional<VisibilityStates> states = m_history.redo()) {
        applyVisibility(m_scene, *states);
        m_treeModel->refreshStates();
        updateViews();
    }
    syncUndoActions();
}

void MainWindow::syncUndoActions()
{
    m_undoAction->setEnabled(m_history.canUndo());
    m_redoAction->setEnabled(m_history.canRedo());
}

void MainWindow::resetPeeling()
{
    m_peelLayers = m_data ? peelLayers(m_scene, m_data->anatomy) : std::vector<PeelLayer>();
    m_peelPresent = presentLayers(m_peelLayers);
    m_peelBase.reset();
    const QSignalBlocker block(m_peelSlider);
    m_peelSlider->setRange(0, 2 * static_cast<int>(m_peelPresent.size()));
    m_peelSlider->setValue(0);
    showPeelPosition();
}

void MainWindow::peelTo(int position)
{
    if (!m_data)
        return;
    if (!m_peelBase)
        m_peelBase = visibilityOf(m_scene); // what position 0 gives back
    applyVisibility(m_scene, peeledStates(*m_peelBase, m_peelLayers, m_peelPresent, position));
    if (position == 0)
        m_peelBase.reset();
    m_treeModel->refreshStates();
    updateViews();
    showPeelPosition();
}

void MainWindow::followPeelingOf(const VisibilityStates& now)
{
    if (!m_peelBase)
        return;
    // Undo and redo land on another position of the same peel; any other change ends it (the
    // states as they are now are what a new peel starts from).
    for (int p = m_peelSlider->minimum(); p <= m_peelSlider->maximum(); ++p)
        if (peeledStates(*m_peelBase, m_peelLayers, m_peelPresent, p) == now) {
            const QSignalBlocker block(m_peelSlider);
            m_peelSlider->setValue(p);
            if (p == 0)
                m_peelBase.reset();
            showPeelPosition();
            return;
        }
    m_peelBase.reset();
    const QSignalBlocker block(m_peelSlider);
    m_peelSlider->setValue(0);
    showPeelPosition();
}

void MainWindow::showPeelPosition()
{
    const int p = m_peelSlider->value();
    if (p <= 0 || m_peelPresent.empty()) {
        m_peelLabel->setText(tr("Whole body"));
        return;
    }
    const PeelLayer layer =
        m_peelPresent[static_cast<std::size_t>(std::min<int>((p - 1) / 2, int(m_peelPresent.size()) - 1))];
    const QString name = layer == PeelLayer::Skin       ? tr("Skin")
                         : layer == PeelLayer::Fat      ? tr("Fat")
                         : layer == PeelLayer::Muscle   ? tr("Muscles")
                         : layer == PeelLayer::Skeleton ? tr("Skeleton")
                                                        : tr("Organs");
    m_peelLabel->setText(p % 2 ? tr("%1 ghosted").arg(name) : tr("%1 removed").arg(name));
}

void MainWindow::hideClicked(int segment)
{
    if (!m_data || m_quizPanel->active() || segment <= 0 ||
        static_cast<std::size_t>(segment) >= m_scene.segments.size())
        return;
    m_scene.segments[static_cast<std::size_t>(segment)].visibility = SegmentVisibility::Hidden;
    if (m_scene.selectedSegment == segment)
        m_scene.selectedSegment = -1;
    m_scene.touch();
    m_treeModel->refreshStates();
    updateViews();
    statusBar()->showMessage(
        tr("Hid %1 (Ctrl+Z brings it back)").arg(segmentCaption(m_data.get(), m_scene, segment, m_language)), 4000);
}

} // namespace ves
