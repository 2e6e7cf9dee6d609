#pragma once
// The Pins dock (issue 17, item 4): the scene's pins, numbered as in the view, with the structure
// each sits on and its note, edited in place; Remove and Remove all. Pins are placed in the view
// (Shift + click, MainWindow). The panel edits Scene::pins and says so with pinsChanged(); the
// window repaints. refresh() after the pins changed elsewhere (placed, a session opened).
#include <functional>

#include <QString>
#include <QWidget>

#include "core/model/Scene.hpp"

class QLabel;
class QPushButton;
class QTableWidget;

namespace ves {

class PinPanel : public QWidget {
    Q_OBJECT
public:
    // The name shown for the structure of label value `labelValue` ("" for none).
    using StructureName = std::function<QString(std::int64_t labelValue)>;

    explicit PinPanel(Scene& scene, QWidget* parent = nullptr);
    void setStructureName(StructureName name) { m_name = std::move(name); }

    void refresh();
    // Selects pin `index` (from 0) in the list; with `editNote`, starts editing its note.
    void selectPin(int index, bool editNote = false);
    QTableWidget* table() const { return m_table; }

    // As the buttons do: removes the selected pins, or all; the others are numbered again.
    void removeSelected();
    void removeAll();

signals:
    void pinsChanged();

private:
    void onCellChanged(int row, int column);

    Scene& m_scene;
    StructureName m_name;
    QTableWidget* m_table = nullptr;
    QLabel* m_hint = nullptr;
    QPushButton* m_remove = nullptr;
    QPushButton* m_removeAll = nullptr;
    bool m_filling = false;
};

} // namespace ves
