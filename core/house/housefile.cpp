#include "core/house/housefile.h"

#include "core/house/houseobjects.h"
#include "core/house/housereader.h"
#include "core/house/mqttmapping.h"
#include "core/house/shownnames.h"
#include "core/util/jsonfile.h"
#include "core/util/plaintext.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <algorithm>
#include <cmath>

namespace ts::housefile {

namespace {

using detail::Reader;

constexpr int kFormatVersion = 1;
constexpr double kMaxExtent = 100.0; // metres from the westmost to the eastmost wall (and south to north)

// The ids and keys each part of the file may refer to, collected as the parts are read in order.
struct Ids
{
    QSet<int> locationIds; ///< rooms and places
    QSet<int> roomIds;
    QSet<QString> furnitureKeys;
    QSet<int> sensorIds;
};

// format, version, name and description.
void readHeader(Reader& r, const QJsonObject& root, HouseModel& h)
{
    const QString format = r.text(root, QStringLiteral("format"), {}, true);
    if (!r.failed() && format != QLatin1String("teachshow-house"))
        r.fail(QStringLiteral("format"),
               QStringLiteral("should be \"teachshow-house\", not \"%1\"").arg(format));
    const int version = r.integer(root, QStringLiteral("version"), {}, true);
    if (!r.failed() && version > kFormatVersion)
        r.fail(QStringLiteral("version"),
               QStringLiteral("version %1 is newer than this program understands (%2)")
                   .arg(version)
                   .arg(kFormatVersion));
    else if (!r.failed() && version < 1)
        r.fail(QStringLiteral("version"), QStringLiteral("should be 1"));
    h.name = r.text(root, QStringLiteral("name"), {}, true);
    h.description = r.text(root, QStringLiteral("description"), {}, false);
}

// Each room's id, name and outline.
void readRooms(Reader& r, const QJsonObject& root, HouseModel& h, Ids& ids)
{
    const QJsonArray rooms = r.array(root, QStringLiteral("rooms"), {}, true);
    if (!r.failed() && rooms.isEmpty())
        r.fail(QStringLiteral("rooms"), QStringLiteral("a house needs at least one room"));
    for (qsizetype i = 0; i < rooms.size() && !r.failed(); ++i) {
        const QString path = Reader::at(QStringLiteral("rooms"), i);
        const QJsonObject o = r.object(rooms[i], path);
        HouseRoom room;
        room.id = r.integer(o, QStringLiteral("id"), path, true);
        room.name = r.text(o, QStringLiteral("name"), path, true);
        room.labels = r.labels(o, path);
        const QJsonArray poly = r.array(o, QStringLiteral("polygon"), path, true);
        for (qsizetype k = 0; k < poly.size() && !r.failed(); ++k)
            room.polygon.append(r.point(poly[k], Reader::at(path + QStringLiteral(".polygon"), k)));
        if (r.failed())
            break;
        if (room.id <= 0)
            r.fail(path + QStringLiteral(".id"), QStringLiteral("should be a positive number"));
        else if (ids.locationIds.contains(room.id))
            r.fail(path + QStringLiteral(".id"), QStringLiteral("%1 is used twice").arg(room.id));
        else if (room.polygon.size() < 3)
            r.fail(path + QStringLiteral(".polygon"), QStringLiteral("needs at least three corners"));
        ids.locationIds.insert(room.id);
        h.rooms.append(room);
    }
    ids.roomIds = ids.locationIds;
}

// Named points in rooms, where the robot and the person may stand.
void readPlaces(Reader& r, const QJsonObject& root, HouseModel& h, Ids& ids)
{
    const QJsonArray places = r.array(root, QStringLiteral("places"), {}, false);
    QSet<QString> placeNames;
    for (qsizetype i = 0; i < places.size() && !r.failed(); ++i) {
        const QString path = Reader::at(QStringLiteral("places"), i);
        const QJsonObject o = r.object(places[i], path);
        HousePlace p;
        p.id = r.integer(o, QStringLiteral("id"), path, true);
        p.name = r.text(o, QStringLiteral("name"), path, true);
        p.labels = r.labels(o, path);
        p.roomId = r.integer(o, QStringLiteral("in"), path, true);
        p.x = r.number(o, QStringLiteral("x"), path, true);
        p.y = r.number(o, QStringLiteral("y"), path, true);
        p.orientation = r.number(o, QStringLiteral("orientation"), path, false, 0, 360);
        p.robot = r.boolean(o, QStringLiteral("robot"), path, true);
        p.person = r.boolean(o, QStringLiteral("person"), path, true);
        if (r.failed())
            break;
        // A room may also be a place (the original's "Living Room" had coordinates): same id, same name.
        const bool isRoomToo = ids.roomIds.contains(p.id) && p.roomId == p.id;
        if (p.id <= 0)
            r.fail(path + QStringLiteral(".id"), QStringLiteral("should be a positive number"));
        else if (ids.locationIds.contains(p.id) && !isRoomToo)
            r.fail(path + QStringLiteral(".id"),
                   QStringLiteral("%1 is already used by another room or place").arg(p.id));
        else if (!ids.roomIds.contains(p.roomId))
            r.fail(path + QStringLiteral(".in"), QStringLiteral("there is no room %1").arg(p.roomId));
        else if (placeNames.contains(p.name.toLower()))
            r.fail(
                path + QStringLiteral(".name"),
                QStringLiteral("\"%1\" is the name of another place; behaviours and scripts name places, so "
                               "each needs its own")
                    .arg(p.name));
        placeNames.insert(p.name.toLower());
        ids.locationIds.insert(p.id);
        h.places.append(p);
    }
}

// Walls as segments with a thickness.
void readWalls(Reader& r, const QJsonObject& root, HouseModel& h)
{
    const QJsonArray walls = r.array(root, QStringLiteral("walls"), {}, false);
    for (qsizetype i = 0; i < walls.size() && !r.failed(); ++i) {
        const QString path = Reader::at(QStringLiteral("walls"), i);
        const QJsonObject o = r.object(walls[i], path);
        HouseWall w;
        w.from = r.point(o.value(QStringLiteral("from")), path + QStringLiteral(".from"));
        w.to = r.point(o.value(QStringLiteral("to")), path + QStringLiteral(".to"));
        w.thickness = r.number(o, QStringLiteral("thickness"), path, false, 0.1, 2.0);
        if (!r.failed() && w.thickness <= 0)
            r.fail(path + QStringLiteral(".thickness"), QStringLiteral("should be more than 0"));
        if (!r.failed() && w.from == w.to)
            r.fail(path, QStringLiteral("starts and ends at the same point"));
        h.walls.append(w);
    }
}

// Furniture rectangles, solid or not.
void readFurniture(Reader& r, const QJsonObject& root, HouseModel& h, Ids& ids)
{
    const QJsonArray furniture = r.array(root, QStringLiteral("furniture"), {}, false);
    for (qsizetype i = 0; i < furniture.size() && !r.failed(); ++i) {
        const QString path = Reader::at(QStringLiteral("furniture"), i);
        const QJsonObject o = r.object(furniture[i], path);
        HouseFurniture f;
        f.key = r.text(o, QStringLiteral("key"), path, true);
        f.name = r.text(o, QStringLiteral("name"), path, true);
        f.labels = r.labels(o, path);
        f.kind = r.text(o, QStringLiteral("kind"), path, false, QStringLiteral("furniture"));
        f.roomId = r.integer(o, QStringLiteral("room"), path, false, 0);
        f.solid = r.boolean(o, QStringLiteral("solid"), path, true);
        const QJsonArray rect = r.array(o, QStringLiteral("rect"), path, true);
        if (r.failed())
            break;
        if (rect.size() != 4) {
            r.fail(path + QStringLiteral(".rect"), QStringLiteral("should be [x0, y0, x1, y1]"));
            break;
        }
        f.x0 = r.checkNumber(rect[0], path + QStringLiteral(".rect[0]"));
        f.y0 = r.checkNumber(rect[1], path + QStringLiteral(".rect[1]"));
        f.x1 = r.checkNumber(rect[2], path + QStringLiteral(".rect[2]"));
        f.y1 = r.checkNumber(rect[3], path + QStringLiteral(".rect[3]"));
        if (r.failed())
            break;
        if (!(f.x0 < f.x1 && f.y0 < f.y1))
            r.fail(path + QStringLiteral(".rect"), QStringLiteral("needs x0 < x1 and y0 < y1"));
        else if (ids.furnitureKeys.contains(f.key))
            r.fail(path + QStringLiteral(".key"), QStringLiteral("\"%1\" is used twice").arg(f.key));
        else if (f.roomId != 0 && !ids.roomIds.contains(f.roomId))
            r.fail(path + QStringLiteral(".room"), QStringLiteral("there is no room %1").arg(f.roomId));
        ids.furnitureKeys.insert(f.key);
        h.furniture.append(f);
    }
}

// The house's sensors, with each type's defaults for the words and pulses not given.
void readSensors(Reader& r, const QJsonObject& root, HouseModel& h, Ids& ids)
{
    const QJsonArray sensors = r.array(root, QStringLiteral("sensors"), {}, true);
    QSet<QString> sensorNames;
    for (qsizetype i = 0; i < sensors.size() && !r.failed(); ++i) {
        const QString path = Reader::at(QStringLiteral("sensors"), i);
        const QJsonObject o = r.object(sensors[i], path);
        HouseSensor s;
        s.id = r.integer(o, QStringLiteral("id"), path, true);
        s.name = r.text(o, QStringLiteral("name"), path, true);
        s.labels = r.labels(o, path);
        s.looks = r.text(o, QStringLiteral("looks"), path, false);
        if (!r.failed() && !s.looks.isEmpty() && !thingLooks().contains(s.looks))
            r.fail(path + QStringLiteral(".looks"),
                   QStringLiteral("there is no picture \"%1\" (use one of: %2)")
                       .arg(s.looks.left(40), thingLooks().join(QStringLiteral(", "))));
        s.type = r.text(o, QStringLiteral("type"), path, true);
        s.roomId = r.integer(o, QStringLiteral("room"), path, false, 0);
        s.x = r.number(o, QStringLiteral("x"), path, true);
        s.y = r.number(o, QStringLiteral("y"), path, true);
        s.furniture = r.text(o, QStringLiteral("furniture"), path, false);
        if (r.failed())
            break;
        const auto defaults = typeDefaults(s.type);
        if (!defaults) {
            r.fail(path + QStringLiteral(".type"),
                   QStringLiteral("unknown sensor type \"%1\" (use one of: %2)")
                       .arg(s.type.left(40), sensorTypes().join(QStringLiteral(", "))));
            break;
        }
        s.activeWord = r.text(o, QStringLiteral("on"), path, false, defaults->activeWord);
        s.inactiveWord = r.text(o, QStringLiteral("off"), path, false, defaults->inactiveWord);
        s.momentary = r.boolean(o, QStringLiteral("momentary"), path, defaults->momentary);
        s.pulseSeconds = r.number(o, QStringLiteral("pulse"), path, false, defaults->pulseSeconds, 3600);
        if (const QJsonValue mqtt = o.value(QStringLiteral("mqtt")); !r.failed() && !mqtt.isUndefined()) {
            auto mapping = parseMapping(mqtt, path + QStringLiteral(".mqtt"));
            if (mapping)
                s.mqtt = *mapping;
            else
                r.fail({}, mapping.error());
        }
        if (r.failed())
            break;
        if (s.id < 1 || s.id > 99)
            r.fail(path + QStringLiteral(".id"),
                   QStringLiteral("house sensors use ids 1 to 99, not %1").arg(s.id));
        else if (ids.sensorIds.contains(s.id))
            r.fail(path + QStringLiteral(".id"), QStringLiteral("%1 is used twice").arg(s.id));
        else if (s.roomId != 0 && !ids.roomIds.contains(s.roomId))
            r.fail(path + QStringLiteral(".room"), QStringLiteral("there is no room %1").arg(s.roomId));
        else if (!s.furniture.isEmpty() && !ids.furnitureKeys.contains(s.furniture))
            r.fail(path + QStringLiteral(".furniture"),
                   QStringLiteral("there is no furniture \"%1\"").arg(s.furniture));
        else if (s.activeWord.isEmpty() || s.inactiveWord.isEmpty() || s.activeWord == s.inactiveWord)
            r.fail(path, QStringLiteral("needs two different words for on and off"));
        else if (s.momentary && s.pulseSeconds <= 0)
            r.fail(path + QStringLiteral(".pulse"),
                   QStringLiteral("a momentary sensor needs a pulse of more than 0 seconds"));
        else if (sensorNames.contains(s.name.toLower()))
            r.fail(path + QStringLiteral(".name"),
                   QStringLiteral(
                       "\"%1\" is the name of another sensor; behaviours and scripts name sensors, so "
                       "each needs its own")
                       .arg(s.name));
        sensorNames.insert(s.name.toLower());
        ids.sensorIds.insert(s.id);
        h.sensors.append(s);
    }
    if (!r.failed() && h.sensors.isEmpty())
        r.fail(QStringLiteral("sensors"), QStringLiteral("a house needs at least one sensor"));
}

// Doors, each with the sensor that tells whether it is open.
void readDoors(Reader& r, const QJsonObject& root, HouseModel& h, Ids& ids)
{
    const QJsonArray doors = r.array(root, QStringLiteral("doors"), {}, false);
    for (qsizetype i = 0; i < doors.size() && !r.failed(); ++i) {
        const QString path = Reader::at(QStringLiteral("doors"), i);
        const QJsonObject o = r.object(doors[i], path);
        HouseDoor d;
        d.name = r.text(o, QStringLiteral("name"), path, true);
        d.from = r.point(o.value(QStringLiteral("from")), path + QStringLiteral(".from"));
        d.to = r.point(o.value(QStringLiteral("to")), path + QStringLiteral(".to"));
        d.sensorId = r.integer(o, QStringLiteral("sensor"), path, false, 0);
        if (!r.failed() && d.sensorId != 0 && !ids.sensorIds.contains(d.sensorId))
            r.fail(path + QStringLiteral(".sensor"), QStringLiteral("there is no sensor %1").arg(d.sensorId));
        h.doors.append(d);
    }
}

// The whole house must fit the simulation's maps.
void checkExtent(Reader& r, const HouseModel& h)
{
    if (!r.failed()) {
        // Everything the simulation maps must fit in kMaxExtent by kMaxExtent: its clearance grid
        // (5 cm cells) and the robot's path fields grow with the area.
        double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
        auto grow = [&](const QPointF& p) {
            x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y()), x1 = std::max(x1, p.x()),
            y1 = std::max(y1, p.y());
        };
        for (const HouseRoom& room : h.rooms)
            for (const QPointF& p : room.polygon)
                grow(p);
        for (const HouseWall& w : h.walls)
            grow(w.from), grow(w.to);
        for (const HousePlace& p : h.places)
            grow(QPointF(p.x, p.y));
        for (const HouseFurniture& f : h.furniture)
            grow(QPointF(f.x0, f.y0)), grow(QPointF(f.x1, f.y1));
        if (x1 - x0 > kMaxExtent || y1 - y0 > kMaxExtent)
            r.fail(QStringLiteral("rooms"),
                   QStringLiteral("the house spans %1 m by %2 m; a house may be at most %3 m by %3 m")
                       .arg(qRound(x1 - x0))
                       .arg(qRound(y1 - y0))
                       .arg(qRound(kMaxExtent)));
    }
}

// The robot's name, start place and size.
void readRobot(Reader& r, const QJsonObject& root, HouseModel& h)
{
    if (!r.failed()) {
        const QJsonObject robot = r.object(root.value(QStringLiteral("robot")), QStringLiteral("robot"));
        h.robot.name =
            r.text(robot, QStringLiteral("name"), QStringLiteral("robot"), false, QStringLiteral("Robot"));
        h.robot.startPlace = r.integer(robot, QStringLiteral("start"), QStringLiteral("robot"), true);
        h.robot.radius = r.number(robot, QStringLiteral("radius"), QStringLiteral("robot"), false, 0.3, 2.0);
        const HousePlace* start = h.place(h.robot.startPlace);
        if (!r.failed() && (!start || !start->robot))
            r.fail(QStringLiteral("robot.start"),
                   QStringLiteral("%1 is not a place the robot may stand").arg(h.robot.startPlace));
        if (!r.failed() && h.robot.radius <= 0.05)
            r.fail(QStringLiteral("robot.radius"), QStringLiteral("should be more than 0.05 m"));
    }
}

// The person's name, start point and size.
void readPerson(Reader& r, const QJsonObject& root, HouseModel& h)
{
    if (!r.failed()) {
        const QJsonObject person = r.object(root.value(QStringLiteral("person")), QStringLiteral("person"));
        h.person.name =
            r.text(person, QStringLiteral("name"), QStringLiteral("person"), false, QStringLiteral("Person"));
        h.person.startPoint = r.point(person.value(QStringLiteral("start")), QStringLiteral("person.start"));
        h.person.radius =
            r.number(person, QStringLiteral("radius"), QStringLiteral("person"), false, 0.25, 2.0);
        if (!r.failed() && h.roomAt(*h.person.startPoint) == 0)
            r.fail(QStringLiteral("person.start"), QStringLiteral("is not inside any room"));
    }
}

// The movable objects (issue 15), read by houseobjects.
void readObjects(Reader& r, const QJsonObject& root, HouseModel& h)
{
    if (!r.failed()) {
        auto objects = houseobjects::parse(root.value(QStringLiteral("objects")), h);
        if (objects)
            h.objects = *objects;
        else
            r.fail({}, objects.error());
    }
}

} // namespace

