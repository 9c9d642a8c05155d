#include "core/house/housefile.h"
#include "support/testdb.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

using namespace ts;

namespace {

QJsonObject builtInJson()
{
    QFile f(housefile::builtInPath());
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    return QJsonDocument::fromJson(f.readAll()).object();
}

QString parseError(const QJsonObject& o)
{
    auto r = housefile::parse(QJsonDocument(o).toJson(), QStringLiteral("test-house.json"));
    EXPECT_FALSE(r.ok());
    return r.ok() ? QString() : r.error();
}

QJsonObject withSensorField(QJsonObject root, int index, const QString& key, const QJsonValue& v)
{
    QJsonArray sensors = root.value(QStringLiteral("sensors")).toArray();
    QJsonObject s = sensors[index].toObject();
    s.insert(key, v);
    sensors[index] = s;
    root.insert(QStringLiteral("sensors"), sensors);
    return root;
}

} // namespace

TEST(HouseFile, BuiltInRobotHouseHasTheRealSensorsAndPlaces)
{
    HouseModel h = test::robotHouse();
    EXPECT_EQ(h.name, QStringLiteral("UH Robot House"));
    EXPECT_GE(h.sensors.size(), 50);
    // ids 1-59 are the 2013 house's physical sensors with their names and positions
    for (int id = 1; id <= 59; ++id)
        EXPECT_NE(h.sensor(id), nullptr) << id;
    ASSERT_NE(h.sensor(15), nullptr);
    EXPECT_EQ(h.sensor(15)->name, QStringLiteral("Sofa Seatplace 0"));
    EXPECT_EQ(h.sensor(15)->activeWord, QStringLiteral("Occupied"));
    EXPECT_EQ(h.sensor(51)->name, QStringLiteral("Kettle"));
    EXPECT_DOUBLE_EQ(h.sensor(51)->x, -2.91875);
    EXPECT_TRUE(h.sensor(59)->momentary);
    for (const char* place :
         {"Living Room Sofa Area", "Kitchen Entrance", "Dining Room Table", "Hall Entrance", "TV location"}) {
        bool found = false;
        for (const HousePlace& p : h.places)
            found = found || p.name == QLatin1String(place);
        EXPECT_TRUE(found) << place;
    }
    const HousePlace* sofa = h.place(14);
    ASSERT_NE(sofa, nullptr);
    EXPECT_DOUBLE_EQ(sofa->x, 3.88);
    EXPECT_DOUBLE_EQ(sofa->orientation, 23);
}

TEST(HouseFile, EverySensorAndPlaceLiesInItsRoom)
{
    HouseModel h = test::robotHouse();
    for (const HouseSensor& s : h.sensors) {
        if (s.roomId != 0) {
            EXPECT_EQ(h.roomAt({s.x, s.y}), s.roomId) << s.name.toStdString();
        }
    }
    for (const HousePlace& p : h.places)
        EXPECT_EQ(h.roomAt({p.x, p.y}), p.roomId) << p.name.toStdString();
}

TEST(HouseFile, RoundTripsThroughSerialise)
{
    HouseModel h = test::robotHouse();
    auto again = housefile::parse(housefile::serialise(h), QStringLiteral("copy.json"));
    ASSERT_TRUE(again.ok()) << again.error().toStdString();
    EXPECT_EQ(again->sensors.size(), h.sensors.size());
    EXPECT_EQ(again->places.size(), h.places.size());
    EXPECT_EQ(again->walls.size(), h.walls.size());
    EXPECT_EQ(again->sensor(59)->pulseSeconds, h.sensor(59)->pulseSeconds);
}

TEST(HouseFile, RefusalsNameTheFileTheFieldAndTheReason)
{
    const QJsonObject good = builtInJson();
    ASSERT_FALSE(good.isEmpty());

    EXPECT_EQ(
        parseError(withSensorField(good, 3, QStringLiteral("type"), QStringLiteral("lamp"))),
        QStringLiteral("test-house.json: sensors[3].type: unknown sensor type \"lamp\" (use one of: reed, "
                       "pressure, power, tap, flush, doorbell)"));
    EXPECT_EQ(parseError(withSensorField(good, 0, QStringLiteral("x"), QStringLiteral("left"))),
              QStringLiteral("test-house.json: sensors[0].x: should be a number"));
    EXPECT_EQ(parseError(withSensorField(good, 1, QStringLiteral("id"), 1)),
              QStringLiteral("test-house.json: sensors[1].id: 1 is used twice"));
    EXPECT_EQ(parseError(withSensorField(good, 2, QStringLiteral("room"), 777)),
              QStringLiteral("test-house.json: sensors[2].room: there is no room 777"));
    EXPECT_EQ(parseError(withSensorField(good, 2, QStringLiteral("id"), 150)),
              QStringLiteral("test-house.json: sensors[2].id: house sensors use ids 1 to 99, not 150"));

    QJsonObject noRooms = good;
    noRooms.remove(QStringLiteral("rooms"));
    EXPECT_EQ(parseError(noRooms), QStringLiteral("test-house.json: rooms: is missing"));

    QJsonObject future = good;
    future.insert(QStringLiteral("version"), 7);
    EXPECT_TRUE(parseError(future).contains(QStringLiteral("version: version 7 is newer")));

    QJsonObject badRobot = good;
    badRobot.insert(QStringLiteral("robot"), QJsonObject{{QStringLiteral("start"), 57}}); // the bed
    EXPECT_EQ(parseError(badRobot),
              QStringLiteral("test-house.json: robot.start: 57 is not a place the robot may stand"));
}

TEST(HouseFile, RefusesBrokenJsonAndOtherFiles)
{
    auto r = housefile::parse("{\"format\": \"teachshow-house\", ", QStringLiteral("cut.json"));
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(r.error().startsWith(QStringLiteral("cut.json: not valid JSON at character")));
    auto list = housefile::parse("[1, 2, 3]", QStringLiteral("list.json"));
    ASSERT_FALSE(list.ok());
    EXPECT_EQ(list.error(),
              QStringLiteral("list.json: a house file is a JSON object, not a list or a value"));
    auto missing = housefile::load(QStringLiteral("/nonexistent/house.json"));
    ASSERT_FALSE(missing.ok());
    EXPECT_TRUE(missing.error().contains(QStringLiteral("does not exist")));
}
