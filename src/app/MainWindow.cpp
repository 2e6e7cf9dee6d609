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
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QStatusBar>
#include <QTextBrowser>
#include <QToolBar>
#include <QTreeView>
#include <QVBoxLayout>

#include "app/AnatomyTree.hpp"
#include "app/OpenDatasetDialog.hpp"
#include "app/QuizPanel.hpp"
#include "app/RenderSettingsPanel.hpp"
#include "app/SceneCanvas.hpp"
#include "core/io/DatasetCompanions.hpp"
#include "core/io/SessionFile.hpp"

namespace ves {

namespace {

constexpr int kMaxRecent = 8;

QString describeSpec(const DatasetSpec& spec)
{
    return spec.phantom ? QObject::tr("Torso phantom") : QString::fromStdString(spec.ct.string());
}

} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setWindowTitle(tr("Vesalius"));
    setAcceptDrops(true);
    m_canvas = new SceneCanvas(m_scene, this);
    setCentralWidget(m_canvas);
    buildAnatomyDock();
    m_settingsPanel = new RenderSettingsPanel(m_scene);
    m_settingsPanel->setObjectName("renderSettingsPanel");
    auto* settingsDock = new QDockWidget(tr("Rendering"), this);
    settingsDock->setObjectName("renderSettingsDock");
    settingsDock->setWidget(m_settingsPanel);
    addDockWidget(Qt::RightDockWidgetArea, settingsDock);
    settingsDock->hide(); // opened from the View menu
    connect(m_settingsPanel, &RenderSettingsPanel::settingsChanged, m_canvas, qOverload<>(&QWidget::update));
    // Only what the student chose in the panel is remembered, not what a session brought.
    connect(m_settingsPanel, &RenderSettingsPanel::settingsChanged, this, &MainWindow::rememberRenderSettings);
    m_quizPanel = new QuizPanel(m_scene, m_noAnatomy);
    m_quizPanel->setObjectName("quizPanel");
    m_quizPanel->setVisiblePixelsProvider([this] { return m_canvas->visiblePixelCounts(); });
    auto* quizDock = new QDockWidget(tr("Quiz"), this);
    quizDock->setObjectName("quizDock");
    quizDock->setWidget(m_quizPanel);
    addDockWidget(Qt::RightDockWidgetArea, quizDock);
    quizDock->hide(); // opened from the View menu
    connect(m_quizPanel, &QuizPanel::highlightSegment, this, [this](int segment) {
        // Highlight only: no tree selection and no info text, which would give the name away.
        m_scene.selectedSegment = segment;
        m_scene.highlightedSegments.clear();
        m_scene.touch();
        m_canvas->revealSegment(segment); // framed and uncovered until it shows large enough
        m_canvas->update();
    });
    // After the quiz a mistake in the review is a structure to read about: selected in the tree.
    connect(m_quizPanel, &QuizPanel::reviewSelected, this, &MainWindow::selectSegment);
    connect(m_quizPanel, &QuizPanel::quizActiveChanged, this, &MainWindow::onQuizActive);
    buildMenus();
    m_settingsDockAction = settingsDock->toggleViewAction();
    m_settingsDockAction->setText(tr("&Rendering settings"));
    m_settingsDockAction->setShortcut(QKeySequence(tr("Ctrl+R")));
    m_settingsDockAction->setToolTip(tr("Shading, composition, importance weights and quality (Ctrl+R)"));
    m_viewMenu->addAction(m_settingsDockAction);
    QAction* quizAction = quizDock->toggleViewAction();
    quizAction->setText(tr("&Quiz"));
    quizAction->setObjectName("quizAction");
    quizAction->setShortcut(QKeySequence(tr("Ctrl+K")));
    quizAction->setToolTip(tr("Test yourself: name the highlighted structure, or find a named one (Ctrl+K)"));
    m_viewMenu->addAction(quizAction);

