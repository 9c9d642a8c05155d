#include "gui/models/sensortablemodel.h"

#include <QBrush>
#include <QColor>

namespace ts::gui {

SensorTableModel::SensorTableModel(const SensorStore& store, const HouseModel& house, QObject* parent)
    : QAbstractTableModel(parent), m_store(store), m_house(house)
{
    rebuild();
    connect(&m_store, &SensorStore::sensorChanged, this, [this](int id) { onChanged(id); });
    connect(&m_store, &SensorStore::sensorsRedefined, this, [this] {
        beginResetModel();
        rebuild();
        endResetModel();
    });
}

void SensorTableModel::rebuild()
{
    m_ids = m_store.ids();
}

void SensorTableModel::onChanged(int id)
{
    const int row = static_cast<int>(m_ids.indexOf(id));
    if (row >= 0)
        emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
}

int SensorTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_ids.size());
}

int SensorTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QString SensorTableModel::locationName(int id) const
{
    if (id == 0)
        return tr("nowhere");
    if (m_house.room(id))
        return m_house.roomLabel(id);
    if (m_house.place(id))
        return m_house.placeLabel(id);
    return QString::number(id);
}

QVariant SensorTableModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= m_ids.size())
        return {};
    const SensorState* s = m_store.find(m_ids[index.row()]);
    if (!s)
        return {};
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
        case Name:
            return m_house.sensor(s->id) ? m_house.sensorLabel(s->id) : s->name;
        case Room:
            return s->locationId ? locationName(s->locationId) : QString();
        case Value:
            return s->kind == SensorKind::Location ? locationName(static_cast<int>(s->value))
                                                   : s->valueWord();
        case Since:
            return housetime::format(s->changedAt);
        default:
            return {};
        }
    }
    if (role == Qt::ForegroundRole && index.column() == Value && s->kind != SensorKind::Location &&
        s->isActive())
        return QBrush(QColor(0, 110, 0));
    if (role == Qt::ToolTipRole)
        return tr("%1 is %2 since %3")
            .arg(m_house.sensor(s->id) ? m_house.sensorLabel(s->id) : s->name, s->valueWord(),
                 housetime::format(s->changedAt));
    return {};
}

QVariant SensorTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Name:
        return tr("Sensor");
    case Room:
        return tr("Room");
    case Value:
        return tr("Now");
    case Since:
        return tr("Since");
    default:
        return {};
    }
}

} // namespace ts::gui
