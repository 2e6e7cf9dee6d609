#include "app/AnatomyTree.hpp"

#include <functional>

namespace ves {

AnatomyTreeModel::AnatomyTreeModel(Scene& scene, QObject* parent) : QStandardItemModel(parent), m_scene(scene)
{
    connect(this, &QStandardItemModel::itemChanged, this, &AnatomyTreeModel::onItemChanged);
}

void AnatomyTreeModel::rebuild(const Anatomy& anatomy)
{
    m_building = true;
    clear();
    setHorizontalHeaderLabels({tr("Structure")});
    const std::function<void(QStandardItem*, const AnatomyGroup&)> addGroup = [&](QStandardItem* parent,
                                                                                  const AnatomyGroup& group) {
        for (const AnatomyGroup& child : group.groups) {
            auto* item = new QStandardItem(QString::fromStdString(localized(child.name, "")));
            item->setData(QString::fromStdString(localized(child.info, "")), kInfoRole);
            item->setCheckable(true);
            item->setAutoTristate(true);
            item->setEditable(false);
            parent->appendRow(item);
            addGroup(item, child);
        }
        for (const AnatomyLabel& label : group.labels) {
            auto* item = new QStandardItem(QString::fromStdString(localized(label.caption, "")));
            item->setData(QVariant::fromValue<qlonglong>(label.id), kLabelRole);
            item->setData(QString::fromStdString(localized(label.info, "")), kInfoRole);
            item->setCheckable(true);
            item->setEditable(false);
            const int segment = m_scene.segmentOfLabel(label.id);
            const bool visible = segment > 0 && m_scene.segments[static_cast<std::size_t>(segment)].visibility !=
                                                    SegmentVisibility::Hidden;
            item->setCheckState(visible ? Qt::Checked : Qt::Unchecked);
            if (label.empty) {
                item->setEnabled(false);
                item->setToolTip(tr("Not present in this label map"));
            }
            if (label.color) {
                QPixmap swatch(12, 12);
                swatch.fill(QColor::fromRgbF(label.color->r, label.color->g, label.color->b));
                item->setIcon(QIcon(swatch));
            }
            parent->appendRow(item);
        }
    };
    addGroup(invisibleRootItem(), anatomy.root);
    // Groups start in the state their labels imply (auto-tristate only updates on changes).
    const std::function<Qt::CheckState(QStandardItem*)> settle = [&](QStandardItem* item) -> Qt::CheckState {
        if (!item->hasChildren())
            return item->checkState();
        int checked = 0, unchecked = 0;
        for (int r = 0; r < item->rowCount(); ++r) {
            const Qt::CheckState s = settle(item->child(r));
            checked += s == Qt::Checked;
            unchecked += s == Qt::Unchecked;
        }
        const Qt::CheckState state = unchecked == 0                                  ? Qt::Checked
                                     : checked == 0 && unchecked == item->rowCount() ? Qt::Unchecked
                                                                                     : Qt::PartiallyChecked;
        item->setCheckState(state);
        return state;
    };
    for (int r = 0; r < invisibleRootItem()->rowCount(); ++r)
        settle(invisibleRootItem()->child(r));
    m_building = false;
}

QStandardItem* AnatomyTreeModel::itemForLabel(std::int64_t labelValue) const
{
    const QModelIndexList hits = match(index(0, 0), kLabelRole, QVariant::fromValue<qlonglong>(labelValue), 1,
                                       Qt::MatchExactly | Qt::MatchRecursive);
    return hits.isEmpty() ? nullptr : itemFromIndex(hits.first());
}

void AnatomyTreeModel::onItemChanged(QStandardItem* item)
{
    if (m_building || !item->data(kLabelRole).isValid())
        return;
    const int segment = m_scene.segmentOfLabel(item->data(kLabelRole).toLongLong());
    if (segment <= 0)
        return;
    SegmentState& state = m_scene.segments[static_cast<std::size_t>(segment)];
    const SegmentVisibility wanted = item->checkState() == Qt::Unchecked             ? SegmentVisibility::Hidden
                                     : state.visibility == SegmentVisibility::Hidden ? SegmentVisibility::Visible
                                                                                     : state.visibility;
    if (wanted == state.visibility)
        return;
    state.visibility = wanted;
    m_scene.touch();
    emit sceneChanged();
}

} // namespace ves