QStringList sensorTypes()
{
    return {QStringLiteral("reed"), QStringLiteral("pressure"), QStringLiteral("power"),
            QStringLiteral("tap"),  QStringLiteral("flush"),    QStringLiteral("doorbell")};
}

std::optional<TypeDefaults> typeDefaults(const QString& type)
{
    if (type == QLatin1String("reed"))
        return TypeDefaults{QStringLiteral("Open"), QStringLiteral("Closed"), false, 0, false};
    if (type == QLatin1String("pressure"))
        return TypeDefaults{QStringLiteral("Occupied"), QStringLiteral("Free"), false, 0, true};
    if (type == QLatin1String("power"))
        return TypeDefaults{QStringLiteral("On"), QStringLiteral("Off"), false, 0, false};
    if (type == QLatin1String("tap"))
        return TypeDefaults{QStringLiteral("Running"), QStringLiteral("Off"), false, 0, false};
    if (type == QLatin1String("flush"))
        return TypeDefaults{QStringLiteral("Flushing"), QStringLiteral("Off"), true, 8, false};
    if (type == QLatin1String("doorbell"))
        return TypeDefaults{QStringLiteral("Ringing"), QStringLiteral("Off"), true, 2, false};
    return std::nullopt;
}

QString builtInPath()
{
    return QStringLiteral(":/houses/robot-house.json");
}

