#pragma once
// The main window: the canvas in the centre, the organ tree with the info text in a dock.
#include <memory>

#include <QMainWindow>

#include "core/Dataset.hpp"
#include "core/Scene.hpp"

class QTreeView;
class QTextBrowser;

namespace ves {

class AnatomyTreeModel;
class SceneCanvas;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Shows a loaded data set; the window owns it from now on.
    void showDataset(Dataset dataset);

    Scene& scene() { return m_scene; }
    SceneCanvas* canvas() const { return m_canvas; }
    AnatomyTreeModel* treeModel() const { return m_treeModel; }
    QTreeView* treeView() const { return m_tree; }
    // Selects a segment (dense index) in the tree, scrolled into view, and highlights it.
    void selectSegment(int segment);

private:
    void showInfo(const QModelIndex& index);

    Scene m_scene;
    std::unique_ptr<Dataset> m_data;
    SceneCanvas* m_canvas = nullptr;
    AnatomyTreeModel* m_treeModel = nullptr;
    QTreeView* m_tree = nullptr;
    QTextBrowser* m_info = nullptr;
};

} // namespace ves
