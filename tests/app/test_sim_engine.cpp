// The engine drives the Box2D simulation: taught behaviours make the simulated robot really move
// and speak at the right times (issues 3 and 4 together, as `teachshow simulate` runs them).
#include "behaviour/behaviourservice.h"
#include "behaviour/history.h"
#include "behaviour/houseindex.h"
#include "behaviour/outbox.h"
#include "behaviour/scheduler.h"
#include "scenario/runner.h"
#include "sim/simworld.h"
#include "support/testdb.h"

#include <QFile>

#include <gtest/gtest.h>

using namespace ts;

namespace {

struct SimEngineTest : testing::Test
{
    test::HouseFixture f{test::at("2026-12-14 08:00")};
    HouseIndex index{*f.db, *f.store};
    BehaviourService service{*f.db, *f.store, index};
    sim::SimWorld world{f.house, *f.store, f.clock};
    ActionHistory history{*f.db};
    Outbox outbox{*f.db};
    Scheduler scheduler{*f.store, index, world.robot(), 1};
    QList<HistoryEntry> entries;
    QList<std::pair<Millis, double>> robotPlaces; // (time, place) every change

    void SetUp() override
    {
        ASSERT_TRUE(service.ensureBuiltInSkills().ok());
        scheduler.setHistory(&history);
        scheduler.setOutbox(&outbox);
        QObject::connect(&scheduler, &Scheduler::recorded, [this](const HistoryEntry& e) { entries.append(e); });
        QObject::connect(f.store.get(), &SensorStore::sensorChanged, [this](int id, double v, double, Millis at) {
            if (id == sensorid::kRobotPlace)
                robotPlaces.append({at, v});
        });
    }

    void import(const char* file)
    {
        QFile in(QStringLiteral(TEACHSHOW_SOURCE_DIR "/resources/scenarios/") + QLatin1String(file));
        ASSERT_TRUE(in.open(QIODevice::ReadOnly)) << file;
        auto n = service.importJson(in.readAll(), QLatin1String(file));
        ASSERT_TRUE(n.ok()) << n.error().toStdString();
        ASSERT_TRUE(scheduler.reload().ok());
    }

    QList<HistoryEntry> spoken(const QString& words) const
    {
        QList<HistoryEntry> out;
        for (const HistoryEntry& e : entries)
            if (e.event == HistoryEntry::Event::Action && e.detail.contains(QStringLiteral("say")) &&
                e.detail.contains(words))
                out.append(e);
        return out;
    }

    double placeAt(Millis t) const
    {
        double place = 5; // starts at the charging station
        for (const auto& [at, v] : robotPlaces)
            if (at <= t)
                place = v;
        return place;
    }
};

} // namespace

TEST_F(SimEngineTest, MedicineReminderDrivesTheSimulatedRobotToTheTableAtNoon)
{
    import("medicine.behaviours.json");
    ScenarioRunner runner(world, scheduler, f.clock);
    runner.runUntil(test::at("2026-12-14 13:00"));

    const auto yellow = spoken(QStringLiteral("yellow pills"));
    ASSERT_FALSE(yellow.isEmpty());
    // The first reminder comes after the robot drove to the table: after noon, within a minute.
    EXPECT_GE(yellow.first().at, test::at("2026-12-14 12:00"));
    EXPECT_LT(yellow.first().at, test::at("2026-12-14 12:01"));
    // It really moved there in the physics world ...
    EXPECT_EQ(placeAt(test::at("2026-12-14 11:59")), 5);
    EXPECT_EQ(placeAt(yellow.first().at), 15); // Dining Room Table
    const QPointF pos = world.simRobot().position();
    EXPECT_NEAR(pos.x(), 2.27, 0.35);
    EXPECT_NEAR(pos.y(), 1.04, 0.35);
    // ... and said nothing before noon.
    for (const HistoryEntry& e : entries)
        EXPECT_GE(e.at, test::at("2026-12-14 12:00")) << e.detail.toStdString();
}
