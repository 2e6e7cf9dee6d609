// MainWindow: the anatomy dock (organ tree, search, description) and the commands on structures
// (show, hide, isolate, importance, colour, opacity, selection from the tree, the canvas or the quiz).
#include "app/MainWindow.hpp"

#include <filesystem>
#include <functional>
#include <limits>

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QColorDialog>
#include <QCoreApplication>
#include <QDialog>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSlider>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QStatusBar>
#include <QTextBrowser>
#include <QToolBar>
#include <QTreeView>
#include <QVBoxLayout>

#include "app/AnatomyTree.hpp"
#include "app/LessonPanel.hpp"
#include "app/OpenDatasetDialog.hpp"
#include "app/PinPanel.hpp"
#include "app/QuizPanel.hpp"
#include "app/RenderSettingsPanel.hpp"
#include "app/SceneCanvas.hpp"
#include "app/SliceView.hpp"
#include "app/ViewArea.hpp"
#include "core/io/DatasetCompanions.hpp"
#include "core/io/SessionFile.hpp"
#include "core/labels/PinLabels.hpp"

namespace ves {

void MainWindow::buildAnatomyDock()
{
    m_treeModel = new AnatomyTreeModel(m_scene, this);
    m_treeProxy = new QSortFilterProxyModel(this);
    m_treeProxy->setSourceModel(m_treeModel);
    m_treeProxy->setFilterRole(AnatomyTreeModel::kSearchRole);
    m_treeProxy->setFilterCaseSensitivity(Qt::CaseInsensitive);
    m_treeProxy->setRecursiveFilteringEnabled(true);
    m_treeProxy->setAutoAcceptChildRows(true); // a matching system shows all its organs
    m_tree = new QTreeView;
    m_tree->setObjectName("anatomyTree");
    m_tree->setModel(m_treeProxy);
    m_tree->setHeaderHidden(true);
    m_tree->setUniformRowHeights(true);
    m_tree->setContextMenuPolicy(Qt::CustomContextMenu);
    m_tree->setToolTip(tr("Tick to show, untick to hide; right-click for ghosting, importance, colour and opacity"));
    connect(m_tree, &QTreeView::customContextMenuRequested, this, &MainWindow::showTreeMenu);
    // Double-click on a structure frames it (on a system it opens or closes the group, as trees do).
    connect(m_tree, &QTreeView::doubleClicked, this, [this](const QModelIndex& index) {
        const QStandardItem* item = m_treeModel->itemFromIndex(m_treeProxy->mapToSource(index));
        if (item && !item->hasChildren())
            showMe();
    });

    m_search = new QLineEdit;
    m_search->setObjectName("anatomySearch");
    m_search->setPlaceholderText(tr("Search structures (name, synonym, Latin...)"));
    m_search->setClearButtonEnabled(true);
    m_search->setToolTip(tr("Filter the tree by caption, synonym or localized name (Ctrl+F)"));
    connect(m_search, &QLineEdit::textChanged, this, &MainWindow::onSearchChanged);

    const auto button = [](const QString& text, const QString& tip, const char* name) {
        auto* b = new QPushButton(text);
        b->setToolTip(tip);
        b->setObjectName(name);
        return b;
    };
    QPushButton* show = button(tr("&Show"), tr("Show the selected structure or system (S)"), "showButton");
    QPushButton* hide = button(tr("&Hide"), tr("Hide the selected structure or system (H)"), "hideButton");
    QPushButton* others =
        button(tr("Hide &others"), tr("Show only the selected structure or system (O)"), "hideOthersButton");
    QPushButton* all = button(tr("Show &all"), tr("Show every structure (A)"), "showAllButton");
    connect(show, &QPushButton::clicked, this, &MainWindow::showCurrent);
    connect(hide, &QPushButton::clicked, this, &MainWindow::hideCurrent);
    connect(others, &QPushButton::clicked, this, &MainWindow::hideOthers);
    connect(all, &QPushButton::clicked, this, &MainWindow::showAll);
    auto* buttons = new QHBoxLayout;
    buttons->setContentsMargins(0, 0, 0, 0);
    for (QPushButton* b : {show, hide, others, all})
        buttons->addWidget(b);
    // Peeling: the body taken away from the outside in (MainWindowHistory.cpp).
    m_peelSlider = new QSlider(Qt::Horizontal);
    m_peelSlider->setObjectName("peelSlider");
    m_peelSlider->setPageStep(1);
    m_peelSlider->setTickPosition(QSlider::TicksBelow);
    m_peelSlider->setToolTip(tr("Peel the body from the outside in: skin, fat, muscles, skeleton, then the organs, "
                                "each layer ghosted before it goes"));
    m_peelLabel = new QLabel;
    m_peelLabel->setObjectName("peelLabel");
    m_peelLabel->setMinimumWidth(m_peelLabel->fontMetrics().horizontalAdvance(tr("Skeleton removed")) + 8);
    connect(m_peelSlider, &QSlider::valueChanged, this, &MainWindow::peelTo);
    auto* peel = new QHBoxLayout;
    peel->setContentsMargins(0, 0, 0, 0);
    auto* peelCaption = new QLabel(tr("&Peel:"));
    peelCaption->setBuddy(m_peelSlider);
    peel->addWidget(peelCaption);
    peel->addWidget(m_peelSlider, 1);
    peel->addWidget(m_peelLabel);

    m_info = new QTextBrowser;
    m_info->setObjectName("infoView");
    m_info->setHtml(tr("<p><i>Select a structure to read about it.</i></p>"));
    auto* top = new QWidget;
    auto* topLayout = new QVBoxLayout(top);
    topLayout->setContentsMargins(0, 0, 0, 0);
    topLayout->addWidget(m_search);
    topLayout->addWidget(m_tree);
    topLayout->addLayout(buttons);
    topLayout->addLayout(peel);
    auto* splitter = new QSplitter(Qt::Vertical);
    splitter->addWidget(top);
    splitter->addWidget(m_info);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 1);
    auto* dock = new QDockWidget(tr("Anatomy"), this);
    m_anatomyDock = dock;
    dock->setObjectName("anatomyDock");
    dock->setWidget(splitter);
    dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    addDockWidget(Qt::LeftDockWidgetArea, dock);

