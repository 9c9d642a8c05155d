#pragma once
// HouseIndex: the names behaviours speak in. It resolves what a person or a file wrote ("Microwave",
// "Sofa Seat 0", "On") to sensor ids, location ids and values, and turns ids back into names. Two kinds
// of name: sensorName()/locationName() are the house file's internal names, which files, SQL and the
// technical view use (a behaviour file written with them reads back the same); shownSensorName()/
// shownLocationName() are what a person reads in core's sentences (a behaviour's reading, the history,
// "Why?", the robot's plans): the house file's label in the program's language now, else the name.
// Sensors come from the SensorStore (always current); rooms, places and the labels are read from the
// database (the locations table, house_info's stored house file) by refresh(). open() is the way to get
// one: it has read the places, or says plainly why it could not.

#include "core/house/housemodel.h"
#include "core/store/sensor.h"
#include "core/util/result.h"

#include <QHash>
#include <QJsonValue>
#include <QList>
#include <QString>
#include <memory>
#include <optional>

namespace ts {

class Database;
class SensorStore;

struct Location
{
    int id = 0;
    QString name;
    QString kind; ///< house, room, place
    int parentId = 0;
    double x = 0, y = 0;
    bool robot = false;  ///< the robot may be sent here
    bool person = false; ///< the person can be here
};

class HouseIndex
{
public:
    /// The index over `db`'s places and `sensors`, read; fails with a plain reason when they cannot be read.
    static Result<std::unique_ptr<HouseIndex>> open(Database& db, const SensorStore& sensors);

    /// Re-reads rooms and places from the database.
    Status refresh();

    const SensorStore& sensors() const { return m_sensors; }
    Database& database() const { return m_db; }

    const SensorState* sensor(int id) const;
    /// The sensor's name, or "sensor 57" when there is none.
    QString sensorName(int id) const;
    /// What a carer sees for the sensor: its label in the program's language ("Sofa, seat 1" for
    /// "Sofa Seatplace 0"), else its name. Only for sentences a person reads.
    QString shownSensorName(int id) const;
    /// A sensor given by id (number) or name (text); the error names `field`.
    Result<int> sensorRef(const QJsonValue& v, const QString& field) const;
    /// A value for sensor `id`: a number, true/false, or one of the sensor's words ("On", "Occupied").
    Result<double> valueRef(int id, const QJsonValue& v, const QString& field) const;
    /// "On", "Occupied", a place's shown name for location sensors, else the number (for sentences).
    QString valueWord(int id, double v) const;

    const Location* location(int id) const;
    /// The location's name, or "place 57".
    QString locationName(int id) const;
    /// What a carer sees for the room or place ("Charging station" for "ChargingStation Area"), in the
    /// program's language, else its name. Only for sentences a person reads.
    QString shownLocationName(int id) const;
    /// A location by id or name; kind "room" or "place" restricts it (empty: any).
    Result<int> locationRef(const QJsonValue& v, const QString& field, const QString& kind) const;
    QList<Location> places() const;
    QList<Location> rooms() const;
    /// The room a location is in (itself for a room), 0 when none.
    int roomOf(int locationId) const;
    /// The house's name from house_info ("UH Robot House"), empty when none is installed.
    QString houseName() const { return m_houseName; }
    /// The house's movable objects (house_info's house file; where each is now is its sensor).
    const QList<HouseObject>& objects() const { return m_objects; }
    const HouseObject* object(int id) const;
    /// An object by id or name ("cup"); the error names `field` and the objects there are.
    Result<int> objectRef(const QJsonValue& v, const QString& field) const;
    /// Where a technician's planning domains are (docs/planning.md); empty: none, the shipped ones only.
    const QString& planningFolder() const { return m_planningFolder; }
    void setPlanningFolder(const QString& folder) { m_planningFolder = folder; }

private:
    friend class HouseRuntime; // makes its index before its parts and refreshes it in its own open()
    HouseIndex(Database& db, const SensorStore& sensors);

    Database& m_db;
    const SensorStore& m_sensors;
    QHash<int, Location> m_locations;
    QHash<int, ShownNames> m_locationLabels, m_sensorLabels; ///< the stored house file's labels
    QString m_houseName;
    QList<HouseObject> m_objects;
    QString m_planningFolder;
};

} // namespace ts