    m_progress = new QProgressBar;
    m_progress->setRange(0, 0); // busy: the readers report no fraction
    m_progress->setMaximumWidth(200);
    m_progress->setVisible(false);
    statusBar()->addPermanentWidget(m_progress);
    m_loader = new DatasetLoader(this);
    connect(m_loader, &DatasetLoader::finished, this, &MainWindow::onLoadFinished);

    connect(m_canvas, &SceneCanvas::segmentClicked, this, &MainWindow::onCanvasClick);
    connect(m_canvas, &SceneCanvas::renderFailed, this,
            [this](const QString& message) { report(tr("Rendering failed"), message); });
    connect(m_canvas, &SceneCanvas::lensChanged, this, [this] {
        const QSignalBlocker block(m_lensAction);
        m_lensAction->setChecked(m_scene.lens.enabled);
        m_settingsPanel->refresh(); // the importance controls act while the lens is on
    });

    QSettings settings;
    m_language = settings.value("language").toString().toStdString();
    m_labelsAction->setChecked(settings.value("labelsVisible", true).toBool());
    m_canvas->setLabelsVisible(m_labelsAction->isChecked());
    m_canvas->setCaptionLanguage(m_language);
    resize(1280, 800);
    restoreGeometry(settings.value("geometry").toByteArray());
    restoreState(settings.value("windowState").toByteArray());
}

