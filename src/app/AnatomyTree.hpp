#pragma once
// The organ tree: groups (body systems) and labels of the anatomy description as a checkable,
// tri-state item model. Checking an item shows its segments, unchecking hides them. Structures the
// description names but the label map lacks (no voxels: the brain in an abdominal CT) are left out
// unless asked for, and then shown greyed out, without a check box.
#include <vector>

#include <QStandardItemModel>

#include "core/model/Anatomy.hpp"
#include "core/model/Scene.hpp"

namespace ves {

class AnatomyTreeModel : public QStandardItemModel {
    Q_OBJECT
public:
    static constexpr int kLabelRole = Qt::UserRole + 1;  // label value of a label item
    static constexpr int kInfoRole = Qt::UserRole + 2;   // description text
    static constexpr int kSearchRole = Qt::UserRole + 3; // every caption, synonym and name, lower case
    // Identity of an item that survives rebuilds in another language or with absent structures
    // shown: "label:ID" for a label, "group:I/J/..." (indices in the description) for a group,
    // "unlabelled" for the unlabelled tissue.
    static constexpr int kKeyRole = Qt::UserRole + 4;
    // Synonyms of a label in the caption language (QStringList; the English ones where it has none).
    static constexpr int kSynonymsRole = Qt::UserRole + 5;

    AnatomyTreeModel(Scene& scene, QObject* parent = nullptr);
    // Builds the tree from the description, captions and info in `language` ("" = default).
    // `showAbsent` lists the structures absent from the label map too (greyed out), and the groups
    // holding only such structures.
    void rebuild(const Anatomy& anatomy, const std::string& language = "", bool showAbsent = false);
    // Item with this kKeyRole value, or nullptr.
    QStandardItem* itemForKey(const QString& key) const;
    // Item of the label with this value, or nullptr.
    QStandardItem* itemForLabel(std::int64_t labelValue) const;
    // Dense segment indices of the label items at or under `item` (the item itself if a label).
    std::vector<std::size_t> segmentsUnder(const QStandardItem* item) const;
    // Sets the visibility of every segment at or under `item`; updates check boxes and fonts.
    void setVisibility(const QStandardItem* item, SegmentVisibility visibility);
    // Re-reads check states and fonts from the scene (after changes made elsewhere).
    void refreshStates();

signals:
    void sceneChanged();

private:
    void onItemChanged(QStandardItem* item);
    void settleGroups();
    void styleLabelItem(QStandardItem* item);
    Scene& m_scene;
    bool m_building = false;
};

} // namespace ves
