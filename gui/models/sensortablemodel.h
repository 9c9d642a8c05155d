#pragma once
// SensorTableModel: the house's sensors as a table (name, room, value in words, since when) for the
// sensors panel. Follows the store's change notifications; never edits the store.

#include "core/house/housemodel.h"
#include "core/store/sensorstore.h"

#include <QAbstractTableModel>

namespace ts::gui {

class SensorTableModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column { Name, Room, Value, Since, ColumnCount };

    SensorTableModel(const SensorStore& store, const HouseModel& house, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    int sensorIdAt(int row) const { return m_ids.value(row); }

private:
    void rebuild();
    void onChanged(int id);
    QString locationName(int id) const;

    const SensorStore& m_store;
    const HouseModel& m_house;
    QList<int> m_ids;
};

} // namespace ts::gui
