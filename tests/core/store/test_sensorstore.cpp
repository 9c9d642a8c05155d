#include "core/store/sensorstore.h"
#include "support/testdb.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace ts;

namespace {

struct SensorStoreTest : testing::Test
{
    std::unique_ptr<Database> db = test::memoryDb();
    Clock clock = Clock::stepped(test::at("2026-12-14 08:00"));
    std::unique_ptr<SensorStore> storeOpened = ts::test::openStore(*db, clock);
    SensorStore& store = *storeOpened;

    void SetUp() override
    {
        SensorDef kettle;
        kettle.id = 51;
        kettle.name = QStringLiteral("Kettle");
        kettle.type = QStringLiteral("power");
        SensorDef bell;
        bell.id = 59;
        bell.name = QStringLiteral("Doorbell");
        bell.type = QStringLiteral("doorbell");
        bell.momentary = true;
        ASSERT_TRUE(store.defineMany({kettle, bell}).ok());
    }
};

} // namespace

TEST_F(SensorStoreTest, ChangeKeepsPreviousValueAndTime)
{
    clock.advance(10 * kSecond);
    auto changed = store.set(51, 1);
    ASSERT_TRUE(changed.ok());
    EXPECT_TRUE(*changed);
    const SensorState* s = store.find(51);
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->value, 1);
    EXPECT_EQ(s->previousValue, 0);
    EXPECT_EQ(s->changedAt, test::at("2026-12-14 08:00:10"));
    EXPECT_EQ(s->valueWord(), QStringLiteral("On"));
}

TEST_F(SensorStoreTest, SameValueChangesNothingAndLogsNothing)
{
    const qint64 rows = store.logSize();
    ASSERT_TRUE(store.set(51, 1).ok());
    clock.advance(kMinute);
    auto again = store.set(51, 1);
    ASSERT_TRUE(again.ok());
    EXPECT_FALSE(*again);
    EXPECT_EQ(store.logSize(), rows + 1);
    EXPECT_EQ(store.find(51)->changedAt, test::at("2026-12-14 08:00"));
}

TEST_F(SensorStoreTest, EveryChangeAppendsOneLogRow)
{
    const qint64 rows = store.logSize();
    for (int i = 0; i < 10; ++i) {
        clock.advance(kSecond);
        ASSERT_TRUE(store.set(51, i % 2 ? 0 : 1).ok());
    }
    EXPECT_EQ(store.logSize(), rows + 10);
}

TEST_F(SensorStoreTest, DurationInValueCountsFromTheChange)
{
    ASSERT_TRUE(store.set(51, 1).ok());
    clock.advance(90 * kSecond);
    EXPECT_EQ(store.timeInValue(51), 90 * kSecond);
    ASSERT_TRUE(store.set(51, 1).ok()); // no change: the duration goes on
    clock.advance(30 * kSecond);
    EXPECT_EQ(store.timeInValue(51), 2 * kMinute);
}

TEST_F(SensorStoreTest, MomentaryDoorbellStillAnswersWithinTheLast30Seconds)
{
    clock.advance(kMinute);
    ASSERT_TRUE(store.set(59, 1).ok());
    clock.advance(kSecond);
    ASSERT_TRUE(store.set(59, 0).ok()); // rang for one second
    const SensorState* bell = store.find(59);
    EXPECT_EQ(bell->value, 0);
    EXPECT_EQ(bell->lastActiveValue, 1);
    EXPECT_EQ(bell->lastActiveAt, test::at("2026-12-14 08:01:01"));

    clock.advance(20 * kSecond);
    EXPECT_TRUE(store.hadValueWithin(59, 1, 30 * kSecond));
    clock.advance(15 * kSecond); // 35 s after it stopped ringing
    EXPECT_FALSE(store.hadValueWithin(59, 1, 30 * kSecond));
    EXPECT_TRUE(store.hadValueWithin(59, 1, 2 * kMinute));
    EXPECT_TRUE(store.hadValueWithin(59, 0, 30 * kSecond)); // it is 0 now
}

