#include "app/MainWindow.hpp"

#include <QApplication>
#include <QDockWidget>
#include <QHeaderView>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QTextBrowser>
#include <QTreeView>

#include "app/AnatomyTree.hpp"
#include "app/SceneCanvas.hpp"

namespace ves {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setWindowTitle(tr("Vesalius"));
    m_canvas = new SceneCanvas(m_scene, this);
    setCentralWidget(m_canvas);

    m_treeModel = new AnatomyTreeModel(m_scene, this);
    m_tree = new QTreeView;
    m_tree->setModel(m_treeModel);
    m_tree->setHeaderHidden(true);
    m_tree->setUniformRowHeights(true);
    m_info = new QTextBrowser;
    m_info->setHtml(tr("<p><i>Select a structure to read about it.</i></p>"));
    auto* splitter = new QSplitter(Qt::Vertical);
    splitter->addWidget(m_tree);
    splitter->addWidget(m_info);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 1);
    auto* dock = new QDockWidget(tr("Anatomy"), this);
    dock->setObjectName("anatomyDock");
    dock->setWidget(splitter);
    dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    addDockWidget(Qt::LeftDockWidgetArea, dock);

    connect(m_treeModel, &AnatomyTreeModel::sceneChanged, m_canvas, qOverload<>(&QWidget::update));
    connect(m_tree->selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex& current) { showInfo(current); });
    connect(m_canvas, &SceneCanvas::segmentClicked, this, &MainWindow::selectSegment);
    connect(m_canvas, &SceneCanvas::renderFailed, this,
            [this](const QString& message) { QMessageBox::critical(this, tr("Rendering failed"), message); });

    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Quit"), QKeySequence::Quit, qApp, &QApplication::quit);
    resize(1280, 800);
}

MainWindow::~MainWindow() = default;

void MainWindow::showDataset(Dataset dataset)
{
    m_data = std::make_unique<Dataset>(std::move(dataset));
    m_scene = makeInitialScene(*m_data);
    m_treeModel->rebuild(m_data->anatomy);
    m_tree->expandToDepth(0);
    m_canvas->setData(m_data.get());
    setWindowTitle(tr("Vesalius - %1").arg(QString::fromStdString(m_data->name)));
}

void MainWindow::selectSegment(int segment)
{
    if (segment <= 0 || static_cast<std::size_t>(segment) >= m_scene.segments.size())
        return;
    QStandardItem* item = m_treeModel->itemForLabel(m_scene.segments[static_cast<std::size_t>(segment)].labelValue);
    if (!item)
        return;
    const QModelIndex index = item->index();
    m_tree->setCurrentIndex(index); // shows the info and highlights the segment
    m_tree->scrollTo(index);
}

void MainWindow::showInfo(const QModelIndex& index)
{
    if (!index.isValid()) {
        m_info->clear();
        return;
    }
    const QString title = index.data(Qt::DisplayRole).toString().toHtmlEscaped();
    const QString info = index.data(AnatomyTreeModel::kInfoRole).toString().toHtmlEscaped();
    m_info->setHtml(QString("<h3>%1</h3><p>%2</p>").arg(title, info));
    const QVariant label = index.data(AnatomyTreeModel::kLabelRole);
    m_scene.selectedSegment = label.isValid() ? m_scene.segmentOfLabel(label.toLongLong()) : -1;
    m_scene.touch();
    m_canvas->update();
}

} // namespace ves
