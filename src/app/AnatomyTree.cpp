#include "app/AnatomyTree.hpp"

#include <algorithm>
#include <functional>
#include <optional>

namespace ves {

AnatomyTreeModel::AnatomyTreeModel(Scene& scene, QObject* parent) : QStandardItemModel(parent), m_scene(scene)
{
    connect(this, &QStandardItemModel::itemChanged, this, &AnatomyTreeModel::onItemChanged);
}

namespace {

QString searchText(const LocalizedText& names, const std::vector<std::string>& synonyms = {})
{
    QStringList all;
    for (const auto& [language, text] : names)
        all << QString::fromStdString(text);
    for (const std::string& synonym : synonyms)
        all << QString::fromStdString(synonym);
    return all.join('\n').toLower();
}

// Whether the group holds a structure with voxels in the label map, at any depth.
bool holdsPresentLabel(const AnatomyGroup& group)
{
    return std::any_of(group.labels.begin(), group.labels.end(), [](const AnatomyLabel& l) { return !l.empty; }) ||
           std::any_of(group.groups.begin(), group.groups.end(), holdsPresentLabel);
}

} // namespace

void AnatomyTreeModel::rebuild(const Anatomy& anatomy, const std::string& language, bool showAbsent)
{
    m_building = true;
    clear();
    setHorizontalHeaderLabels({tr("Structure")});
    const QString absentTip = tr("Not in this scan: the description names it, but the label map has no voxel of it");
    const std::function<void(QStandardItem*, const AnatomyGroup&, const QString&)> addGroup =
        [&](QStandardItem* parent, const AnatomyGroup& group, const QString& path) {
            for (std::size_t g = 0; g < group.groups.size(); ++g) {
                const AnatomyGroup& child = group.groups[g];
                const bool present = holdsPresentLabel(child);
                if (!present && !showAbsent)
                    continue;
                const QString childPath = path + (path.isEmpty() ? "" : "/") + QString::number(g);
                auto* item = new QStandardItem(QString::fromStdString(localized(child.name, language)));
                item->setData(QString::fromStdString(localized(child.info, language)), kInfoRole);
                item->setData(searchText(child.name), kSearchRole);
                item->setData("group:" + childPath, kKeyRole);
                item->setCheckable(present);
                item->setAutoTristate(present);
                item->setEditable(false);
                if (!present) {
                    item->setEnabled(false);
                    item->setToolTip(absentTip);
                }
                parent->appendRow(item);
                addGroup(item, child, childPath);
            }
            for (const AnatomyLabel& label : group.labels) {
                if (label.empty && !showAbsent)
                    continue;
                auto* item = new QStandardItem(QString::fromStdString(localized(label.caption, language)));
                item->setData(QVariant::fromValue<qlonglong>(label.id), kLabelRole);
                item->setData(QString::fromStdString(localized(label.info, language)), kInfoRole);
                item->setData(searchText(label.caption, label.allSynonyms()), kSearchRole);
                QStringList synonyms;
                for (const std::string& s : localized(label.synonyms, language))
                    synonyms << QString::fromStdString(s);
                item->setData(synonyms, kSynonymsRole);
                item->setData("label:" + QString::number(label.id), kKeyRole);
                item->setEditable(false);
                const int segment = m_scene.segmentOfLabel(label.id);
                if (label.empty || segment < 0) {
                    // Greyed out, nothing to tick: there is nothing of it to show.
                    item->setEnabled(false);
                    item->setToolTip(absentTip);
                } else {
                    item->setCheckable(true);
                    const bool visible =
                        m_scene.segments[static_cast<std::size_t>(segment)].visibility != SegmentVisibility::Hidden;
                    item->setCheckState(visible ? Qt::Checked : Qt::Unchecked);
                }
                if (label.color) {
                    QPixmap swatch(12, 12);
                    swatch.fill(QColor::fromRgbF(label.color->r, label.color->g, label.color->b));
                    item->setIcon(QIcon(swatch));
                }
                styleLabelItem(item);
                parent->appendRow(item);
            }
        };
    addGroup(invisibleRootItem(), anatomy.root, {});
    if (m_scene.segmented && !m_scene.segments.empty()) {
        // The voxels the label map leaves unnamed (segment 0): skin, fat, muscle and bone the
        // segmentation does not cover. Context, ghosted by default; listed so it can be hidden.
        auto* item = new QStandardItem(tr("Unlabelled tissue"));
        item->setData(QVariant::fromValue<qlonglong>(m_scene.segments[0].labelValue), kLabelRole);
        item->setData(tr("Tissue without a label in the segmentation: skin, fat, muscle and bone the label map "
                         "does not name. Shown faintly (ghosted) as context for the labelled organs."),
                      kInfoRole);
        item->setData(QString("unlabelled tissue context other"), kSearchRole);
        item->setData(QString("unlabelled"), kKeyRole);
        item->setCheckable(true);
        item->setEditable(false);
        item->setCheckState(m_scene.segments[0].visibility != SegmentVisibility::Hidden ? Qt::Checked : Qt::Unchecked);
        styleLabelItem(item);
        invisibleRootItem()->appendRow(item);
    }
    settleGroups();
    m_building = false;
}

void AnatomyTreeModel::settleGroups()
{
    const bool wasBuilding = m_building;
    m_building = true;
    // Groups start in the state their labels imply (auto-tristate only updates on changes). Items
    // without a check box (absent structures, groups of only those) count for nothing.
    const std::function<std::optional<Qt::CheckState>(QStandardItem*)> settle =
        [&](QStandardItem* item) -> std::optional<Qt::CheckState> {
        if (!item->isCheckable()) {
            for (int r = 0; r < item->rowCount(); ++r)
                settle(item->child(r));
            return std::nullopt;
        }
        if (!item->hasChildren())
            return item->checkState();
        int checked = 0, unchecked = 0, counted = 0;
        for (int r = 0; r < item->rowCount(); ++r) {
            const std::optional<Qt::CheckState> s = settle(item->child(r));
            if (!s)
                continue;
            ++counted;
            checked += *s == Qt::Checked;
            unchecked += *s == Qt::Unchecked;
        }
        const Qt::CheckState state = unchecked == 0                         ? Qt::Checked
                                     : checked == 0 && unchecked == counted ? Qt::Unchecked
                                                                            : Qt::PartiallyChecked;
        item->setCheckState(state);
        return state;
    };
    for (int r = 0; r < invisibleRootItem()->rowCount(); ++r)
        settle(invisibleRootItem()->child(r));
    m_building = wasBuilding;
}

void AnatomyTreeModel::styleLabelItem(QStandardItem* item)
{
    // Ghosted structures read as context: italic, with the state in the tooltip.
    const int segment = m_scene.segmentOfLabel(item->data(kLabelRole).toLongLong());
    if (segment < 0 || !item->isEnabled())
        return;
    const SegmentVisibility v = m_scene.segments[static_cast<std::size_t>(segment)].visibility;
    QFont font = item->font();
    font.setItalic(v == SegmentVisibility::Ghosted);
    item->setFont(font);
    item->setForeground(v == SegmentVisibility::Ghosted ? QBrush(QColor(128, 128, 128)) : QBrush());
    item->setToolTip(v == SegmentVisibility::Ghosted  ? tr("Ghosted (faint context)")
                     : v == SegmentVisibility::Hidden ? tr("Hidden")
                                                      : tr("Visible"));
}

std::vector<std::size_t> AnatomyTreeModel::segmentsUnder(const QStandardItem* item) const
{
    std::vector<std::size_t> out;
    if (!item)
        return out;
    if (item->data(kLabelRole).isValid()) {
        const int segment = m_scene.segmentOfLabel(item->data(kLabelRole).toLongLong());
        if (segment >= 0)
            out.push_back(static_cast<std::size_t>(segment));
    }
    for (int r = 0; r < item->rowCount(); ++r) {
        const std::vector<std::size_t> child = segmentsUnder(item->child(r));
        out.insert(out.end(), child.begin(), child.end());
    }
    return out;
}

void AnatomyTreeModel::setVisibility(const QStandardItem* item, SegmentVisibility visibility)
{
    for (std::size_t segment : segmentsUnder(item))
        m_scene.segments[segment].visibility = visibility;
    m_scene.touch();
    refreshStates();
    emit sceneChanged();
}

void AnatomyTreeModel::refreshStates()
{
    m_building = true;
    const std::function<void(QStandardItem*)> visit = [&](QStandardItem* item) {
        if (item->data(kLabelRole).isValid() && item->isCheckable()) {
            const int segment = m_scene.segmentOfLabel(item->data(kLabelRole).toLongLong());
            if (segment >= 0) {
                const bool visible =
                    m_scene.segments[static_cast<std::size_t>(segment)].visibility != SegmentVisibility::Hidden;
                item->setCheckState(visible ? Qt::Checked : Qt::Unchecked);
                styleLabelItem(item);
            }
        }
        for (int r = 0; r < item->rowCount(); ++r)
            visit(item->child(r));
    };
    visit(invisibleRootItem());
    settleGroups();
    m_building = false;
}

QStandardItem* AnatomyTreeModel::itemForLabel(std::int64_t labelValue) const
{
    const QModelIndexList hits = match(index(0, 0), kLabelRole, QVariant::fromValue<qlonglong>(labelValue), 1,
                                       Qt::MatchExactly | Qt::MatchRecursive);
    return hits.isEmpty() ? nullptr : itemFromIndex(hits.first());
}

QStandardItem* AnatomyTreeModel::itemForKey(const QString& key) const
{
    if (key.isEmpty())
        return nullptr;
    const QModelIndexList hits = match(index(0, 0), kKeyRole, key, 1, Qt::MatchExactly | Qt::MatchRecursive);
    return hits.isEmpty() ? nullptr : itemFromIndex(hits.first());
}

void AnatomyTreeModel::onItemChanged(QStandardItem* item)
{
    if (m_building || !item->data(kLabelRole).isValid() || !item->isCheckable())
        return;
    const int segment = m_scene.segmentOfLabel(item->data(kLabelRole).toLongLong());
    if (segment < 0)
        return;
    SegmentState& state = m_scene.segments[static_cast<std::size_t>(segment)];
    // Ticking brings a structure back visible; the unlabelled context comes back as context.
    const SegmentVisibility shown = segment == 0 ? SegmentVisibility::Ghosted : SegmentVisibility::Visible;
    const SegmentVisibility wanted = item->checkState() == Qt::Unchecked             ? SegmentVisibility::Hidden
                                     : state.visibility == SegmentVisibility::Hidden ? shown
                                                                                     : state.visibility;
    if (wanted == state.visibility)
        return;
    state.visibility = wanted;
    m_building = true;
    styleLabelItem(item);
    m_building = false;
    m_scene.touch();
    emit sceneChanged();
}

} // namespace ves