TEST_F(SensorStoreTest, WithinTheLastCountsAValueHeldWhenTheWindowOpened)
{
    ASSERT_TRUE(store.set(51, 1).ok());
    clock.advance(10 * kMinute);
    ASSERT_TRUE(store.set(51, 0).ok());
    clock.advance(kMinute);
    // on from 08:00 to 08:10; asking at 08:11 about the last 5 minutes: it was on at 08:06
    EXPECT_TRUE(store.hadValueWithin(51, 1, 5 * kMinute));
    EXPECT_FALSE(store.hadValueWithin(51, 1, 30 * kSecond));
}

TEST_F(SensorStoreTest, ValueAtTimeComesFromTheLog)
{
    clock.advance(kMinute);
    ASSERT_TRUE(store.set(51, 1).ok()); // 08:01
    clock.advance(kMinute);
    ASSERT_TRUE(store.set(51, 0).ok()); // 08:02
    EXPECT_EQ(store.valueAt(51, test::at("2026-12-14 08:00:30")), 0);
    EXPECT_EQ(store.valueAt(51, test::at("2026-12-14 08:01:00")), 1);
    EXPECT_EQ(store.valueAt(51, test::at("2026-12-14 08:01:59")), 1);
    EXPECT_EQ(store.valueAt(51, test::at("2026-12-14 08:05")), 0);
    EXPECT_FALSE(store.valueAt(51, test::at("2026-12-13 08:00")).has_value()); // before it existed
}

TEST_F(SensorStoreTest, SetManyIsAllOrNothing)
{
    const qint64 rows = store.logSize();
    Status s = store.setMany({{51, 1, {}}, {4242, 1, {}}});
    EXPECT_FALSE(s.ok());
    EXPECT_TRUE(s.error().contains(QStringLiteral("4242")));
    EXPECT_EQ(store.find(51)->value, 0);
    EXPECT_EQ(store.logSize(), rows);
    // and memory agrees with the database
    ASSERT_TRUE(store.reload().ok());
    EXPECT_EQ(store.find(51)->value, 0);
}

TEST_F(SensorStoreTest, ChangesSurviveAReload)
{
    ASSERT_TRUE(store.set(51, 1).ok());
    clock.advance(kSecond);
    ASSERT_TRUE(store.set(59, 1, QStringLiteral("ding")).ok());
    auto otherOpened = ts::test::openStore(*db, clock);
    SensorStore& other = *otherOpened;
    ASSERT_NE(other.find(51), nullptr);
    EXPECT_EQ(other.find(51)->value, 1);
    EXPECT_EQ(other.find(59)->text, QStringLiteral("ding"));
    EXPECT_EQ(other.find(59)->changedAt, test::at("2026-12-14 08:00:01"));
}

TEST_F(SensorStoreTest, NotifiesEachChange)
{
    QSignalSpy spy(&store, &SensorStore::sensorChanged);
    ASSERT_TRUE(store.setMany({{51, 1, {}}, {59, 1, {}}}).ok());
    ASSERT_TRUE(store.set(51, 1).ok());
    EXPECT_EQ(spy.count(), 2);
}

TEST_F(SensorStoreTest, NamesWithQuotesAndNonAsciiAreStoredAsTyped)
{
    SensorDef odd;
    odd.id = 701;
    odd.kind = SensorKind::Semantic;
    odd.type = QStringLiteral("state");
    odd.name = QStringLiteral("Grand-mère's \"thé\"'); DROP TABLE sensors; --");
    ASSERT_TRUE(store.define(odd).ok());
    auto otherOpened = ts::test::openStore(*db, clock);
    SensorStore& other = *otherOpened;
    ASSERT_NE(other.find(701), nullptr);
    EXPECT_EQ(other.find(701)->name, odd.name);
    EXPECT_NE(other.find(51), nullptr);
    EXPECT_EQ(other.idByName(QStringLiteral("grand-mère's \"thé\"'); drop table sensors; --")), 701);
}

