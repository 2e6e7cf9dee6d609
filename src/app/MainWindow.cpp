// MainWindow: the window, its docks and canvas; loading data sets and sessions, drag and drop,
// image export, messages. The menus and the anatomy dock are in MainWindowMenus.cpp and
// MainWindowAnatomy.cpp.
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
#include "app/CutPanel.hpp"
#include "app/LessonPanel.hpp"
#include "app/OpenDatasetDialog.hpp"
#include "app/PinPanel.hpp"
#include "app/QuizPanel.hpp"
#include "app/RenderSettingsPanel.hpp"
#include "app/SceneCanvas.hpp"
#include "app/SliceView.hpp"
#include "app/Translations.hpp"
#include "app/ViewArea.hpp"
#include "core/io/DatasetCompanions.hpp"
#include "core/io/SessionFile.hpp"

namespace ves {

QString MainWindow::describeSpec(const DatasetSpec& spec)
{
    return spec.phantom ? tr("Torso phantom") : QString::fromStdString(spec.ct.string());
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setWindowTitle(tr("Vesalius"));
    setAcceptDrops(true);
    m_canvas = new SceneCanvas(m_scene, this);
    m_canvas->setSlicePlanes(&m_slices);
    m_viewArea = new ViewArea(m_canvas, m_scene, m_slices, this);
    setCentralWidget(m_viewArea);
    buildAnatomyDock();
    m_settingsPanel = new RenderSettingsPanel(m_scene);
    m_settingsPanel->setObjectName("renderSettingsPanel");
    QDockWidget* settingsDock = addPanelDock(m_settingsPanel, tr("Rendering"), "renderSettingsDock");
    connect(m_settingsPanel, &RenderSettingsPanel::settingsChanged, m_canvas, qOverload<>(&QWidget::update));
    // Only what the student chose in the panel is remembered, not what a session brought.
    connect(m_settingsPanel, &RenderSettingsPanel::settingsChanged, this, &MainWindow::rememberRenderSettings);
    m_quizPanel = new QuizPanel(m_scene, m_noAnatomy);
    m_quizPanel->setObjectName("quizPanel");
    m_quizPanel->setVisiblePixelsProvider([this] { return m_canvas->visiblePixelCounts(); });
    QDockWidget* quizDock = addPanelDock(m_quizPanel, tr("Quiz"), "quizDock");
    connect(m_quizPanel, &QuizPanel::highlightSegment, this, [this](int segment) {
        // Highlight only: no tree selection and no info text, which would give the name away.
        m_scene.selectedSegment = segment;
        m_scene.highlightedSegments.clear();
        m_scene.touch();
        if (!m_quizOnSlice)
            m_canvas->revealSegment(segment); // framed and uncovered until it shows large enough
        updateViews();
    });
    // After the quiz a mistake in the review is a structure to read about: selected in the tree.
    connect(m_quizPanel, &QuizPanel::reviewSelected, this, &MainWindow::selectSegment);
    connect(m_quizPanel, &QuizPanel::quizActiveChanged, this, &MainWindow::onQuizActive);
    // Spaced repetition across runs: the quiz progress lives in the settings.
    if (const QString saved = QSettings().value(kQuizProgressKey).toString(); !saved.isEmpty()) {
        try {
            m_quizPanel->setLearningProgress(readQuizProgressJson(saved.toStdString(), "remembered quiz progress"));
        } catch (const std::exception& e) {
            statusBar()->showMessage(tr("Remembered quiz progress ignored: %1").arg(e.what()), 10000);
        }
    }
    connect(m_quizPanel, &QuizPanel::learningProgressChanged, this, [this] {
        QSettings().setValue(kQuizProgressKey,
                             QString::fromStdString(writeQuizProgressJson(m_quizPanel->learningProgress())));
    });
    connectQuizToSlices();
    m_cutPanel = new CutPanel(m_scene);
    m_cutPanel->setObjectName("cutPanel");
    QDockWidget* cutDock = addPanelDock(m_cutPanel, tr("Cuts"), "cutDock");
    connect(m_cutPanel, &CutPanel::cutsChanged, m_canvas, qOverload<>(&QWidget::update));
    buildMenus();
    buildEditMenu();
    buildSliceActions();
    addDockToggle(cutDock, tr("C&uts"), "cutsAction", QKeySequence(tr("Ctrl+Shift+X")),
                  tr("Cut the body open along a slice plane or crop it to a box (Ctrl+Shift+X)"));
    m_settingsDockAction = addDockToggle(settingsDock, tr("&Rendering settings"), {}, QKeySequence(tr("Ctrl+R")),
                                         tr("Shading, composition, importance weights and quality (Ctrl+R)"));
    buildLessonDock(); // MainWindowLessons.cpp
    buildPinDock();
    addDockToggle(quizDock, tr("&Quiz"), "quizAction", QKeySequence(tr("Ctrl+K")),
                  tr("Test yourself: name the highlighted structure, or find a named one (Ctrl+K)"));

    m_progress = new QProgressBar;
    m_progress->setRange(0, 0); // busy: the readers report no fraction
    m_progress->setMaximumWidth(200);
    m_progress->setVisible(false);
    statusBar()->addPermanentWidget(m_progress);
    m_loader = new DatasetLoader(this);
    connect(m_loader, &DatasetLoader::finished, this, &MainWindow::onLoadFinished);

    connect(m_canvas, &SceneCanvas::segmentClicked, this, &MainWindow::onCanvasClick);
    connect(m_canvas, &SceneCanvas::segmentAltClicked, this, &MainWindow::hideClicked);
    connect(m_canvas, &SceneCanvas::renderFailed, this,
            [this](const QString& message) { report(tr("Rendering failed"), message); });
    connect(m_canvas, &SceneCanvas::lensChanged, this, [this] {
        const QSignalBlocker block(m_lensAction);
        m_lensAction->setChecked(m_scene.lens.enabled);
        m_settingsPanel->refresh(); // the importance controls act while the lens is on
    });

    // A cut dragged by its handle in the 3D view: the panel shows the new position.
    connect(m_canvas, &SceneCanvas::cutsChanged, m_cutPanel, &CutPanel::refresh);

    QSettings settings;
    m_language = settings.value("language").toString().toStdString();
    if (!settings.value("languageChosen").toBool()) {
        // Never chosen on its own: the captions follow the interface language.
        const QString ui = currentInterfaceLanguage();
        m_language = ui == "en" ? std::string() : ui.toStdString();
    }
    m_labelsAction->setChecked(settings.value("labelsVisible", true).toBool());
    m_canvas->setLabelsVisible(m_labelsAction->isChecked());
    m_canvas->setCaptionLanguage(m_language);
    resize(1280, 800);
    restoreGeometry(settings.value("geometry").toByteArray());
    restoreState(settings.value("windowState").toByteArray());
}

QDockWidget* MainWindow::addPanelDock(QWidget* panel, const QString& title, const QString& name)
{
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(name);
    dock->setWidget(panel);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    dock->hide(); // opened from the View menu
    return dock;
}

QAction* MainWindow::addDockToggle(QDockWidget* dock, const QString& text, const QString& name,
                                   const QKeySequence& shortcut, const QString& toolTip)
{
    QAction* action = dock->toggleViewAction();
    action->setText(text);
    if (!name.isEmpty())
        action->setObjectName(name);
    action->setShortcut(shortcut);
    action->setToolTip(toolTip);
    m_viewMenu->addAction(action);
    return action;
}

MainWindow::~MainWindow() = default; // the loader waits for a load still running

void MainWindow::showDataset(Dataset dataset)
{
    m_quizPanel->stop(); // while the data its questions were drawn from is still shown
    m_lessonPanel->stop();
    m_data = std::make_unique<Dataset>(std::move(dataset));
    m_scene = makeInitialScene(*m_data);
    m_history.reset(visibilityOf(m_scene)); // nothing of the old data to undo
    resetPeeling();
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
    m_slices.crosshairMm.reset(); // the slices start at the centre of the new data
    m_viewArea->setData(m_data.get());
    for (const SliceOrientation o : kSliceOrientations)
        sliceView(o)->setCaptionLanguage(m_language);
    {
        const QSignalBlocker block(m_lensAction);
        m_lensAction->setChecked(m_scene.lens.enabled);
    }
    rebuildLanguageMenu();
    m_settingsPanel->refresh();
    m_cutPanel->setVolume(&m_data->ct.grid);
    m_quizPanel->setAnatomy(m_data->anatomy);
    m_quizPanel->setLanguage(m_language);
    m_lessonPanel->setDataAvailable(true);
    m_pinPanel->refresh(); // a new data set starts without pins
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
        saveSessionFile(m_scene, path.toStdString(), m_data ? &m_data->anatomy : nullptr, &m_slices,
                        &m_lessonPanel->ownLessons()); // the student's lessons travel with it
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
        std::vector<Lesson> lessons = m_lessonPanel->ownLessons();
        loadSessionFile(m_scene, path.toStdString(), diagnostics, m_data ? &m_data->anatomy : nullptr, &m_slices,
                        &lessons);
        m_lessonPanel->setOwnLessons(std::move(lessons));
        showReplacedScene();
        if (m_scene.selectedSegment > 0)
            selectSegment(m_scene.selectedSegment);
        updateViews();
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

void MainWindow::showReplacedScene()
{
    m_treeModel->refreshStates();
    m_settingsPanel->refresh();
    m_cutPanel->refresh();
    m_pinPanel->refresh();
    {
        const QSignalBlocker block(m_lensAction);
        m_lensAction->setChecked(m_scene.lens.enabled);
    }
    syncSliceActions();
    m_viewArea->applyLayout();
}

QImage MainWindow::exportImage(QSize sizePx)
{
    if (m_slices.layout == ViewLayout::Only3d)
        return m_canvas->renderImage(sizePx);
    return m_viewArea->renderImage(sizePx);
}

void MainWindow::updateViews()
{
    m_canvas->update();
    m_viewArea->updateSlices();
    if (m_historyTimer)
        m_historyTimer->start(); // the visibility after this event, for Undo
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

} // namespace ves
