#include "app/PinPanel.hpp"

#include <algorithm>
#include <set>

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace ves {

namespace {

constexpr int kNumberColumn = 0, kStructureColumn = 1, kNoteColumn = 2;

// `text` cut to at most `maxBytes` bytes of UTF-8 without splitting a character.
std::string utf8Cut(const QString& text, std::size_t maxBytes)
{
    std::string s = text.toStdString();
    if (s.size() <= maxBytes)
        return s;
    std::size_t end = maxBytes;
    while (end > 0 && (static_cast<unsigned char>(s[end]) & 0xC0) == 0x80)
        --end; // s[end] starts a character: cut before it
    return s.substr(0, end);
}

} // namespace

PinPanel::PinPanel(Scene& scene, QWidget* parent) : QWidget(parent), m_scene(scene)
{
    setObjectName("pinPanel");
    m_hint = new QLabel(tr("Shift + click a surface in the view to place a numbered pin, then type its note here. "
                           "Pins are saved with the session and shown in exported images."));
    m_hint->setObjectName("pinHint");
    m_hint->setWordWrap(true);
    m_hint->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    m_table = new QTableWidget(0, 3);
    m_table->setObjectName("pinTable");
    m_table->setHorizontalHeaderLabels({tr("Pin"), tr("On"), tr("Note")});
    m_table->verticalHeader()->setVisible(false);
    m_table->horizontalHeader()->setSectionResizeMode(kNumberColumn, QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(kStructureColumn, QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                             QAbstractItemView::AnyKeyPressed);
    m_table->setToolTip(tr("Double-click a note to edit it"));
    connect(m_table, &QTableWidget::cellChanged, this, &PinPanel::onCellChanged);
    m_remove = new QPushButton(tr("&Remove"));
    m_remove->setObjectName("pinRemove");
    m_remove->setToolTip(tr("Remove the selected pins (Delete)"));
    m_remove->setShortcut(QKeySequence::Delete);
    connect(m_remove, &QPushButton::clicked, this, &PinPanel::removeSelected);
    m_removeAll = new QPushButton(tr("Remove &all"));
    m_removeAll->setObjectName("pinRemoveAll");
    m_removeAll->setToolTip(tr("Remove every pin"));
    connect(m_removeAll, &QPushButton::clicked, this, &PinPanel::removeAll);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_remove);
    buttons->addWidget(m_removeAll);
    buttons->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_hint);
    layout->addWidget(m_table, 1);
    layout->addLayout(buttons);
    refresh();
}

void PinPanel::refresh()
{
    m_filling = true;
    m_table->setRowCount(static_cast<int>(m_scene.pins.size()));
    for (std::size_t i = 0; i < m_scene.pins.size(); ++i) {
        const Pin& pin = m_scene.pins[i];
        const int row = static_cast<int>(i);
        auto* number = new QTableWidgetItem(QString::number(i + 1));
        number->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
        auto* on = new QTableWidgetItem(m_name ? m_name(pin.labelValue) : QString());
        on->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
        auto* note = new QTableWidgetItem(QString::fromStdString(pin.note));
        note->setToolTip(QString::fromStdString(pin.note));
        m_table->setItem(row, kNumberColumn, number);
        m_table->setItem(row, kStructureColumn, on);
        m_table->setItem(row, kNoteColumn, note);
    }
    m_filling = false;
    m_removeAll->setEnabled(!m_scene.pins.empty());
    m_remove->setEnabled(!m_scene.pins.empty());
}

void PinPanel::selectPin(int index, bool editNote)
{
    if (index < 0 || index >= m_table->rowCount())
        return;
    m_table->selectRow(index);
    m_table->scrollToItem(m_table->item(index, kNoteColumn));
    if (editNote) {
        m_table->setCurrentCell(index, kNoteColumn);
        m_table->editItem(m_table->item(index, kNoteColumn));
    }
}

void PinPanel::onCellChanged(int row, int column)
{
    if (m_filling || column != kNoteColumn || row < 0 || static_cast<std::size_t>(row) >= m_scene.pins.size())
        return;
    QTableWidgetItem* item = m_table->item(row, column);
    const std::string note = utf8Cut(item->text().simplified(), kMaxPinNoteBytes);
    Pin& pin = m_scene.pins[static_cast<std::size_t>(row)];
    if (note == pin.note)
        return;
    pin.note = note;
    m_scene.touch(); // the label's caption changes
    if (item->text().toStdString() != note) {
        m_filling = true;
        item->setText(QString::fromStdString(note)); // as stored: one line, within the limit
        m_filling = false;
    }
    emit pinsChanged();
}

void PinPanel::removeSelected()
{
    std::set<int, std::greater<>> rows;
    for (const QModelIndex& index : m_table->selectionModel()->selectedRows())
        rows.insert(index.row());
    if (rows.empty() && m_table->currentRow() >= 0)
        rows.insert(m_table->currentRow());
    if (rows.empty())
        return;
    for (const int row : rows) // from the last, so the indices stay valid
        if (static_cast<std::size_t>(row) < m_scene.pins.size())
            m_scene.pins.erase(m_scene.pins.begin() + row);
    m_scene.touch();
    refresh();
    emit pinsChanged();
}

void PinPanel::removeAll()
{
    if (m_scene.pins.empty())
        return;
    m_scene.pins.clear();
    m_scene.touch();
    refresh();
    emit pinsChanged();
}

} // namespace ves
