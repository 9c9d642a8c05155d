#include "gui/models/thingsmodel.h"

#include "core/store/sensorstore.h"
#include "gui/session/session.h"

#include <algorithm>

namespace ts::gui {

ThingsModel::ThingsModel(Session& session, QObject* parent) : QAbstractListModel(parent), m_session(session)
{
    rebuild();
    connect(&session.sensors(), &SensorStore::sensorChanged, this, [this](int id) {
        const int row = rowOf(id);
        if (row >= 0)
            emit dataChanged(index(row), index(row));
    });
}

void ThingsModel::setRoom(int roomId)
{
    beginResetModel();
    m_room = roomId;
    rebuild();
    endResetModel();
}

void ThingsModel::rebuild()
{
    m_ids.clear();
    const HouseModel& house = m_session.house();
    for (const sim::Device& d : m_session.world().appliances().devices()) {
        const HouseSensor* s = house.sensor(d.sensorId);
        if (m_room == 0 || (s && s->roomId == m_room))
            m_ids.append(d.sensorId);
    }
    std::sort(m_ids.begin(), m_ids.end(), [&house](int a, int b) {
        return house.sensorLabel(a).localeAwareCompare(house.sensorLabel(b)) < 0;
    });
}

int ThingsModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_ids.size());
}

QVariant ThingsModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= m_ids.size())
        return {};
    const int id = m_ids[index.row()];
    const SensorState* s = m_session.sensors().find(id);
    const QString name = m_session.house().sensorLabel(id);
    const bool on = s && s->value != 0;
    switch (role) {
    case Qt::DisplayRole:
        return name;
    case Qt::CheckStateRole:
        return on ? Qt::Checked : Qt::Unchecked;
    case Qt::ToolTipRole:
    case Qt::AccessibleTextRole:
        return tr("%1: %2").arg(name, s ? s->valueWord() : QString());
    case Qt::AccessibleDescriptionRole:
        return tr("Press Space to switch it");
    case Qt::UserRole:
        return id;
    default:
        return {};
    }
}

bool ThingsModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (role != Qt::CheckStateRole || !index.isValid() || index.row() >= m_ids.size())
        return false;
    const int id = m_ids[index.row()];
    const bool want = value.toInt() == Qt::Checked;
    const SensorState* s = m_session.sensors().find(id);
    if (s && (s->value != 0) == want)
        return true;
    const sim::Device* d = m_session.world().appliances().device(id);
    if (d && d->momentary && !want)
        return true; // a doorbell rings for its pulse and stops by itself
    if (Status st = m_session.world().toggle(id); !st) {
        emit message(st.error());
        return false;
    }
    emit dataChanged(index, index);
    return true;
}

Qt::ItemFlags ThingsModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable;
}

} // namespace ts::gui
