#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "support/testdb.h"

#include <QFile>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace ts;

namespace {

qint64 count(Database& db, const char* table)
{
    auto q = db.run(QStringLiteral("SELECT COUNT(*) FROM %1").arg(QLatin1String(table)));
    return q && q->next() ? q->value(0).toLongLong() : -1;
}

} // namespace

TEST(HouseInstaller, InstallsRoomsPlacesSensorsAndTheRobot)
{
    test::HouseFixture f;
    EXPECT_EQ(houseinstaller::installedHouseName(*f.db), QStringLiteral("UH Robot House"));
    EXPECT_GE(f.store->all().size(), 60);
    ASSERT_NE(f.store->find(sensorid::kRobotPlace), nullptr);
    EXPECT_EQ(f.store->find(sensorid::kRobotPlace)->value, 5); // the charging station
    EXPECT_EQ(f.store->find(sensorid::kPersonRoom)->value, 2); // the living room
    EXPECT_EQ(f.store->find(sensorid::kTrayRaised)->valueWord(), QStringLiteral("Lowered"));
    auto q = f.db->run(QStringLiteral(
        "SELECT name, parent_id, x, y, orientation, valid_robot FROM locations WHERE id = 14"));
    ASSERT_TRUE(q && q->next());
    EXPECT_EQ(q->value(0).toString(), QStringLiteral("Living Room Sofa Area"));
    EXPECT_EQ(q->value(1).toInt(), 2);
    EXPECT_DOUBLE_EQ(q->value(2).toDouble(), 3.88);
    EXPECT_DOUBLE_EQ(q->value(4).toDouble(), 23);
    EXPECT_EQ(q->value(5).toInt(), 1);
    EXPECT_EQ(count(*f.db, "robots"), 1);
    EXPECT_EQ(count(*f.db, "people"), 1);
}

TEST(HouseInstaller, ReinstallKeepsValuesAndHistory)
{
    test::HouseFixture f;
    ASSERT_TRUE(f.store->set(51, 1).ok());
    const qint64 logRows = count(*f.db, "sensor_log");
    ASSERT_TRUE(houseinstaller::install(*f.db, *f.store, f.house).ok());
    EXPECT_EQ(f.store->find(51)->value, 1);
    EXPECT_EQ(count(*f.db, "sensor_log"), logRows);
}

TEST(HouseInstaller, SemanticSensorsSurviveANewHouse)
{
    test::HouseFixture f;
    SensorDef reminded;
    reminded.id = 701;
    reminded.name = QStringLiteral("Medicine reminded");
    reminded.kind = SensorKind::Semantic;
    reminded.type = QStringLiteral("state");
    ASSERT_TRUE(f.store->define(reminded).ok());
    HouseModel smaller = f.house;
    smaller.sensors.removeIf([](const HouseSensor& s) { return s.id == 51; });
    ASSERT_TRUE(houseinstaller::install(*f.db, *f.store, smaller).ok());
    EXPECT_EQ(f.store->find(51), nullptr);
    EXPECT_NE(f.store->find(701), nullptr);
}

TEST(HouseInstaller, FailureLeavesTheDatabaseAsItWas)
{
    test::HouseFixture f;
    ASSERT_TRUE(f.store->set(51, 1).ok());
    const qint64 sensors = count(*f.db, "sensors");
    const qint64 locations = count(*f.db, "locations");
    HouseModel broken = f.house;
    broken.name = QStringLiteral("Broken house");
    broken.sensors.first().name = QStringLiteral("   "); // refused by the store half-way through
    Status s = houseinstaller::install(*f.db, *f.store, broken);
    ASSERT_FALSE(s.ok());
    EXPECT_TRUE(s.error().contains(QStringLiteral("could not be installed")));
    EXPECT_EQ(count(*f.db, "sensors"), sensors);
    EXPECT_EQ(count(*f.db, "locations"), locations);
    EXPECT_EQ(houseinstaller::installedHouseName(*f.db), QStringLiteral("UH Robot House"));
    EXPECT_EQ(f.store->find(51)->value, 1);
}

// Issue 18 item 2: a house that fails after a sensor was retired keeps that sensor in memory too (the
// memory was read again inside the transaction, before the rollback, and lost it).
TEST(HouseInstaller, AFailureAfterRetiringASensorKeepsItInMemory)
{
    test::HouseFixture f;
    ASSERT_TRUE(f.store->set(51, 1).ok());
    HouseModel broken = f.house;
    broken.sensors.removeIf([](const HouseSensor& s) { return s.id == 51; }); // retired first
    broken.sensors.last().name = QStringLiteral("   ");                       // then refused
    ASSERT_FALSE(houseinstaller::install(*f.db, *f.store, broken).ok());
    ASSERT_NE(f.store->find(51), nullptr);
    EXPECT_EQ(f.store->find(51)->value, 1);
    EXPECT_TRUE(f.store->retiredIds().isEmpty());
}

