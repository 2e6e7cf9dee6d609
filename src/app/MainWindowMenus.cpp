// MainWindow: the menu bar and its menus (File with recent data sets, View, Language); File > Open
// sample and Help are in MainWindowHelp.cpp.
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
#include "app/SegmentCaption.hpp"
#include "app/SliceView.hpp"
#include "core/io/DatasetCompanions.hpp"
#include "core/io/SessionFile.hpp"

namespace ves {

namespace {

constexpr int kMaxRecent = 8; // entries of File > Open recent

} // namespace

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open data set..."), QKeySequence::Open, this, &MainWindow::openDatasetDialog);
    open->setObjectName("openDatasetAction");
    open->setToolTip(tr("Open a CT (file or DICOM folder) with its label map and description"));
    m_recentMenu = file->addMenu(tr("Open &recent"));
    buildSampleMenu(file); // MainWindowHelp.cpp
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
    // Turned on by the user: say what the lens shows. Without a selection every organ is focus, so
    // where an organ lies in front the lens changes little until one behind it is selected.
    connect(m_lensAction, &QAction::triggered, this, [this](bool on) {
        if (!on)
            return;
        if (m_data && m_scene.selectedSegment > 0)
            statusBar()->showMessage(
                tr("Focus lens: %1 shows through what covers it. Drag inside the lens to move it, its rim to resize "
                   "it.")
                    .arg(segmentCaption(m_data.get(), m_scene, m_scene.selectedSegment, m_language)),
                10000);
        else
            statusBar()->showMessage(tr("Focus lens: organs and vessels show through skin, muscle and bone. Select a "
                                        "structure (click it or its label) to see it through the organs in front."),
                                     10000);
    });
    toolbar->addAction(m_lensAction);
    m_labelsAction = view->addAction(tr("&Labels"));
    m_labelsAction->setObjectName("labelsAction");
    m_labelsAction->setCheckable(true);
    m_labelsAction->setShortcut(QKeySequence(tr("Ctrl+T")));
    m_labelsAction->setToolTip(tr("Show names with leader lines (Ctrl+T)"));
    connect(m_labelsAction, &QAction::toggled, m_canvas, &SceneCanvas::setLabelsVisible);
    toolbar->addAction(m_labelsAction);
    buildInterfaceLanguageMenu(view);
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
    buildHelpMenu(); // MainWindowHelp.cpp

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
        // The language's own name beside it, so that a speaker finds it in any interface language.
        if (code == "sv")
            return tr("Swedish (Svenska)");
        if (code == "de")
            return tr("German (Deutsch)");
        return QString::fromStdString(code);
    };
    for (const std::string& code : m_data ? m_data->anatomy.languages() : std::vector<std::string>{""}) {
        QAction* a = m_languageMenu->addAction(name(code), this, [this, code] { setLanguage(code); });
        a->setData(QString::fromStdString(code));
        a->setCheckable(true);
        a->setChecked(code == m_language);
        group->addAction(a);
    }
}

void MainWindow::setLanguage(const std::string& language)
{
    m_language = language;
    QSettings().setValue("language", QString::fromStdString(language));
    QSettings().setValue("languageChosen", true); // no longer follows the interface language
    rebuildTree();
    m_canvas->setCaptionLanguage(m_language);
    for (const SliceOrientation o : kSliceOrientations)
        sliceView(o)->setCaptionLanguage(m_language);
    m_quizPanel->setLanguage(m_language);
    // Only the check mark moves: the menu's actions stay, since this runs inside one's triggered
    // signal (rebuilding the menu here deleted the sender while Qt still used it).
    for (QAction* a : m_languageMenu->actions())
        a->setChecked(a->data().toString().toStdString() == m_language);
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

} // namespace ves
