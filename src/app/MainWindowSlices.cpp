// MainWindow: the slice views (Cross-sections): the View > Layout and View > Slices menus, the
// Slices toolbar, and keeping the views, the 3D planes and the actions in step with SliceViewState.
#include "app/MainWindow.hpp"

#include <algorithm>

#include <QActionGroup>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>

#include "app/QuizPanel.hpp"
#include "app/SceneCanvas.hpp"
#include "app/SliceView.hpp"
#include "app/ViewArea.hpp"
#include "core/slice/SliceSections.hpp"

namespace ves {

namespace {

bool sameWindow(const CtWindow& a, const CtWindow& b)
{
    return a.widthHu == b.widthHu && a.levelHu == b.levelHu;
}

QString orientationName(SliceOrientation o)
{
    return o == SliceOrientation::Axial     ? QObject::tr("&Axial")
           : o == SliceOrientation::Coronal ? QObject::tr("&Coronal")
                                            : QObject::tr("&Sagittal");
}

} // namespace

void MainWindow::buildSliceActions()
{
    QMenu* layoutMenu = m_viewMenu->addMenu(tr("La&yout"));
    QMenu* slicesMenu = m_viewMenu->addMenu(tr("S&lices"));
    m_viewMenu->addSeparator();
    QToolBar* toolbar = addToolBar(tr("Slices"));
    toolbar->setObjectName("slicesToolbar");

    // Layouts: one exclusive group of five (3D only, four-up, each slice large).
    auto* layouts = new QActionGroup(this);
    const auto layoutAction = [&](const QString& text, const char* name, const char* key, const QString& tip) {
        QAction* a = layoutMenu->addAction(text);
        a->setObjectName(name);
        a->setCheckable(true);
        a->setShortcut(QKeySequence(QString(key)));
        a->setToolTip(tip + " (" + QString(key) + ")");
        layouts->addAction(a);
        m_layoutActions << a;
        return a;
    };
    QAction* only3d = layoutAction(tr("&3D only"), "layout3dAction", "Ctrl+Shift+1", tr("The 3D view alone"));
    QAction* fourUp = layoutAction(tr("&Four-up"), "layoutFourUpAction", "Ctrl+Shift+2",
                                   tr("The 3D view with the axial, coronal and sagittal slices"));
    connect(only3d, &QAction::triggered, this, [this] { setViewLayout(ViewLayout::Only3d); });
    connect(fourUp, &QAction::triggered, this, [this] { setViewLayout(ViewLayout::FourUp); });
    layoutMenu->addSeparator();
    const char* keys[] = {"Ctrl+Shift+3", "Ctrl+Shift+4", "Ctrl+Shift+5"};
    const char* names[] = {"layoutAxialAction", "layoutCoronalAction", "layoutSagittalAction"};
    for (std::size_t i = 0; i < kSliceOrientations.size(); ++i) {
        const SliceOrientation o = kSliceOrientations[i];
        QAction* a = layoutAction(tr("%1 slice large").arg(orientationName(o)), names[i], keys[i],
                                  tr("One slice filling the view"));
        connect(a, &QAction::triggered, this, [this, o] { showLargeSlice(o); });
    }
    toolbar->addAction(only3d);
    toolbar->addAction(fourUp);
    auto* largeButton = new QToolButton(toolbar);
    largeButton->setText(tr("One slice"));
    largeButton->setObjectName("largeSliceButton");
    largeButton->setToolTip(tr("One slice filling the view: axial, coronal or sagittal"));
    largeButton->setPopupMode(QToolButton::InstantPopup);
    auto* largeMenu = new QMenu(largeButton);
    for (int i = 2; i < 5; ++i)
        largeMenu->addAction(m_layoutActions[i]);
    largeButton->setMenu(largeMenu);
    toolbar->addWidget(largeButton);
    toolbar->addSeparator();

    // Window presets (W/L in HU); a right drag in a slice sets any other window.
    auto* windows = new QActionGroup(this);
    // A window of the user's own (right drag) checks none of the presets.
    windows->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);
    const struct {
        const char* text;
        const char* name;
        CtWindow window;
    } presets[] = {{QT_TR_NOOP("&Soft tissue (W 400, L 40)"), "windowSoftTissueAction", kSoftTissueWindow},
                   {QT_TR_NOOP("L&ung (W 1500, L -600)"), "windowLungAction", kLungWindow},
                   {QT_TR_NOOP("&Bone (W 1800, L 400)"), "windowBoneAction", kBoneWindow}};
    QMenu* windowMenu = slicesMenu->addMenu(tr("&Window"));
    for (const auto& p : presets) {
        QAction* a = windowMenu->addAction(tr(p.text));
        a->setObjectName(p.name);
        a->setCheckable(true);
        a->setToolTip(tr("CT window for the slices; drag with the right button in a slice for any other"));
        windows->addAction(a);
        connect(a, &QAction::triggered, this, [this, w = p.window] { setSliceWindow(w); });
        m_windowActions << a;
    }
    // Label display in the slices.
    auto* labelModes = new QActionGroup(this);
    const struct {
        const char* text;
        const char* name;
        SliceLabelMode mode;
    } modes[] = {{QT_TR_NOOP("&Filled"), "sliceLabelsFillAction", SliceLabelMode::Fill},
                 {QT_TR_NOOP("&Outlines"), "sliceLabelsOutlineAction", SliceLabelMode::Outline},
                 {QT_TR_NOOP("O&ff"), "sliceLabelsOffAction", SliceLabelMode::None}};
    QMenu* labelMenu = slicesMenu->addMenu(tr("&Structures"));
    for (const auto& m : modes) {
        QAction* a = labelMenu->addAction(tr(m.text));
        a->setObjectName(m.name);
        a->setCheckable(true);
        a->setToolTip(tr("How the segmented structures are drawn over the CT in the slices"));
        labelModes->addAction(a);
        connect(a, &QAction::triggered, this, [this, mode = m.mode] { setSliceLabelMode(mode); });
        m_sliceLabelActions << a;
    }
    m_sliceLeaderLabelsAction = slicesMenu->addAction(tr("&Labels with leader lines"));
    m_sliceLeaderLabelsAction->setObjectName("sliceLeaderLabelsAction");
    m_sliceLeaderLabelsAction->setCheckable(true);
    m_sliceLeaderLabelsAction->setToolTip(
        tr("Name the structures of every slice with labels around the body (one view: its right-click menu)"));
    connect(m_sliceLeaderLabelsAction, &QAction::toggled, this, [this](bool on) {
        m_slices.leaderLabels = {on, on, on};
        syncSliceActions();
        m_viewArea->updateSlices();
    });
    m_planesAction = slicesMenu->addAction(tr("Slice &planes in 3D"));
    m_planesAction->setObjectName("slicePlanesAction");
    m_planesAction->setCheckable(true);
    m_planesAction->setToolTip(tr("Outline the three slice planes in the 3D view"));
    connect(m_planesAction, &QAction::toggled, this, &MainWindow::setSlicePlanesIn3d);