TEST_F(SensorStoreTest, UnknownSensorIsAPlainError)
{
    auto r = store.set(12345, 1);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error(), QStringLiteral("there is no sensor 12345"));
}

TEST_F(SensorStoreTest, RetentionThinsTheLogButKeepsWhatValueAtNeeds)
{
    for (int i = 0; i < 100; ++i) { // 100 minutes of kettle use
        clock.advance(kMinute);
        ASSERT_TRUE(store.set(51, i % 2 ? 0 : 1).ok());
    }
    const Millis cut = test::at("2026-12-14 09:00");
    const double before = *store.valueAt(51, cut);
    const double later = *store.valueAt(51, cut + 10 * kMinute);
    const qint64 rows = store.logSize();
    auto removed = store.thinLog(cut);
    ASSERT_TRUE(removed.ok()) << removed.error().toStdString();
    EXPECT_GT(*removed, 50);
    EXPECT_EQ(store.logSize(), rows - *removed);
    EXPECT_EQ(store.valueAt(51, cut), before);
    EXPECT_EQ(store.valueAt(51, cut + 10 * kMinute), later);
    EXPECT_EQ(store.valueAt(59, cut), 0);           // a sensor that never changed keeps its first row
    EXPECT_EQ(store.find(51)->value, 1 - (99 % 2)); // current values untouched
}

TEST_F(SensorStoreTest, AFullDiskIsAPlainMessageAndLosesNothingSaved)
{
    ASSERT_TRUE(store.set(51, 1).ok());
    auto pages = db->run(QStringLiteral("PRAGMA page_count"));
    ASSERT_TRUE(pages && pages->next());
    // Let the database grow no further: the next page it needs is "the disk is full".
    ASSERT_TRUE(db->exec(QStringLiteral("PRAGMA max_page_count = %1").arg(pages->value(0).toInt())).ok());
    QString error;
    for (int i = 0; i < 20000 && error.isEmpty(); ++i) {
        clock.advance(kSecond);
        auto r = store.set(51, i % 2);
        if (!r.ok())
            error = r.error();
    }
    ASSERT_FALSE(error.isEmpty());
    EXPECT_TRUE(error.contains(QStringLiteral("the disk is full"))) << error.toStdString();
    const double inMemory = store.find(51)->value;
    auto rereadOpened = ts::test::openStore(*db, clock);
    SensorStore& reread = *rereadOpened;
    EXPECT_EQ(reread.find(51)->value, inMemory); // memory and file agree: the failed change left no trace
    auto check = db->run(QStringLiteral("PRAGMA integrity_check"));
    ASSERT_TRUE(check && check->next());
    EXPECT_EQ(check->value(0).toString(), QStringLiteral("ok"));
}