TEST(HouseInstaller, EveryMalformedFileIsRefusedAndChangesNothing)
{
    test::HouseFixture f;
    ASSERT_TRUE(f.store->set(51, 1).ok());
    const qint64 sensors = count(*f.db, "sensors");
    const qint64 locations = count(*f.db, "locations");
    const qint64 logRows = count(*f.db, "sensor_log");

    QFile original(housefile::builtInPath());
    ASSERT_TRUE(original.open(QIODevice::ReadOnly));
    const QByteArray good = original.readAll();
    const QList<QByteArray> malformed = {
        QByteArray(),
        QByteArray("not json at all"),
        QByteArray(good).replace("\"type\": \"power\"", "\"type\": \"lamp\""),
        QByteArray(good).replace("\"format\": \"teachshow-house\"", "\"format\": \"svg\""),
        QByteArray(good).replace("\"start\": 5", "\"start\": 4242"),
        QByteArray(good).replace("\"in\": 25", "\"in\": 999"),
        QByteArray(good).left(good.size() / 2),
        QByteArray(good).replace("\"x\": -2.91875", "\"x\": \"'; DROP TABLE sensors; --\""),
    };
    QTemporaryDir dir;
    for (qsizetype i = 0; i < malformed.size(); ++i) {
        const QString path = dir.filePath(QStringLiteral("house%1.json").arg(i));
        QFile out(path);
        ASSERT_TRUE(out.open(QIODevice::WriteOnly));
        out.write(malformed[i]);
        out.close();
        Status s = houseinstaller::installFile(*f.db, *f.store, path);
        EXPECT_FALSE(s.ok()) << i;
        EXPECT_TRUE(s.error().startsWith(QStringLiteral("house%1.json: ").arg(i))) << s.error().toStdString();
        EXPECT_EQ(count(*f.db, "sensors"), sensors) << i;
        EXPECT_EQ(count(*f.db, "locations"), locations) << i;
        EXPECT_EQ(count(*f.db, "sensor_log"), logRows) << i;
        EXPECT_EQ(f.store->find(51)->value, 1) << i;
    }
}

// Issue 11, item 1: a sensor the new house lacks keeps its row and its whole history, retired.
TEST(HouseInstaller, ASensorTheNewHouseLacksIsRetiredWithItsHistory)
{
    test::HouseFixture f;
    for (int i = 0; i < 5; ++i) {
        f.clock.advance(kMinute);
        ASSERT_TRUE(f.store->set(51, i % 2 ? 0 : 1).ok());
    }
    auto logOf51 = [&] {
        auto q = f.db->run(QStringLiteral("SELECT COUNT(*) FROM sensor_log WHERE sensor_id = 51"));
        return q && q->next() ? q->value(0).toLongLong() : -1;
    };
    const qint64 history = logOf51();
    ASSERT_EQ(history, 6);
    HouseModel smaller = f.house;
    smaller.name = QStringLiteral("Smaller house");
    smaller.sensors.removeIf([](const HouseSensor& s) { return s.id == 51; });
    ASSERT_TRUE(houseinstaller::install(*f.db, *f.store, smaller).ok());

    EXPECT_EQ(f.store->find(51), nullptr);            // no longer listed ...
    EXPECT_EQ(f.store->retiredIds(), QList<int>{51}); // ... but kept,
    EXPECT_EQ(logOf51(), history);                    // with its history
    auto row = f.db->run(QStringLiteral("SELECT name, house, value FROM retired_sensors WHERE id = 51"));
    ASSERT_TRUE(row && row->next());
    EXPECT_EQ(row->value(1).toString(), QStringLiteral("UH Robot House"));
    EXPECT_EQ(row->value(2).toDouble(), 1.0); // its last value
    auto live =
        f.db->run(QStringLiteral("SELECT COUNT(*) FROM sensors WHERE id = 51")); // conditions read this
    ASSERT_TRUE(live && live->next());
    EXPECT_EQ(live->value(0).toInt(), 0);

    // The old house again: the sensor comes back as it was, history and all.
    const Millis changedAt = test::at("2026-12-14 08:05");
    ASSERT_TRUE(houseinstaller::install(*f.db, *f.store, f.house).ok());
    ASSERT_NE(f.store->find(51), nullptr);
    EXPECT_EQ(f.store->find(51)->changedAt, changedAt);
    EXPECT_EQ(logOf51(), history);
    EXPECT_TRUE(f.store->retiredIds().isEmpty());
}

TEST(HouseInstaller, TheDatabaseRemembersItsHouse)
{
    test::HouseFixture f;
    const houseinstaller::StoredHouse stored = houseinstaller::stored(*f.db);
    EXPECT_EQ(stored.name, QStringLiteral("UH Robot House"));
    EXPECT_FALSE(stored.json.isEmpty());
    EXPECT_FALSE(stored.installedAt.isEmpty());
    auto back = houseinstaller::storedHouse(*f.db);
    ASSERT_TRUE(back.ok()) << back.error().toStdString();
    EXPECT_EQ(housefile::serialise(*back), housefile::serialise(f.house));
    EXPECT_TRUE(houseinstaller::isStored(*f.db, f.house));
    HouseModel other = f.house;
    other.sensors.removeLast();
    EXPECT_FALSE(houseinstaller::isStored(*f.db, other));
}

TEST(HouseInstaller, AnEmptyDatabaseHoldsNoHouse)
{
    auto db = test::memoryDb();
    EXPECT_TRUE(houseinstaller::stored(*db).name.isEmpty());
    auto none = houseinstaller::storedHouse(*db);
    ASSERT_FALSE(none.ok());
    EXPECT_TRUE(none.error().contains(QStringLiteral("no house"))) << none.error().toStdString();
}
