#pragma once
// The organ tree: groups (body systems) and labels of the anatomy description as a checkable,
// tri-state item model. Checking an item shows its segments, unchecking hides them.
#include <QStandardItemModel>

#include "core/Anatomy.hpp"
#include "core/Scene.hpp"

namespace ves {

class AnatomyTreeModel : public QStandardItemModel {
    Q_OBJECT
public:
    static constexpr int kLabelRole = Qt::UserRole + 1; // label value of a label item
    static constexpr int kInfoRole = Qt::UserRole + 2;  // description text

    AnatomyTreeModel(Scene& scene, QObject* parent = nullptr);
    void rebuild(const Anatomy& anatomy);
    // Item of the label with this value, or nullptr.
    QStandardItem* itemForLabel(std::int64_t labelValue) const;

signals:
    void sceneChanged();

private:
    void onItemChanged(QStandardItem* item);
    Scene& m_scene;
    bool m_building = false;
};

} // namespace ves