// Issue 11, item 8: a change that finds the database busy is queued and written later, never lost.
TEST(SensorStoreBusy, ChangesWhileAnotherConnectionWritesAreQueuedAndWritten)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("busy.db"));
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok()) << db.error().toStdString();
    ASSERT_TRUE((*db)->setBusyTimeout(50).ok());
    Clock clock = Clock::stepped(test::at("2026-12-14 08:00"));
    auto storeOpened = ts::test::openStore(**db, clock);
    SensorStore& store = *storeOpened;
    SensorDef kettle;
    kettle.id = 51;
    kettle.name = QStringLiteral("Kettle");
    kettle.type = QStringLiteral("power");
    ASSERT_TRUE(store.define(kettle).ok());

    auto other = Database::open(path);
    ASSERT_TRUE(other.ok());
    auto writer = std::make_unique<Transaction>(**other);
    ASSERT_TRUE(writer->started());
    ASSERT_TRUE((*other)->exec(QStringLiteral("INSERT INTO settings (key, value) VALUES ('x', 'y')")));

    QSignalSpy changed(&store, &SensorStore::sensorChanged);
    for (int i = 1; i <= 4; ++i) {
        clock.advance(kSecond);
        auto r = store.set(51, i % 2);
        ASSERT_TRUE(r.ok()) << r.error().toStdString();
        EXPECT_EQ(store.find(51)->value, i % 2);
    }
    ASSERT_TRUE(store.setMany({{51, 5, {}}}).ok());
    EXPECT_EQ(changed.count(), 5);
    EXPECT_EQ(store.pendingWrites(), 5);
    EXPECT_FALSE(store.flush().ok()); // still busy: kept

    ASSERT_TRUE(writer->commit().ok());
    writer.reset();
    ASSERT_TRUE(store.flush().ok());
    EXPECT_EQ(store.pendingWrites(), 0);
    auto log =
        (*db)->run(QStringLiteral("SELECT at, value FROM sensor_log WHERE sensor_id = 51 ORDER BY id"));
    QList<std::pair<Millis, double>> rows;
    while (log && log->next())
        rows.append({log->value(0).toLongLong(), log->value(1).toDouble()});
    const Millis t0 = test::at("2026-12-14 08:00");
    const QList<std::pair<Millis, double>> expected = {{t0, 0},        {t0 + 1000, 1}, {t0 + 2000, 0},
                                                       {t0 + 3000, 1}, {t0 + 4000, 0}, {t0 + 4000, 5}};
    EXPECT_EQ(rows, expected);
    auto row =
        (*db)->run(QStringLiteral("SELECT value, previous_value, changed_at FROM sensors WHERE id = 51"));
    ASSERT_TRUE(row && row->next());
    EXPECT_EQ(row->value(0).toDouble(), 5);
    EXPECT_EQ(row->value(1).toDouble(), 0);
    EXPECT_EQ(row->value(2).toLongLong(), t0 + 4000);
}

TEST(SensorStoreBusy, QueuedChangesAreWrittenWhenTheStoreCloses)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("close.db"));
    auto other = Database::open(path);
    ASSERT_TRUE(other.ok());
    {
        auto db = Database::open(path);
        ASSERT_TRUE(db.ok());
        ASSERT_TRUE((*db)->setBusyTimeout(50).ok());
        Clock clock = Clock::stepped(test::at("2026-12-14 08:00"));
        auto storeOpened = ts::test::openStore(**db, clock);
        SensorStore& store = *storeOpened;
        SensorDef tap;
        tap.id = 60;
        tap.name = QStringLiteral("Tap");
        tap.type = QStringLiteral("tap");
        ASSERT_TRUE(store.define(tap).ok());
        {
            Transaction writer(**other);
            ASSERT_TRUE(
                (*other)->exec(QStringLiteral("INSERT INTO settings (key, value) VALUES ('x', 'y')")));
            clock.advance(kSecond);
            ASSERT_TRUE(store.set(60, 1).ok());
            EXPECT_EQ(store.pendingWrites(), 1);
            ASSERT_TRUE(writer.commit().ok());
        }
        (*db)->setBusyTimeout(5000).ok();
    } // the store's last try
    auto q = (*other)->run(QStringLiteral("SELECT value FROM sensors WHERE id = 60"));
    ASSERT_TRUE(q && q->next());
    EXPECT_EQ(q->value(0).toDouble(), 1);
}

// A sensor that changes twice in one batch is told twice, each time with that change's value (it was
// told the final value both times, so the MQTT bridge published "Off" for a change to "On").
TEST_F(SensorStoreTest, SetManyTellsEachChangeWithItsOwnValue)
{
    QSignalSpy spy(&store, &SensorStore::sensorChanged);
    ASSERT_TRUE(store.setMany({SensorUpdate{51, 1, std::nullopt}, SensorUpdate{51, 0, std::nullopt}}).ok());
    ASSERT_EQ(spy.count(), 2);
    EXPECT_EQ(spy.at(0).at(1).toDouble(), 1);
    EXPECT_EQ(spy.at(0).at(2).toDouble(), 0);
    EXPECT_EQ(spy.at(1).at(1).toDouble(), 0);
    EXPECT_EQ(spy.at(1).at(2).toDouble(), 1);
}