    connect(m_treeModel, &AnatomyTreeModel::sceneChanged, this, &MainWindow::updateViews);
    connect(m_tree->selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex& current) { showInfo(current); });
}

void MainWindow::rebuildTree()
{
    if (!m_data)
        return;
    // The model is rebuilt from scratch: remember the current item and the expanded groups by key.
    const QModelIndex current = m_tree->currentIndex();
    const QString currentKey = current.isValid() ? current.data(AnatomyTreeModel::kKeyRole).toString() : QString();
    const QStringList expanded = expandedKeys();
    const QString search = m_search->text();
    const int selected = m_scene.selectedSegment;
    m_treeModel->rebuild(m_data->anatomy, m_language, m_showAbsentAction->isChecked());
    m_treeProxy->setFilterFixedString(search.trimmed());
    expandKeys(expanded);
    if (QStandardItem* item = m_treeModel->itemForKey(currentKey)) {
        // Selecting it again shows its info in the new language (showInfo), and keeps its highlight.
        const QModelIndex index = m_treeProxy->mapFromSource(item->index());
        m_tree->setCurrentIndex(index);
        m_tree->scrollTo(index);
    } else if (selected > 0) {
        selectSegment(selected);
    } else {
        m_info->setHtml(tr("<p><i>Select a structure to read about it.</i></p>"));
    }
}

QStringList MainWindow::expandedKeys() const
{
    QStringList keys;
    const std::function<void(const QModelIndex&)> visit = [&](const QModelIndex& parent) {
        for (int r = 0; r < m_treeProxy->rowCount(parent); ++r) {
            const QModelIndex index = m_treeProxy->index(r, 0, parent);
            if (m_tree->isExpanded(index))
                keys << index.data(AnatomyTreeModel::kKeyRole).toString();
            visit(index);
        }
    };
    visit({});
    return keys;
}

void MainWindow::expandKeys(const QStringList& keys)
{
    m_tree->collapseAll();
    for (const QString& key : keys)
        if (QStandardItem* item = m_treeModel->itemForKey(key)) {
            const QModelIndex index = m_treeProxy->mapFromSource(item->index());
            if (index.isValid())
                m_tree->expand(index);
        }
}