MainWindow::~MainWindow() = default; // the loader waits for a load still running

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

    m_info = new QTextBrowser;
    m_info->setObjectName("infoView");
    m_info->setHtml(tr("<p><i>Select a structure to read about it.</i></p>"));
    auto* top = new QWidget;
    auto* topLayout = new QVBoxLayout(top);
    topLayout->setContentsMargins(0, 0, 0, 0);
    topLayout->addWidget(m_search);
    topLayout->addWidget(m_tree);
    topLayout->addLayout(buttons);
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

    connect(m_treeModel, &AnatomyTreeModel::sceneChanged, m_canvas, qOverload<>(&QWidget::update));
    connect(m_tree->selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex& current) { showInfo(current); });
}

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open data set..."), QKeySequence::Open, this, &MainWindow::openDatasetDialog);
    open->setObjectName("openDatasetAction");
    open->setToolTip(tr("Open a CT (file or DICOM folder) with its label map and description"));
    m_recentMenu = file->addMenu(tr("Open &recent"));
    file->addAction(tr("Open the torso &phantom"), this, [this] {
        DatasetSpec spec;
        spec.phantom = true;
        openDataset(spec);
    });
    file->addSeparator();
    file->addAction(tr("Open &session..."), QKeySequence(tr("Ctrl+Shift+O")), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open session"), {}, tr("Sessions (*.json)"));
        if (!path.isEmpty())
            openSession(path);
    });
    file->addAction(tr("Save session &as..."), QKeySequence::Save, this, [this] {
        QString path = QFileDialog::getSaveFileName(this, tr("Save session"), {}, tr("Sessions (*.json)"));
        if (path.isEmpty())
            return;
        if (!path.endsWith(".json"))
            path += ".json";
        saveSession(path);
    });
    file->addAction(tr("&Export image..."), QKeySequence(tr("Ctrl+E")), this, [this] {
        bool ok = false;
        const QStringList sizes{tr("View size"), "1280x800", "1920x1080", "2560x1600", "3840x2160"};
        const QString choice = QInputDialog::getItem(this, tr("Export image"), tr("Size:"), sizes, 0, false, &ok);
        if (!ok)
            return;
        QString path = QFileDialog::getSaveFileName(this, tr("Export image"), "vesalius.png", tr("PNG images (*.png)"));
        if (path.isEmpty())
            return;
        QSize size;
        if (choice != sizes.first()) {
            const QStringList wh = choice.split('x');
            size = QSize(wh[0].toInt(), wh[1].toInt());
        }
        const QImage image = exportImage(size);
        if (image.isNull() || !image.save(path, "PNG"))
            report(tr("Export failed"), tr("Could not write %1.").arg(path));
        else
            statusBar()->showMessage(tr("Saved %1 (%2 x %3)").arg(path).arg(image.width()).arg(image.height()), 5000);
    });
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    rebuildRecentMenu();

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QToolBar* toolbar = addToolBar(tr("View"));
    toolbar->setObjectName("viewToolbar");
    const struct {
        StandardView view;
        const char* text;
        const char* key;
    } views[] = {{StandardView::Anterior, QT_TR_NOOP("&Front"), "Ctrl+1"},
                 {StandardView::Posterior, QT_TR_NOOP("&Back"), "Ctrl+2"},
                 {StandardView::Left, QT_TR_NOOP("&Left side"), "Ctrl+3"},
                 {StandardView::Right, QT_TR_NOOP("&Right side"), "Ctrl+4"},
                 {StandardView::Superior, QT_TR_NOOP("&Top"), "Ctrl+5"},
                 {StandardView::Inferior, QT_TR_NOOP("B&ottom"), "Ctrl+6"}};
    for (const auto& v : views) {
        QAction* a = view->addAction(tr(v.text), QKeySequence(QString(v.key)), this,
                                     [this, which = v.view] { showStandardView(which); });
        a->setToolTip(tr("Look at the body from this side (%1)").arg(v.key));
        toolbar->addAction(a);
    }
    QAction* reset = view->addAction(tr("Reset &view"), QKeySequence(tr("Home")), this,
                                     [this] { showStandardView(StandardView::Anterior); });
    reset->setToolTip(tr("Back to the front view, centred (Home)"));
    toolbar->addAction(reset);
    view->addSeparator();
    toolbar->addSeparator();
    m_lensAction = view->addAction(tr("Focus &lens"));
    m_lensAction->setObjectName("lensAction");
    m_lensAction->setCheckable(true);
    m_lensAction->setShortcut(QKeySequence(tr("Ctrl+L")));
    m_lensAction->setToolTip(tr("A lens that shows important structures through what covers them; drag inside to "
                                "move it, drag its rim or Ctrl+wheel to resize (Ctrl+L)"));
    connect(m_lensAction, &QAction::toggled, m_canvas, &SceneCanvas::setLensEnabled);
    toolbar->addAction(m_lensAction);
    m_labelsAction = view->addAction(tr("&Labels"));
    m_labelsAction->setObjectName("labelsAction");
    m_labelsAction->setCheckable(true);
    m_labelsAction->setShortcut(QKeySequence(tr("Ctrl+T")));
    m_labelsAction->setToolTip(tr("Show names with leader lines (Ctrl+T)"));
    connect(m_labelsAction, &QAction::toggled, m_canvas, &SceneCanvas::setLabelsVisible);
    toolbar->addAction(m_labelsAction);
    m_languageMenu = view->addMenu(tr("Caption &language"));
    m_showAbsentAction = view->addAction(tr("Show &absent structures"));
    m_showAbsentAction->setObjectName("showAbsentAction");
    m_showAbsentAction->setCheckable(true);
    m_showAbsentAction->setChecked(QSettings().value("showAbsentStructures", false).toBool());
    m_showAbsentAction->setToolTip(tr("Also list, greyed out, the structures the description names but this scan "
                                      "does not contain (e.g. the brain in an abdominal CT)"));
    connect(m_showAbsentAction, &QAction::toggled, this, &MainWindow::setShowAbsentStructures);
    view->addSeparator();
    m_viewMenu = view;

    // Keyboard access to the tree actions while the tree has focus.
    const auto treeKey = [this](const char* key, void (MainWindow::*slot)()) {
        auto* a = new QAction(this);
        a->setShortcut(QKeySequence(QString(key)));
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        connect(a, &QAction::triggered, this, slot);
        m_tree->addAction(a);
    };
    treeKey("S", &MainWindow::showCurrent);
    treeKey("F", &MainWindow::showMe);
    treeKey("H", &MainWindow::hideCurrent);
    treeKey("O", &MainWindow::hideOthers);
    treeKey("A", &MainWindow::showAll);
    auto* find = new QAction(this);
    find->setShortcut(QKeySequence::Find);
    connect(find, &QAction::triggered, this, [this] {
        m_search->setFocus();
        m_search->selectAll();
    });
    addAction(find);
}