    const auto menuButton = [&](const QString& text, const char* name, const QString& tip, QMenu* menu) {
        auto* b = new QToolButton(toolbar);
        b->setText(text);
        b->setObjectName(name);
        b->setToolTip(tip);
        b->setPopupMode(QToolButton::InstantPopup);
        b->setMenu(menu);
        toolbar->addWidget(b);
    };
    menuButton(tr("Window"), "windowButton", tr("CT window of the slices (right-drag in a slice: any window)"),
               windowMenu);
    menuButton(tr("Structures"), "sliceLabelsButton", tr("Structures in the slices: filled, outlines or off"),
               labelMenu);
    toolbar->addAction(m_planesAction);

    // The slice views' own menu (right click) offers the same, and their events reach the window.
    QList<QAction*> viewActions = m_windowActions;
    viewActions << nullptr << m_sliceLabelActions << nullptr << m_layoutActions;
    for (const SliceOrientation o : kSliceOrientations) {
        SliceView* v = sliceView(o);
        v->setMenuActions(viewActions);
        connect(v, &SliceView::segmentClicked, this, &MainWindow::onCanvasClick);
        connect(v, &SliceView::segmentAltClicked, this, &MainWindow::hideClicked);
        connect(v, &SliceView::crosshairMoved, this, [this] {
            m_viewArea->updateSlices();
            m_canvas->update(); // the planes
        });
        connect(v, &SliceView::leaderLabelsToggled, this, &MainWindow::syncSliceActions);
        connect(v, &SliceView::windowChanged, this, [this] {
            syncSliceActions();
            m_viewArea->updateSlices();
        });
        connect(v, &SliceView::hoverTextChanged, this, [this](const QString& text) {
            if (text.isEmpty())
                statusBar()->clearMessage();
            else
                statusBar()->showMessage(text);
        });
    }
    syncSliceActions();
}