void MainWindow::onSearchChanged(const QString& rawText)
{
    const QString text = rawText.trimmed();
    if (!text.isEmpty() && !m_searching) {
        m_expandedBeforeSearch = expandedKeys(); // given back when the search is cleared
        m_searching = true;
    }
    m_treeProxy->setFilterFixedString(text);
    if (!text.isEmpty()) {
        m_tree->expandAll();
        const QModelIndex best = bestSearchMatch(text);
        if (best.isValid()) {
            m_tree->setCurrentIndex(best); // shows its info and highlights it
            m_tree->scrollTo(best);
        }
        return;
    }
    if (m_searching) {
        m_searching = false;
        expandKeys(m_expandedBeforeSearch);
        if (m_tree->currentIndex().isValid())
            m_tree->scrollTo(m_tree->currentIndex()); // the structure found stays in view
    }
}

QModelIndex MainWindow::bestSearchMatch(const QString& text) const
{
    const QString query = text.toLower();
    QModelIndex best;
    int bestRank = std::numeric_limits<int>::max();
    const auto rankItem = [&](const QModelIndex& index) {
        if (!(index.flags() & Qt::ItemIsEnabled))
            return; // an absent structure is nothing to look at
        const QString caption = index.data(Qt::DisplayRole).toString().toLower();
        // A word of the text starting with the query: "lung" in "right lung".
        static const QRegularExpression separators("[^\\w]+");
        const auto wordStarts = [&](const QString& t) {
            const QStringList words = t.split(separators, Qt::SkipEmptyParts);
            return std::any_of(words.begin(), words.end(), [&](const QString& w) { return w.startsWith(query); });
        };
        const QStringList names = index.data(AnatomyTreeModel::kSearchRole).toString().split('\n');
        int rank = 6;
        if (caption == query)
            rank = 0;
        else if (names.contains(query))
            rank = 1;
        else if (wordStarts(caption))
            rank = 2;
        else if (std::any_of(names.begin(), names.end(), wordStarts))
            rank = 3;
        else if (caption.contains(query))
            rank = 4;
        else if (std::any_of(names.begin(), names.end(), [&](const QString& n) { return n.contains(query); }))
            rank = 5;
        if (rank == 6)
            return; // shown only because a system or a structure under it matches
        rank = 2 * rank + (index.data(AnatomyTreeModel::kLabelRole).isValid() ? 0 : 1);
        if (rank < bestRank) { // strictly: the first in document order wins a tie
            bestRank = rank;
            best = index;
        }
    };
    const std::function<void(const QModelIndex&)> visit = [&](const QModelIndex& parent) {
        for (int r = 0; r < m_treeProxy->rowCount(parent); ++r) {
            const QModelIndex index = m_treeProxy->index(r, 0, parent);
            rankItem(index);
            visit(index);
        }
    };
    visit({});
    return best;
}

QStandardItem* MainWindow::currentItem() const
{
    const QModelIndex index = m_tree->currentIndex();
    return index.isValid() ? m_treeModel->itemFromIndex(m_treeProxy->mapToSource(index)) : nullptr;
}

void MainWindow::setCurrentVisibility(SegmentVisibility visibility)
{
    if (QStandardItem* item = currentItem())
        m_treeModel->setVisibility(item, visibility);
}

void MainWindow::showCurrent()
{
    setCurrentVisibility(SegmentVisibility::Visible);
}

void MainWindow::hideCurrent()
{
    setCurrentVisibility(SegmentVisibility::Hidden);
}

void MainWindow::hideOthers()
{
    QStandardItem* item = currentItem();
    if (!item)
        return;
    const std::vector<std::size_t> keep = m_treeModel->segmentsUnder(item);
    for (std::size_t s = 1; s < m_scene.segments.size(); ++s)
        if (std::find(keep.begin(), keep.end(), s) == keep.end())
            m_scene.segments[s].visibility = SegmentVisibility::Hidden;
        else if (m_scene.segments[s].visibility == SegmentVisibility::Hidden)
            m_scene.segments[s].visibility = SegmentVisibility::Visible;
    // The unlabelled context would cover what the student asked to see alone, unless it is what
    // they asked to see.
    if (!m_scene.segments.empty() && std::find(keep.begin(), keep.end(), std::size_t(0)) == keep.end())
        m_scene.segments[0].visibility = SegmentVisibility::Hidden;
    m_scene.touch();
    m_treeModel->refreshStates();
    updateViews();
}

