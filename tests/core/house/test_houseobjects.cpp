// The house file's objects: read, refused with the field and reason, installed as sensors, and old house
// files without objects read as before.
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "core/house/houseobjects.h"
#include "support/testdb.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

namespace ts {
namespace {

QJsonObject robotHouseJson()
{
    QFile f(housefile::builtInPath());
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    return QJsonDocument::fromJson(f.readAll()).object();
}

/// The robot house with its objects replaced by `objects` (a JSON list), parsed.
Result<HouseModel> withObjects(const char* objects)
{
    QJsonObject o = robotHouseJson();
    o.insert(QStringLiteral("objects"),
             QJsonDocument::fromJson(QByteArray("{\"o\":") + objects + "}").object().value("o"));
    return housefile::parse(QJsonDocument(o).toJson(), QStringLiteral("house.json"));
}

TEST(HouseObjects, TheRobotHouseHasTheIssuesObjects)
{
    const HouseModel h = test::robotHouse();
    QStringList names;
    for (const HouseObject& o : h.objects)
        names << o.name;
    EXPECT_EQ(names,
              (QStringList{"cup", "plate", "glass of water", "pills box", "newspaper", "TV remote", "meal"}));
    EXPECT_EQ(h.object(120)->placeId, 46);
    EXPECT_EQ(h.object(120)->surface, QStringLiteral("worktop_top"));
    EXPECT_TRUE(h.object(120)->graspable);
    EXPECT_FALSE(h.object(126)->graspable) << "the meal is hot: the person puts it on the tray";
}

TEST(HouseObjects, AHouseFileWithoutObjectsStillLoads)
{
    QJsonObject o = robotHouseJson();
    o.remove(QStringLiteral("objects"));
    auto h = housefile::parse(QJsonDocument(o).toJson(), QStringLiteral("old.json"));
    ASSERT_TRUE(h) << h.error().toStdString();
    EXPECT_TRUE(h->objects.isEmpty());
    EXPECT_FALSE(housefile::serialise(*h).contains("objects"));
}

TEST(HouseObjects, ObjectsSurviveSerialising)
{
    const HouseModel h = test::robotHouse();
    auto again = housefile::parse(housefile::serialise(h), QStringLiteral("again.json"));
    ASSERT_TRUE(again) << again.error().toStdString();
    ASSERT_EQ(again->objects.size(), h.objects.size());
    EXPECT_EQ(again->objects[3].name, QStringLiteral("pills box"));
    EXPECT_EQ(again->objects[3].placeId, 18);
    EXPECT_EQ(houseobjects::fromHouseJson(housefile::serialise(h)).size(), h.objects.size());
}

TEST(HouseObjects, ASurfaceAloneStandsForTheNearestRobotPlace)
{
    auto h = withObjects(R"([{"id":130,"name":"book","surface":"desk"}])");
    ASSERT_TRUE(h) << h.error().toStdString();
    const HousePlace* p = h->place(h->objects[0].placeId);
    ASSERT_TRUE(p);
    EXPECT_TRUE(p->robot);
    EXPECT_EQ(p->roomId, 12) << "the desk is in the bedroom";
}

TEST(HouseObjects, BadObjectsAreRefusedNamingTheField)
{
    auto why = [](const char* objects) {
        auto h = withObjects(objects);
        return h ? QString() : h.error();
    };
    EXPECT_EQ(why(R"({"id":1})"), QStringLiteral("house.json: objects: should be a list"));
    EXPECT_EQ(why(R"([{"id":99,"name":"cup","place":46}])"),
              QStringLiteral("house.json: objects[0].id: objects use ids 120 to 149, not 99"));
    EXPECT_EQ(why(R"([{"id":120,"name":"cup","place":46},{"id":120,"name":"mug","place":46}])"),
              QStringLiteral("house.json: objects[1].id: 120 is used twice"));
    EXPECT_TRUE(why(R"([{"id":120,"place":46}])").contains(QStringLiteral("objects[0].name: is missing")));
    EXPECT_TRUE(why(R"([{"id":120,"name":"Kettle","place":46}])")
                    .contains(QStringLiteral("is the name of a sensor")));
    EXPECT_EQ(why(R"([{"id":120,"name":"cup","place":"Attic"}])"),
              QStringLiteral("house.json: objects[0].place: there is no place \"Attic\""));
    EXPECT_EQ(why(R"([{"id":120,"name":"cup","surface":"piano"}])"),
              QStringLiteral("house.json: objects[0].surface: there is no furniture \"piano\""));
    EXPECT_TRUE(
        why(R"([{"id":120,"name":"cup"}])").contains(QStringLiteral("needs a \"place\" or a \"surface\"")));
    EXPECT_EQ(why(R"([{"id":120,"name":"cup","place":46,"graspable":"yes"}])"),
              QStringLiteral("house.json: objects[0].graspable: should be true or false"));
}

TEST(HouseObjects, EachObjectIsALocationSensorAtItsStartPlace)
{
    test::HouseFixture fx;
    const SensorState* cup = fx.store->find(120);
    ASSERT_TRUE(cup);
    EXPECT_EQ(cup->name, QStringLiteral("cup"));
    EXPECT_EQ(cup->kind, SensorKind::Location);
    EXPECT_EQ(cup->type, QStringLiteral("object"));
    EXPECT_EQ(cup->value, 46.0);
    EXPECT_EQ(cup->locationId, 10) << "in the kitchen";
}

TEST(HouseObjects, AHouseWithoutTheObjectRetiresItsSensor)
{
    test::HouseFixture fx;
    HouseModel fewer = fx.house;
    fewer.objects.removeLast(); // no meal
    ASSERT_TRUE(houseinstaller::install(*fx.db, *fx.store, fewer));
    EXPECT_FALSE(fx.store->contains(126));
    EXPECT_TRUE(fx.store->contains(120));
}

TEST(HouseObjects, RestingPointsLieOnTheSurface)
{
    const HouseModel h = test::robotHouse();
    const QPointF cup = houseobjects::restingPoint(h, 46, QStringLiteral("worktop_top"));
    const HouseFurniture* top = h.furnitureByKey(QStringLiteral("worktop_top"));
    EXPECT_TRUE(cup.x() >= top->x0 && cup.x() <= top->x1 && cup.y() >= top->y0 && cup.y() <= top->y1);
    EXPECT_EQ(houseobjects::surfaceAt(h, 46), QStringLiteral("worktop_top"));
    EXPECT_EQ(houseobjects::surfaceAt(h, 42), QString()) << "nothing to put things on at the front door";
    EXPECT_EQ(houseobjects::restingPoint(h, 42), QPointF(-3.9, 0.35));
}

} // namespace
} // namespace ts