// A change may carry the moment it happened (a real home's message arrived between two steps): it is
// logged then, but never later than now nor before the sensor's previous change.
TEST_F(SensorStoreTest, SetManyKeepsTheTimeEachChangeHappened)
{
    const Millis start = clock.now();
    clock.advance(10 * kSecond);
    ASSERT_TRUE(store.setMany({SensorUpdate{51, 1, std::nullopt, start + 4 * kSecond}}).ok());
    EXPECT_EQ(store.find(51)->changedAt, start + 4 * kSecond);
    EXPECT_EQ(store.valueAt(51, start + 3 * kSecond), 0.0);
    EXPECT_EQ(store.valueAt(51, start + 4 * kSecond), 1.0);
    ASSERT_TRUE(
        store.setMany({SensorUpdate{51, 0, std::nullopt, start + kSecond}}).ok()); // before the last change
    EXPECT_EQ(store.find(51)->changedAt, start + 4 * kSecond);
    ASSERT_TRUE(store.setMany({SensorUpdate{51, 1, std::nullopt, start + kMinute}}).ok()); // after now
    EXPECT_EQ(store.find(51)->changedAt, clock.now());
}

// Issue 18 item 2: changing sensors together with other tables is one helper. A failure half-way rolls
// the tables back and memory follows them, read after the rollback (not inside the transaction, where it
// would still see the undone rows).
TEST_F(SensorStoreTest, AChangeTogetherThatFailsLeavesTablesAndMemoryAsTheyWere)
{
    ASSERT_TRUE(store.set(51, 1).ok());
    SensorDef lamp;
    lamp.id = 60;
    lamp.name = QStringLiteral("Lamp");
    lamp.type = QStringLiteral("state");
    Status s = store.changeTogether([&]() -> Status {
        if (Status d = store.define(lamp); !d)
            return d;
        if (Status r = store.remove(59); !r)
            return r;
        return fail(QStringLiteral("the rest could not be saved"));
    });
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error(), QStringLiteral("the rest could not be saved"));
    EXPECT_EQ(store.find(60), nullptr) << "the sensor made half-way is gone from memory";
    ASSERT_NE(store.find(59), nullptr) << "the sensor removed half-way is back in memory";
    EXPECT_EQ(store.find(51)->value, 1);
    auto freshOpened = ts::test::openStore(*db, clock);
    SensorStore& fresh = *freshOpened;
    EXPECT_EQ(fresh.find(60), nullptr);
    EXPECT_NE(fresh.find(59), nullptr);

    // Nested in another: only the outermost decides, and its success keeps both.
    Status ok = store.changeTogether(
        [&]() -> Status { return store.changeTogether([&] { return store.define(lamp); }); });
    ASSERT_TRUE(ok.ok()) << ok.error().toStdString();
    EXPECT_NE(store.find(60), nullptr);
    EXPECT_NE(ts::test::openStore(*db, clock)->find(60), nullptr);
}

// The store is opened, never constructed half-read: when the sensors cannot be read, open() says why.
TEST(SensorStoreOpen, SaysPlainlyWhenTheSensorsCannotBeRead)
{
    std::unique_ptr<Database> db = test::memoryDb();
    ASSERT_TRUE(db->run(QStringLiteral("ALTER TABLE sensors RENAME TO sensors_elsewhere")).ok());
    Clock clock = Clock::stepped(test::at("2026-12-14 08:00"));
    auto store = SensorStore::open(*db, clock);
    ASSERT_FALSE(store.ok());
    EXPECT_TRUE(store.error().startsWith(QStringLiteral("The house's sensors could not be read:")))
        << store.error().toStdString();
}