void MainWindow::showAll()
{
    // Every structure comes back. Those the description starts hidden or ghosted (skin, fat and
    // the unlabelled context, which would cover everything) come back as ghosted context.
    const Scene initial = m_data ? makeInitialScene(*m_data) : Scene{};
    for (std::size_t s = 0; s < m_scene.segments.size(); ++s) {
        const SegmentVisibility start =
            s < initial.segments.size() ? initial.segments[s].visibility : SegmentVisibility::Visible;
        m_scene.segments[s].visibility =
            start == SegmentVisibility::Visible ? SegmentVisibility::Visible : SegmentVisibility::Ghosted;
    }
    m_scene.touch();
    m_treeModel->refreshStates();
    updateViews();
}

void MainWindow::showMe()
{
    // The camera turns to the structure, or to the box around a system's members, in view.
    const std::vector<std::size_t> segments = m_treeModel->segmentsUnder(currentItem());
    if (!m_canvas->frameSegments(segments)) {
        statusBar()->showMessage(tr("Nothing of this is in the scan to show."), 4000);
        return;
    }
    // The slices go through it too (a voxel of it near its centre).
    if (m_data && m_data->labels)
        if (const std::optional<glm::dvec3> centre = segmentsCentreVoxelMm(*m_data->labels, segments)) {
            m_slices.crosshairMm = *centre;
            updateViews();
        }
}

void MainWindow::showTreeMenu(const QPoint& position)
{
    const QModelIndex index = m_tree->indexAt(position);
    if (!index.isValid())
        return;
    m_tree->setCurrentIndex(index);
    QMenu menu(this);
    menu.addAction(tr("&Visible"), this, [this] { setCurrentVisibility(SegmentVisibility::Visible); });
    menu.addAction(tr("&Ghosted"), this, [this] { setCurrentVisibility(SegmentVisibility::Ghosted); });
    menu.addAction(tr("&Hidden"), this, [this] { setCurrentVisibility(SegmentVisibility::Hidden); });
    menu.addSeparator();
    menu.addAction(tr("Show &me (F)"), this, &MainWindow::showMe);
    menu.addAction(tr("Hide &others"), this, &MainWindow::hideOthers);
    menu.addSeparator();
    menu.addAction(tr("&Importance..."), this, &MainWindow::editImportance);
    menu.addAction(tr("&Colour..."), this, &MainWindow::editColour);
    menu.addAction(tr("O&pacity..."), this, &MainWindow::editOpacity);
    menu.exec(m_tree->viewport()->mapToGlobal(position));
}

void MainWindow::editImportance()
{
    const std::vector<std::size_t> segments = m_treeModel->segmentsUnder(currentItem());
    if (segments.empty())
        return;
    bool ok = false;
    const double value = QInputDialog::getDouble(
        this, tr("Importance"), tr("Importance (used by importance-aware composition and the lens, 0..1000):"),
        m_scene.segments[segments.front()].importance, 0.0, 1000.0, 2, &ok);
    if (!ok)
        return;
    for (std::size_t s : segments)
        m_scene.segments[s].importance = value;
    m_scene.touch();
    updateViews();
}

void MainWindow::editColour()
{
    const std::vector<std::size_t> segments = m_treeModel->segmentsUnder(currentItem());
    if (segments.empty())
        return;
    const glm::vec3 c = m_scene.segments[segments.front()].color;
    const QColor chosen = QColorDialog::getColor(QColor::fromRgbF(c.r, c.g, c.b), this, tr("Colour"));
    if (!chosen.isValid())
        return;
    for (std::size_t s : segments)
        m_scene.segments[s].color = {static_cast<float>(chosen.redF()), static_cast<float>(chosen.greenF()),
                                     static_cast<float>(chosen.blueF())};
    m_scene.touch();
    updateViews();
}

void MainWindow::editOpacity()
{
    const std::vector<std::size_t> segments = m_treeModel->segmentsUnder(currentItem());
    if (segments.empty())
        return;
    bool ok = false;
    const double value = QInputDialog::getDouble(this, tr("Opacity"), tr("Opacity per millimetre of path (0..1):"),
                                                 m_scene.segments[segments.front()].opacityPerMm, 0.0, 1.0, 3, &ok);
    if (!ok)
        return;
    for (std::size_t s : segments)
        m_scene.segments[s].opacityPerMm = value;
    m_scene.touch();
    updateViews();
}

void MainWindow::onCanvasClick(int segment)
{
    if (segment > 0 && isPinLabelId(static_cast<std::uint32_t>(segment)) && !m_quizPanel->active()) {
        // A pin's label: that pin in the Pins dock.
        findChild<QDockWidget*>("pinDock")->show();
        m_pinPanel->selectPin(static_cast<int>(static_cast<std::uint32_t>(segment) - kPinLabelIdBase));
        return;
    }
    if (m_quizPanel->active())
        m_quizPanel->segmentClicked(segment); // an answer, not a selection
    else if (m_lessonPanel->questionWaiting())
        m_lessonPanel->segmentClicked(segment); // a lesson's question, likewise
    else
        selectSegment(segment);
}

