#pragma once
// HouseModel: a house as its file describes it (docs/house-format.md). Plain data shared by core
// (which installs the rooms, places and sensors into the database) and sim (which builds walls,
// furniture and sensor fixtures from it). Geometry is in metres, orientation in degrees.

#include "core/house/shownnames.h"

#include <QList>
#include <QPointF>
#include <QString>
#include <QStringList>
#include <optional>

namespace ts {

struct HouseRoom
{
    int id = 0;
    QString name;
    ShownNames labels; ///< what a carer sees, per language (the file's "label")
    QList<QPointF> polygon;
};

struct HousePlace
{
    int id = 0;
    QString name;
    ShownNames labels;
    int roomId = 0;
    double x = 0, y = 0;
    double orientation = 0;
    bool robot = true;  ///< the robot may be sent here
    bool person = true; ///< the person can be here (a seat, a bed, a spot)
};

struct HouseWall
{
    QPointF from, to;
    double thickness = 0.1;
};

struct HouseDoor
{
    QString name;
    QPointF from, to;
    int sensorId = 0; ///< reed sensor of this door, 0 if none
};

struct HouseFurniture
{
    QString key;
    QString name;
    ShownNames labels;
    QString kind; ///< worktop, table, chair, sofa, bed, cupboard, tv, desk, ...
    int roomId = 0;
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0; ///< axis-aligned rectangle
    bool solid = true;                     ///< an obstacle for the robot (chairs and the shower are not)
};

/// How a real home's MQTT message is read as this sensor's value (docs/mqtt.md). Plain data: the
/// bridge (mqtt/) does the reading; core only keeps and checks what the house file says.
struct SensorMapping
{
    QString topic;     ///< exact topic, no wildcards ("zigbee2mqtt/kitchen_door")
    QString jsonField; ///< field of a JSON payload to read ("contact", "power", "a.b"); empty: the payload
    std::optional<double> above; ///< a number above this is active (a plug's watts > 5: On)
    QStringList onWords,
        offWords; ///< payload words meaning active / inactive (case-insensitive); empty: defaults
    std::optional<bool> invert; ///< swap active and inactive; unset: true only for Zigbee2MQTT's "contact"
};

struct HouseSensor
{
    int id = 0;
    QString name;
    ShownNames labels;
    QString looks; ///< the picture drawn for it (housefile::thingLooks()); empty: guessed
    QString type;  ///< reed, pressure, power, tap, flush, doorbell
    int roomId = 0;
    double x = 0, y = 0;
    QString furniture; ///< key of the furniture that carries it, may be empty
    QString activeWord, inactiveWord;
    bool momentary = false;
    double pulseSeconds = 0;           ///< momentary sensors fall back to inactive after this long
    std::optional<SensorMapping> mqtt; ///< where a real home publishes it (the house file's "mqtt")
};

struct HouseAgent
{
    QString name;
    int startPlace = 0;                ///< for the robot
    std::optional<QPointF> startPoint; ///< for the person
    double radius = 0.3;
};

/// A movable object (core/house/houseobjects.h says how it is read and where it is now).
struct HouseObject
{
    int id = 0;   ///< the sensor saying where it is (120 to 149)
    QString name; ///< "cup", lower case as in a sentence ("bring me the cup")
    /// What a carer sees, per language, as it goes into a sentence: English without its article ("cup":
    /// "bring me the cup"), other languages with theirs ("la tasse": "m'apporter la tasse").
    ShownNames labels;
    int placeId = 0;       ///< where it starts
    QString surface;       ///< the furniture it lies on there (may be empty: on the floor, in a hand)
    bool graspable = true; ///< the arm can pick it up; otherwise the person puts it on the tray
};

struct HouseModel
{
    QString name;
    QString description;
    QList<HouseRoom> rooms;
    QList<HousePlace> places;
    QList<HouseWall> walls;
    QList<HouseDoor> doors;
    QList<HouseFurniture> furniture;
    QList<HouseSensor> sensors;
    HouseAgent robot;
    HouseAgent person;
    QList<HouseObject> objects; ///< the house file's "objects" (none in older files)

    const HouseRoom* room(int id) const;
    const HousePlace* place(int id) const;
    const HouseSensor* sensor(int id) const;
    const HouseFurniture* furnitureByKey(const QString& key) const;
    /// What a carer sees for a room, place or sensor in the program's language (its label, else its name).
    QString roomLabel(int id) const;
    QString placeLabel(int id) const;
    QString sensorLabel(int id) const;
    const HouseObject* object(int id) const;
    /// An object's label in the program's language (its name when it has none); empty when no such object.
    QString objectLabel(int id) const;
    /// The room whose polygon contains p (0 when outside every room).
    int roomAt(const QPointF& p) const;
};

/// Whether p lies inside the polygon (even-odd rule; points on an edge count as inside).
bool polygonContains(const QList<QPointF>& polygon, const QPointF& p);

} // namespace ts
