#pragma once
// ThingsModel: the switchable things of one room (or of the whole house) as a list a keyboard and a
// screen reader can use: each row is a thing's name with a check box that is its switch (checked =
// on / open / running), sorted by name in the program's language. Checking a row switches the thing
// in the house exactly as a click on its picture does; the rows follow the sensor store.

#include <QAbstractListModel>

namespace ts::gui {

class Session;

class ThingsModel : public QAbstractListModel
{
    Q_OBJECT
public:
    explicit ThingsModel(Session& session, QObject* parent = nullptr);

    /// Shows the things of room `roomId`; 0 is the whole house (every thing, outdoors included).
    void setRoom(int roomId);
    int room() const { return m_room; }
    int sensorIdAt(int row) const { return m_ids.value(row); }
    int rowOf(int sensorId) const { return static_cast<int>(m_ids.indexOf(sensorId)); }

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;

signals:
    /// A switch could not be set (the reason, in plain words).
    void message(const QString& text);

private:
    void rebuild();

    Session& m_session;
    int m_room = 0;
    QList<int> m_ids;
};

} // namespace ts::gui