void MainWindow::rebuildRecentMenu()
{
    m_recentMenu->clear();
    const QStringList recent = QSettings().value("recentDatasets").toStringList();
    for (const QString& entry : recent) {
        const DatasetSpec spec = decodeDatasetSpec(entry.toStdString());
        m_recentMenu->addAction(describeSpec(spec), this, [this, spec] { openDataset(spec); });
    }
    m_recentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::addRecent(const DatasetSpec& spec)
{
    QSettings settings;
    QStringList recent = settings.value("recentDatasets").toStringList();
    const QString entry = QString::fromStdString(encodeDatasetSpec(spec));
    recent.removeAll(entry);
    recent.prepend(entry);
    while (recent.size() > kMaxRecent)
        recent.removeLast();
    settings.setValue("recentDatasets", recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildLanguageMenu()
{
    m_languageMenu->clear();
    auto* group = new QActionGroup(m_languageMenu);
    const auto name = [](const std::string& code) -> QString {
        if (code.empty())
            return tr("English (default)");
        if (code == "la")
            return tr("Latin");
        if (code == "sv")
            return tr("Swedish");
        if (code == "de")
            return tr("German");
        return QString::fromStdString(code);
    };
    for (const std::string& code : m_data ? m_data->anatomy.languages() : std::vector<std::string>{""}) {
        QAction* a = m_languageMenu->addAction(name(code), this, [this, code] { setLanguage(code); });
        a->setCheckable(true);
        a->setChecked(code == m_language);
        group->addAction(a);
    }
}

void MainWindow::setLanguage(const std::string& language)
{
    m_language = language;
    QSettings().setValue("language", QString::fromStdString(language));
    rebuildTree();
    m_canvas->setCaptionLanguage(m_language);
    m_quizPanel->setLanguage(m_language);
    rebuildLanguageMenu();
}

void MainWindow::setShowAbsentStructures(bool show)
{
    QSettings().setValue("showAbsentStructures", show);
    if (m_showAbsentAction->isChecked() != show) {
        const QSignalBlocker block(m_showAbsentAction);
        m_showAbsentAction->setChecked(show);
    }
    rebuildTree();
}

bool MainWindow::showAbsentStructures() const
{
    return m_showAbsentAction->isChecked();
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

void MainWindow::showDataset(Dataset dataset)
{
    m_data = std::make_unique<Dataset>(std::move(dataset));
    m_scene = makeInitialScene(*m_data);
    restoreRenderSettings(); // the student's look on every data set; a session may override it
    const std::vector<std::string> languages = m_data->anatomy.languages();
    if (std::find(languages.begin(), languages.end(), m_language) == languages.end())
        m_language.clear();
    {
        // A new tree: nothing of the old one's search or expansion applies.
        const QSignalBlocker block(m_search);
        m_search->clear();
        m_treeProxy->setFilterFixedString({});
        m_searching = false;
    }
    m_treeModel->rebuild(m_data->anatomy, m_language, m_showAbsentAction->isChecked());
    m_tree->expandToDepth(0);
    m_info->setHtml(tr("<p><i>Select a structure to read about it.</i></p>"));
    m_canvas->setCaptionLanguage(m_language);
    m_canvas->setData(m_data.get());
    {
        const QSignalBlocker block(m_lensAction);
        m_lensAction->setChecked(m_scene.lens.enabled);
    }
    rebuildLanguageMenu();
    m_settingsPanel->refresh();
    m_quizPanel->setAnatomy(m_data->anatomy);
    m_quizPanel->setLanguage(m_language);
    setWindowTitle(tr("Vesalius - %1").arg(QString::fromStdString(m_data->name)));
    emit datasetShown();
}

void MainWindow::openDataset(const DatasetSpec& spec)
{
    if (!m_loader->start(spec)) {
        report(tr("Still loading"), tr("Another data set is being loaded; wait until it is done."), false);
        return;
    }
    m_progress->setVisible(true);
    statusBar()->showMessage(tr("Loading %1...").arg(describeSpec(spec)));
}

bool MainWindow::loading() const
{
    return m_loader->running();
}

void MainWindow::onLoadFinished(const LoadResult& result)
{
    m_progress->setVisible(false);
    if (!result.error.empty()) {
        statusBar()->showMessage(tr("Loading failed"), 5000);
        report(tr("Could not open the data"),
               QString::fromStdString(result.error) + tr("\n\nThe current data set is still open."));
        emit loadFinished(false);
        return;
    }
    showDataset(std::move(*result.dataset));
    addRecent(result.spec);
    statusBar()->showMessage(tr("Opened %1").arg(describeSpec(result.spec)), 5000);
    if (!result.warnings.empty()) {
        QString text;
        for (const std::string& w : result.warnings)
            text += QString::fromStdString(w) + "\n";
        report(tr("Warnings while loading"), text, false);
    }
    emit loadFinished(true);
}

void MainWindow::openDatasetDialog()
{
    OpenDatasetDialog dialog(this);
    if (dialog.exec() == QDialog::Accepted && dialog.hasCt())
        openDataset(dialog.spec());
}

void MainWindow::restoreRenderSettings()
{
    const QString remembered = QSettings().value(kRenderSettingsKey).toString();
    if (remembered.isEmpty())
        return; // nothing changed yet: the defaults
    try {
        Diagnostics ignored; // unknown keys: a later version's settings, the rest still applies
        m_scene.settings = readRenderSettingsJson(remembered.toStdString(), "remembered render settings", ignored);
    } catch (const std::exception& e) {
        // A damaged entry must not keep the window from opening: the defaults, and say so.
        statusBar()->showMessage(tr("Remembered render settings ignored: %1").arg(e.what()), 10000);
    }
}

void MainWindow::rememberRenderSettings()
{
    QSettings().setValue(kRenderSettingsKey, QString::fromStdString(writeRenderSettingsJson(m_scene.settings)));
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.isEmpty() || !urls.first().isLocalFile())
        return;
    const QString path = urls.first().toLocalFile();
    event->acceptProposedAction();
    if (path.endsWith(".json", Qt::CaseInsensitive))
        openSession(path);
    else
        openDataset(specWithCompanions(path.toStdString()));
}

bool MainWindow::saveSession(const QString& path)
{
    try {
        saveSessionFile(m_scene, path.toStdString(), m_data ? &m_data->anatomy : nullptr);
        statusBar()->showMessage(tr("Saved session %1").arg(path), 5000);
        return true;
    } catch (const std::exception& e) {
        report(tr("Could not save the session"), QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::openSession(const QString& path)
{
    try {
        Diagnostics diagnostics;
        // All or nothing; structures matched by name, so a session saved on other data applies.
        loadSessionFile(m_scene, path.toStdString(), diagnostics, m_data ? &m_data->anatomy : nullptr);
        m_treeModel->refreshStates();
        m_settingsPanel->refresh();
        {
            const QSignalBlocker block(m_lensAction);
            m_lensAction->setChecked(m_scene.lens.enabled);
        }
        if (m_scene.selectedSegment > 0)
            selectSegment(m_scene.selectedSegment);
        m_canvas->update();
        statusBar()->showMessage(tr("Opened session %1").arg(path), 5000);
        if (!diagnostics.warnings.empty()) {
            QString text;
            for (const std::string& w : diagnostics.warnings)
                text += QString::fromStdString(w) + "\n";
            report(tr("Warnings in the session"), text, false);
        }
        return true;
    } catch (const std::exception& e) {
        report(tr("Could not open the session"), QString::fromStdString(e.what()) + tr("\n\nNothing was changed."));
        return false;
    }
}

QImage MainWindow::exportImage(QSize sizePx)
{
    return m_canvas->renderImage(sizePx);
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    QSettings settings;
    settings.setValue("geometry", saveGeometry());
    settings.setValue("windowState", saveState());
    settings.setValue("labelsVisible", m_labelsAction->isChecked());
    QMainWindow::closeEvent(event);
}

void MainWindow::report(const QString& title, const QString& text, bool error)
{
    m_lastMessage = title + ": " + text;
    if (!m_dialogs)
        return;
    if (error)
        QMessageBox::critical(this, title, text);
    else
        QMessageBox::warning(this, title, text);
}

void MainWindow::showStandardView(StandardView view)
{
    if (!m_data)
        return;
    glm::dvec3 centre;
    double radius = 1.0;
    boundingSphere(m_data->ct.grid, centre, radius);
    m_canvas->animateTo(standardViewCamera(view, centre, radius, m_scene.camera.fovYDegrees));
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
    m_canvas->update();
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
    m_canvas->update();
}

void MainWindow::showMe()
{
    // The camera turns to the structure, or to the box around a system's members, in view.
    const std::vector<std::size_t> segments = m_treeModel->segmentsUnder(currentItem());
    if (!m_canvas->frameSegments(segments))
        statusBar()->showMessage(tr("Nothing of this is in the scan to show."), 4000);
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
    m_canvas->update();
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
    m_canvas->update();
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
    m_canvas->update();
}

void MainWindow::onCanvasClick(int segment)
{
    if (m_quizPanel->active())
        m_quizPanel->segmentClicked(segment); // an answer, not a selection
    else
        selectSegment(segment);
}

void MainWindow::onQuizActive(bool active)
{
    // During a quiz nothing on screen may name the structures: labels, hover captions, the tree
    // and its info text are off, and come back afterwards.
    if (active) {
        m_labelsBeforeQuiz = m_labelsAction->isChecked();
        m_labelsAction->setChecked(false);
        m_tree->setCurrentIndex({});
        m_info->setHtml(tr("<p><i>Quiz running: the names come back afterwards.</i></p>"));
    } else {
        m_labelsAction->setChecked(m_labelsBeforeQuiz);
        m_scene.selectedSegment = -1;
        m_scene.highlightedSegments.clear();
        m_scene.touch();
        m_canvas->update();
        m_info->setHtml(tr("<p><i>Select a structure to read about it.</i></p>"));
    }
    m_labelsAction->setEnabled(!active);
    m_canvas->setHoverCaptionsEnabled(!active);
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
        m_canvas->update();
        return;
    }
    const QModelIndex index = m_treeProxy->mapToSource(proxyIndex);
    const QString title = index.data(Qt::DisplayRole).toString().toHtmlEscaped();
    const QString info = index.data(AnatomyTreeModel::kInfoRole).toString().toHtmlEscaped();
    m_info->setHtml(QString("<h3>%1</h3><p>%2</p>").arg(title, info));
    const QVariant label = index.data(AnatomyTreeModel::kLabelRole);
    m_scene.selectedSegment = label.isValid() ? m_scene.segmentOfLabel(label.toLongLong()) : -1;
    // A body system: its members are highlighted in the view (the unlabelled tissue is no member).
    m_scene.highlightedSegments.clear();
    if (!label.isValid())
        for (std::size_t segment : m_treeModel->segmentsUnder(m_treeModel->itemFromIndex(index)))
            if (segment > 0)
                m_scene.highlightedSegments.push_back(static_cast<int>(segment));
    m_scene.touch();
    m_canvas->update();
}

} // namespace ves