void MainWindow::syncSliceActions()
{
    const int layoutIndex = m_slices.layout == ViewLayout::Only3d   ? 0
                            : m_slices.layout == ViewLayout::FourUp ? 1
                                                                    : 2 + static_cast<int>(m_slices.largeSlice);
    for (int i = 0; i < m_layoutActions.size(); ++i) {
        const QSignalBlocker block(m_layoutActions[i]);
        m_layoutActions[i]->setChecked(i == layoutIndex);
    }
    const CtWindow presets[] = {kSoftTissueWindow, kLungWindow, kBoneWindow};
    for (int i = 0; i < m_windowActions.size(); ++i) {
        const QSignalBlocker block(m_windowActions[i]);
        m_windowActions[i]->setChecked(sameWindow(m_slices.window, presets[i]));
    }
    for (int i = 0; i < m_sliceLabelActions.size(); ++i) {
        const QSignalBlocker block(m_sliceLabelActions[i]);
        m_sliceLabelActions[i]->setChecked(static_cast<int>(m_slices.labels) == i);
    }
    const QSignalBlocker block(m_planesAction);
    m_planesAction->setChecked(m_slices.planesIn3d);
    // Checked when every view shows its labels; the views' menus turn them on one at a time.
    const QSignalBlocker blockLabels(m_sliceLeaderLabelsAction);
    m_sliceLeaderLabelsAction->setChecked(
        std::all_of(m_slices.leaderLabels.begin(), m_slices.leaderLabels.end(), [](bool on) { return on; }));
}

SliceView* MainWindow::sliceView(SliceOrientation orientation) const
{
    return m_viewArea->sliceView(orientation);
}

void MainWindow::setViewLayout(ViewLayout layout)
{
    m_slices.layout = layout;
    syncSliceActions();
    m_viewArea->applyLayout();
}

void MainWindow::showLargeSlice(SliceOrientation orientation)
{
    m_slices.largeSlice = orientation;
    setViewLayout(ViewLayout::OneSlice);
}

void MainWindow::setSliceWindow(const CtWindow& window)
{
    m_slices.window = window;
    syncSliceActions();
    m_viewArea->updateSlices();
}

void MainWindow::setSliceLabelMode(SliceLabelMode mode)
{
    m_slices.labels = mode;
    syncSliceActions();
    m_viewArea->updateSlices();
}

void MainWindow::connectQuizToSlices()
{
    m_quizPanel->setSectionsProvider(
        [this](const std::vector<int>& segments) -> std::optional<std::map<int, std::array<SliceSection, 3>>> {
            if (!m_data || !m_data->labels)
                return std::nullopt;
            return largestSections(*m_data->labels, segments);
        });
    connect(m_quizPanel, &QuizPanel::questionOnSlice, this, [this](const QuizSlice& slice) {
        // The slice large, through the structure's largest section; its highlight is an outline,
        // so the structures are drawn at least as outlines.
        m_quizOnSlice = true;
        m_slices.crosshairMm = slice.pointMm;
        if (m_slices.labels == SliceLabelMode::None)
            m_slices.labels = SliceLabelMode::Outline;
        showLargeSlice(slice.orientation);
        m_viewArea->updateSlices();
        m_canvas->update(); // the planes
    });
    connect(m_quizPanel, &QuizPanel::questionIn3d, this, [this] {
        // The 3D view must show: the layout of before the quiz, unless that was one slice.
        m_quizOnSlice = false;
        if (m_slices.layout != ViewLayout::OneSlice)
            return;
        const ViewLayout before = m_slicesBeforeQuiz ? m_slicesBeforeQuiz->layout : ViewLayout::Only3d;
        setViewLayout(before == ViewLayout::OneSlice ? ViewLayout::Only3d : before);
    });
}

void MainWindow::setSlicePlanesIn3d(bool shown)
{
    m_slices.planesIn3d = shown;
    syncSliceActions();
    m_canvas->update();
}

} // namespace ves
