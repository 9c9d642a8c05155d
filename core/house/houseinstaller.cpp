#include "core/house/houseinstaller.h"

#include "core/house/housefile.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"

#include <QDateTime>
#include <QSet>

namespace ts::houseinstaller {

namespace {

QList<SensorDef> builtInSensors(const HouseModel& house)
{
    auto def = [](int id, const QString& name, SensorKind kind, const QString& type, const QString& on,
                  const QString& off, double initial = 0) {
        SensorDef d;
        d.id = id;
        d.name = name;
        d.kind = kind;
        d.type = type;
        d.activeWord = on;
        d.inactiveWord = off;
        d.initialValue = initial;
        return d;
    };
    const HousePlace* start = house.place(house.robot.startPlace);
    const double startPlace = start ? start->id : 0;
    const double startRoom = start ? start->roomId : 0;
    const double personRoom = house.person.startPoint ? house.roomAt(*house.person.startPoint) : 0;
    return {
        def(sensorid::kRobotPlace, QStringLiteral("Robot's place"), SensorKind::Location,
            QStringLiteral("place"), {}, {}, startPlace),
        def(sensorid::kRobotRoom, QStringLiteral("Robot's room"), SensorKind::Location,
            QStringLiteral("room"), {}, {}, startRoom),
        def(sensorid::kTrayRaised, QStringLiteral("Robot's tray"), SensorKind::Robot, QStringLiteral("tray"),
            QStringLiteral("Raised"), QStringLiteral("Lowered")),
        def(sensorid::kTrayFull, QStringLiteral("Something on the tray"), SensorKind::Robot,
            QStringLiteral("tray_load"), QStringLiteral("Full"), QStringLiteral("Empty")),
        def(sensorid::kRobotSpeaking, QStringLiteral("Robot speaking"), SensorKind::Robot,
            QStringLiteral("speech"), QStringLiteral("Speaking"), QStringLiteral("Quiet")),
        def(sensorid::kRobotMoving, QStringLiteral("Robot moving"), SensorKind::Robot,
            QStringLiteral("motion"), QStringLiteral("Moving"), QStringLiteral("Still")),
        def(sensorid::kPersonRoom, QStringLiteral("Person's room"), SensorKind::Location,
            QStringLiteral("room"), {}, {}, personRoom),
        def(sensorid::kPersonPlace, QStringLiteral("Person's place"), SensorKind::Location,
            QStringLiteral("place"), {}, {}, 0),
    };
}

Status writeLocations(Database& db, const HouseModel& house)
{
    QSet<int> keep{0};
    auto upsert = [&](int id, const QString& name, const QString& kind, const QVariant& parent,
                      const QVariant& x, const QVariant& y, const QVariant& orientation, bool robot,
                      bool person) -> Status {
        auto q = db.run(
            QStringLiteral("INSERT INTO locations (id, name, kind, parent_id, x, y, orientation, valid_robot,"
                           " valid_person) VALUES (?,?,?,?,?,?,?,?,?) ON CONFLICT(id) DO UPDATE SET"
                           " name = excluded.name, kind = excluded.kind, parent_id = excluded.parent_id,"
                           " x = excluded.x, y = excluded.y, orientation = excluded.orientation,"
                           " valid_robot = excluded.valid_robot, valid_person = excluded.valid_person"),
            {id, name, kind, parent, x, y, orientation, robot ? 1 : 0, person ? 1 : 0});
        if (!q)
            return fail(
                QStringLiteral("location %1 (\"%2\") could not be saved: %3").arg(id).arg(name, q.error()));
        keep.insert(id);
        return {};
    };
    if (Status s = upsert(0, house.name, QStringLiteral("house"), QVariant(), QVariant(), QVariant(),
                          QVariant(), false, false);
        !s)
        return s;
    for (const HouseRoom& r : house.rooms) {
        const HousePlace* asPlace = house.place(r.id);
        if (Status s =
                upsert(r.id, r.name, QStringLiteral("room"), 0, asPlace ? QVariant(asPlace->x) : QVariant(),
                       asPlace ? QVariant(asPlace->y) : QVariant(),
                       asPlace ? QVariant(asPlace->orientation) : QVariant(), asPlace && asPlace->robot,
                       asPlace ? asPlace->person : true);
            !s)
            return s;
    }
    for (const HousePlace& p : house.places) {
        if (house.room(p.id))
            continue; // a room that is also a place: written above with its coordinates
        if (Status s = upsert(p.id, p.name, QStringLiteral("place"), p.roomId, p.x, p.y, p.orientation,
                              p.robot, p.person);
            !s)
            return s;
    }
    auto existing = db.run(QStringLiteral("SELECT id FROM locations"));
    if (!existing)
        return fail(existing.error());
    QList<int> stale;
    while (existing->next())
        if (!keep.contains(existing->value(0).toInt()))
            stale.append(existing->value(0).toInt());
    for (int id : stale)
        if (auto q = db.run(QStringLiteral("DELETE FROM locations WHERE id = ?"), {id}); !q)
            return fail(q.error());
    return {};
}

// Writes the house's rows and sensors inside the caller's transaction.
Status writeHouse(Database& db, SensorStore& store, const HouseModel& house)
{
    if (Status s = writeLocations(db, house); !s)
        return fail(s.error());

    QList<SensorDef> defs = builtInSensors(house);
    QSet<int> physical;
    for (const HouseSensor& hs : house.sensors) {
        SensorDef d;
        d.id = hs.id;
        d.name = hs.name;
        d.kind = SensorKind::Physical;
        d.type = hs.type;
        d.locationId = hs.roomId;
        d.activeWord = hs.activeWord;
        d.inactiveWord = hs.inactiveWord;
        d.momentary = hs.momentary;
        d.x = hs.x;
        d.y = hs.y;
        defs.append(d);
        physical.insert(hs.id);
    }
    // Where each object is: a location sensor that starts at the object's place (issue 15).
    for (const HouseObject& o : house.objects) {
        SensorDef d;
        d.id = o.id;
        d.name = o.name;
        d.kind = SensorKind::Location;
        d.type = QStringLiteral("object");
        const HousePlace* p = house.place(o.placeId);
        d.locationId = p ? p->roomId : 0;
        d.initialValue = o.placeId;
        d.activeWord = d.inactiveWord = QString();
        defs.append(d);
        physical.insert(o.id);
    }
    // Sensors of a previous house file that this one does not have keep their history, retired;
    // those this one has again come back with theirs.
    const QString previousHouse = installedHouseName(db);
    for (const SensorState& s : store.all())
        if ((s.kind == SensorKind::Physical || s.type == QLatin1String("object")) && !physical.contains(s.id))
            if (Status r = store.retire(s.id, previousHouse); !r)
                return fail(r.error());
    if (auto back = store.unretire(QList<int>(physical.cbegin(), physical.cend())); !back)
        return fail(back.error());
    if (Status s = store.defineMany(defs); !s)
        return fail(s.error());

    const QList<std::pair<QString, QVariantList>> rows = {
        {QStringLiteral("DELETE FROM people"), {}},
        {QStringLiteral("INSERT INTO people (id, name, room_sensor_id, place_sensor_id) VALUES (1, ?, ?, ?)"),
         {house.person.name, sensorid::kPersonRoom, sensorid::kPersonPlace}},
        {QStringLiteral("DELETE FROM robots"), {}},
        {QStringLiteral("INSERT INTO robots (id, name, place_sensor_id, room_sensor_id, tray_sensor_id,"
                        " tray_full_sensor_id, speaking_sensor_id) VALUES (1, ?, ?, ?, ?, ?, ?)"),
         {house.robot.name, sensorid::kRobotPlace, sensorid::kRobotRoom, sensorid::kTrayRaised,
          sensorid::kTrayFull, sensorid::kRobotSpeaking}},
        {QStringLiteral(
             "INSERT INTO house_info (key, value) VALUES ('name', ?) ON CONFLICT(key) DO UPDATE SET"
             " value = excluded.value"),
         {house.name}},
        {QStringLiteral(
             "INSERT INTO house_info (key, value) VALUES ('house_json', ?) ON CONFLICT(key) DO UPDATE"
             " SET value = excluded.value"),
         {QString::fromUtf8(housefile::serialise(house))}},
        {QStringLiteral(
             "INSERT INTO house_info (key, value) VALUES ('installed_at', ?) ON CONFLICT(key) DO UPDATE"
             " SET value = excluded.value"),
         {QDateTime::currentDateTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"))}},
    };
    for (const auto& [sql, params] : rows)
        if (auto q = db.run(sql, params); !q)
            return fail(q.error());
    return {};
}

} // namespace

Status install(Database& db, SensorStore& store, const HouseModel& house)
{
    // All or nothing, memory included: a house that fails half-way leaves the previous one whole.
    if (Status s = store.changeTogether([&] { return writeHouse(db, store, house); }); !s)
        return fail(QStringLiteral("The house \"%1\" could not be installed: %2").arg(house.name, s.error()));
    return {};
}

Status installFile(Database& db, SensorStore& store, const QString& path, HouseModel* out)
{
    auto house = housefile::load(path);
    if (!house)
        return fail(house.error());
    if (Status s = install(db, store, *house); !s)
        return s;
    if (out)
        *out = std::move(house).value();
    return {};
}

QString installedHouseName(Database& db)
{
    auto q = db.run(QStringLiteral("SELECT value FROM house_info WHERE key = 'name'"));
    return q && q->next() ? q->value(0).toString() : QString();
}

StoredHouse stored(Database& db)
{
    StoredHouse h;
    auto q = db.run(QStringLiteral("SELECT key, value FROM house_info"));
    while (q && q->next()) {
        const QString key = q->value(0).toString();
        if (key == QLatin1String("name"))
            h.name = q->value(1).toString();
        else if (key == QLatin1String("house_json"))
            h.json = q->value(1).toString().toUtf8();
        else if (key == QLatin1String("installed_at"))
            h.installedAt = q->value(1).toString();
    }
    return h;
}

Result<HouseModel> storedHouse(Database& db)
{
    const StoredHouse h = stored(db);
    if (h.json.isEmpty())
        return fail(h.name.isEmpty()
                        ? QStringLiteral("The database %1 holds no house yet.").arg(db.path())
                        : QStringLiteral("The database %1 holds the house \"%2\" but not its house file.")
                              .arg(db.path(), h.name));
    auto house = housefile::parse(h.json, QStringLiteral("the house stored in %1").arg(db.path()));
    if (!house)
        return fail(house.error());
    return house;
}

bool isStored(Database& db, const HouseModel& house)
{
    const StoredHouse h = stored(db);
    return !h.json.isEmpty() && h.json == housefile::serialise(house);
}

} // namespace ts::houseinstaller