Result<HouseModel> load(const QString& path)
{
    auto bytes = jsonfile::read(path, QStringLiteral("house"), 16);
    if (!bytes)
        return fail(bytes.error());
    return parse(*bytes, path.startsWith(QLatin1Char(':')) ? path : QFileInfo(path).fileName());
}

Result<HouseModel> parse(const QByteArray& json, const QString& fileName)
{
    auto object = jsonfile::parseObject(
        json, fileName, QStringLiteral("a house file is a JSON object, not a list or a value"));
    if (!object)
        return fail(object.error());
    const QJsonObject root = *object;
    Reader r(fileName);
    HouseModel h;
    readHeader(r, root, h);
    if (r.failed())
        return fail(r.error());
    // In order: each part refers only to the parts before it. A part that failed stops the reading.
    Ids ids;
    readRooms(r, root, h, ids);
    readPlaces(r, root, h, ids);
    readWalls(r, root, h);
    readFurniture(r, root, h, ids);
    readSensors(r, root, h, ids);
    readDoors(r, root, h, ids);
    checkExtent(r, h);
    readRobot(r, root, h);
    readPerson(r, root, h);
    readObjects(r, root, h);
    if (r.failed())
        return fail(r.error());
    return h;
}

QByteArray serialise(const HouseModel& h)
{
    auto pt = [](const QPointF& p) { return QJsonArray{p.x(), p.y()}; };
    QJsonObject root{{QStringLiteral("format"), QStringLiteral("teachshow-house")},
                     {QStringLiteral("version"), kFormatVersion},
                     {QStringLiteral("name"), h.name}};
    if (!h.description.isEmpty())
        root.insert(QStringLiteral("description"), h.description);
    QJsonArray rooms;
    for (const HouseRoom& r : h.rooms) {
        QJsonArray poly;
        for (const QPointF& p : r.polygon)
            poly.append(pt(p));
        QJsonObject o{{QStringLiteral("id"), r.id},
                      {QStringLiteral("name"), r.name},
                      {QStringLiteral("polygon"), poly}};
        if (!r.labels.isEmpty())
            o.insert(QStringLiteral("label"), serialiseLabels(r.labels));
        rooms.append(o);
    }
    root.insert(QStringLiteral("rooms"), rooms);
    QJsonArray places;
    for (const HousePlace& p : h.places) {
        QJsonObject o{{QStringLiteral("id"), p.id},       {QStringLiteral("name"), p.name},
                      {QStringLiteral("in"), p.roomId},   {QStringLiteral("x"), p.x},
                      {QStringLiteral("y"), p.y},         {QStringLiteral("orientation"), p.orientation},
                      {QStringLiteral("robot"), p.robot}, {QStringLiteral("person"), p.person}};
        if (!p.labels.isEmpty())
            o.insert(QStringLiteral("label"), serialiseLabels(p.labels));
        places.append(o);
    }
    root.insert(QStringLiteral("places"), places);
    QJsonArray walls;
    for (const HouseWall& w : h.walls)
        walls.append(QJsonObject{{QStringLiteral("from"), pt(w.from)},
                                 {QStringLiteral("to"), pt(w.to)},
                                 {QStringLiteral("thickness"), w.thickness}});
    root.insert(QStringLiteral("walls"), walls);
    QJsonArray doors;
    for (const HouseDoor& d : h.doors) {
        QJsonObject o{{QStringLiteral("name"), d.name},
                      {QStringLiteral("from"), pt(d.from)},
                      {QStringLiteral("to"), pt(d.to)}};
        if (d.sensorId)
            o.insert(QStringLiteral("sensor"), d.sensorId);
        doors.append(o);
    }
    root.insert(QStringLiteral("doors"), doors);
    QJsonArray furniture;
    for (const HouseFurniture& f : h.furniture) {
        QJsonObject o{{QStringLiteral("key"), f.key},
                      {QStringLiteral("name"), f.name},
                      {QStringLiteral("kind"), f.kind},
                      {QStringLiteral("room"), f.roomId},
                      {QStringLiteral("rect"), QJsonArray{f.x0, f.y0, f.x1, f.y1}},
                      {QStringLiteral("solid"), f.solid}};
        if (!f.labels.isEmpty())
            o.insert(QStringLiteral("label"), serialiseLabels(f.labels));
        furniture.append(o);
    }
    root.insert(QStringLiteral("furniture"), furniture);
    QJsonArray sensors;
    for (const HouseSensor& s : h.sensors) {
        QJsonObject o{{QStringLiteral("id"), s.id},
                      {QStringLiteral("name"), s.name},
                      {QStringLiteral("type"), s.type},
                      {QStringLiteral("room"), s.roomId},
                      {QStringLiteral("x"), s.x},
                      {QStringLiteral("y"), s.y},
                      {QStringLiteral("on"), s.activeWord},
                      {QStringLiteral("off"), s.inactiveWord},
                      {QStringLiteral("momentary"), s.momentary}};
        if (s.momentary)
            o.insert(QStringLiteral("pulse"), s.pulseSeconds);
        if (!s.furniture.isEmpty())
            o.insert(QStringLiteral("furniture"), s.furniture);
        if (s.mqtt)
            o.insert(QStringLiteral("mqtt"), serialiseMapping(*s.mqtt));
        if (!s.labels.isEmpty())
            o.insert(QStringLiteral("label"), serialiseLabels(s.labels));
        if (!s.looks.isEmpty())
            o.insert(QStringLiteral("looks"), s.looks);
        sensors.append(o);
    }
    root.insert(QStringLiteral("sensors"), sensors);
    root.insert(QStringLiteral("robot"), QJsonObject{{QStringLiteral("name"), h.robot.name},
                                                     {QStringLiteral("start"), h.robot.startPlace},
                                                     {QStringLiteral("radius"), h.robot.radius}});
    QJsonObject person{{QStringLiteral("name"), h.person.name}, {QStringLiteral("radius"), h.person.radius}};
    if (h.person.startPoint)
        person.insert(QStringLiteral("start"), pt(*h.person.startPoint));
    root.insert(QStringLiteral("person"), person);
    if (!h.objects.isEmpty())
        root.insert(QStringLiteral("objects"), houseobjects::serialise(h.objects));
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

} // namespace ts::housefile