void MainWindow::onQuizActive(bool active)
{
    // During a quiz nothing on screen may name the structures: labels, hover captions, the tree
    // and its info text are off, and come back afterwards.
    if (active) {
        m_slicesBeforeQuiz = m_slices;
        m_slices.leaderLabels = {false, false, false}; // names would give the answers away
        syncSliceActions();
        m_viewArea->updateSlices();
        m_labelsBeforeQuiz = m_labelsAction->isChecked();
        m_labelsAction->setChecked(false);
        m_tree->setCurrentIndex({});
        m_info->setHtml(tr("<p><i>Quiz running: the names come back afterwards.</i></p>"));
    } else {
        m_labelsAction->setChecked(m_labelsBeforeQuiz);
        m_scene.selectedSegment = -1;
        m_scene.highlightedSegments.clear();
        m_scene.touch();
        updateViews();
        m_info->setHtml(tr("<p><i>Select a structure to read about it.</i></p>"));
        m_quizOnSlice = false;
        if (m_slicesBeforeQuiz) {
            const CtWindow window = m_slices.window;
            m_slices = *m_slicesBeforeQuiz;
            m_slices.window = window;
            m_slicesBeforeQuiz.reset();
            syncSliceActions();
            m_viewArea->applyLayout();
            m_viewArea->updateSlices();
        }
    }
    m_labelsAction->setEnabled(!active);
    m_sliceLeaderLabelsAction->setEnabled(!active);
    m_canvas->setHoverCaptionsEnabled(!active);
    for (const SliceOrientation o : kSliceOrientations)
        sliceView(o)->setHoverCaptionsEnabled(!active);
    m_anatomyDock->widget()->setEnabled(!active);
}

void MainWindow::selectSegment(int segment)
{
    if (segment <= 0 || static_cast<std::size_t>(segment) >= m_scene.segments.size())
        return;
    QStandardItem* item = m_treeModel->itemForLabel(m_scene.segments[static_cast<std::size_t>(segment)].labelValue);
    if (!item)
        return;
    QModelIndex index = m_treeProxy->mapFromSource(item->index());
    if (!index.isValid()) {
        // Filtered out by the search: clear it so that the selection can be shown.
        m_search->clear();
        index = m_treeProxy->mapFromSource(item->index());
    }
    m_tree->setCurrentIndex(index); // shows the info and highlights the segment
    m_tree->scrollTo(index);
}

void MainWindow::showInfo(const QModelIndex& proxyIndex)
{
    if (!proxyIndex.isValid()) {
        m_info->clear();
        m_scene.selectedSegment = -1;
        m_scene.highlightedSegments.clear();
        m_scene.touch();
        updateViews();
        return;
    }
    const QModelIndex index = m_treeProxy->mapToSource(proxyIndex);
    const QString title = index.data(Qt::DisplayRole).toString().toHtmlEscaped();
    const QString info = index.data(AnatomyTreeModel::kInfoRole).toString().toHtmlEscaped();
    // Other names in the caption language (what search finds the structure by).
    const QStringList synonyms = index.data(AnatomyTreeModel::kSynonymsRole).toStringList();
    const QString also = synonyms.isEmpty()
                             ? QString()
                             : QString("<p><i>%1</i></p>").arg(tr("Also: %1").arg(synonyms.join("; ").toHtmlEscaped()));
    m_info->setHtml(QString("<h3>%1</h3><p>%2</p>%3").arg(title, info, also));
    const QVariant label = index.data(AnatomyTreeModel::kLabelRole);
    m_scene.selectedSegment = label.isValid() ? m_scene.segmentOfLabel(label.toLongLong()) : -1;
    // A body system: its members are highlighted in the view (the unlabelled tissue is no member).
    m_scene.highlightedSegments.clear();
    if (!label.isValid())
        for (std::size_t segment : m_treeModel->segmentsUnder(m_treeModel->itemFromIndex(index)))
            if (segment > 0)
                m_scene.highlightedSegments.push_back(static_cast<int>(segment));
    m_scene.touch();
    updateViews();
}

} // namespace ves
