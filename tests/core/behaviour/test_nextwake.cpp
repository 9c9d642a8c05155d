// Scheduler::nextWake and the scripted world's nextChange: two of the answers the house runtime
// combines to jump over time in which nothing can happen (tests/core/runtime/test_runtimejump.cpp).
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/houseindex.h"
#include "core/behaviour/scheduler.h"
#include "core/scenario/scriptedworld.h"
#include "support/testdb.h"
#include "support/testindex.h"

#include <QJsonDocument>
#include <gtest/gtest.h>

namespace ts {
namespace {

struct NextWakeTest : testing::Test
{
    NextWakeTest()
    {
        index = ts::test::openIndex(*fx.db, *fx.store);
        world = std::make_unique<ScriptedWorld>(*fx.store, fx.house, fx.clock);
        history = std::make_unique<ActionHistory>(*fx.db);
        scheduler = std::make_unique<Scheduler>(*fx.store, *index, world->robot(), 1);
        scheduler->setHistory(history.get());
        QObject::connect(scheduler.get(), &Scheduler::recorded, [this](const HistoryEntry& e) { log << e; });
    }
    ConditionPtr cond(const char* json)
    {
        auto c = ConditionFactory::instance().create(QJsonDocument::fromJson(json).object(), *index,
                                                     QStringLiteral("c"));
        EXPECT_TRUE(c.ok()) << c.error().toStdString();
        return *c;
    }
    Behaviour behaviour(int id, QList<ConditionPtr> pre, QList<ActionPtr> actions)
    {
        Behaviour b;
        b.id = id;
        b.name = QStringLiteral("b%1").arg(id);
        b.preconditions = pre;
        b.actions = actions;
        return b;
    }
    /// Advances the clock and the world by d, then ticks.
    void tickAfter(Millis d)
    {
        fx.clock.advance(d);
        world->step(d);
        scheduler->tick();
    }
    Millis now() const { return fx.clock.now(); }

    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    std::unique_ptr<HouseIndex> index;
    std::unique_ptr<ScriptedWorld> world;
    std::unique_ptr<ActionHistory> history;
    std::unique_ptr<Scheduler> scheduler;
    QList<HistoryEntry> log;
};

TEST_F(NextWakeTest, NewBehavioursAreLookedAtBeforeAnyJump)
{
    scheduler->setBehaviours({behaviour(1, {cond(R"({"kind":"time","at":"14:00"})")}, {makeWait(kMinute)})});
    EXPECT_LE(scheduler->nextWake(), now() + 1);
    scheduler->tick();
    EXPECT_EQ(scheduler->nextWake(), test::at("2026-12-14 14:00"));
    scheduler->setBehaviours({behaviour(2, {}, {makeWait(kMinute)})});
    EXPECT_LE(scheduler->nextWake(), now() + 1);
}

TEST_F(NextWakeTest, AQuietTickWakesAtTheEarliestTimedCondition)
{
    ASSERT_TRUE(fx.store->set(49, 1).ok()); // the TV on at 08:00
    scheduler->setBehaviours(
        {behaviour(1, {cond(R"({"kind":"time","at":"14:00"})")}, {makeWait(kMinute)}),
         behaviour(2, {cond(R"({"kind":"held","for":"20m","sensor":"TV","value":1})")}, {makeWait(kMinute)}),
         behaviour(3, {cond(R"({"kind":"sensor","sensor":"Kettle","value":1})")}, {makeWait(kMinute)})});
    tickAfter(Scheduler::kTickPeriod);
    EXPECT_TRUE(log.isEmpty());
    EXPECT_EQ(scheduler->nextWake(), test::at("2026-12-14 08:20"));
    // A sensor changed since the tick: the next tick must look.
    ASSERT_TRUE(fx.store->set(51, 1).ok());
    EXPECT_EQ(scheduler->nextWake(), now() + 1);
}

TEST_F(NextWakeTest, ARunningWaitWakesWhenItEnds)
{
    scheduler->setBehaviours(
        {behaviour(1, {cond(R"({"kind":"time","from":"08:00","to":"12:00"})")}, {makeWait(10 * kMinute)})});
    tickAfter(0);
    ASSERT_NE(scheduler->running(), nullptr);
    const Millis started = now();
    EXPECT_EQ(scheduler->nextWake(), started + 1); // it started: something happened
    tickAfter(Scheduler::kTickPeriod);
    EXPECT_EQ(scheduler->nextWake(), started + 10 * kMinute);
}

TEST_F(NextWakeTest, AFailedBehaviourWakesWhenItsBackOffEnds)
{
    auto place = index->locationRef(QStringLiteral("Hall Entrance"), QStringLiteral("place"), {});
    ASSERT_TRUE(place.ok());
    world->scriptedRobot().setUnreachable(*place, true);
    scheduler->setBehaviours({behaviour(1, {}, {makeMoveTo(*place)})});
    tickAfter(0);
    ASSERT_FALSE(log.isEmpty());
    EXPECT_EQ(log.last().event, HistoryEntry::Event::Failed);
    const Millis failed = now();
    EXPECT_EQ(scheduler->nextWake(), failed + 1);
    tickAfter(Scheduler::kTickPeriod);
    EXPECT_EQ(scheduler->nextWake(), failed + kMinute);
}

TEST_F(NextWakeTest, TheScriptedWorldChangesWhenAPulseOrACommandEnds)
{
    EXPECT_EQ(world->nextChange(), kNever);
    ScriptEvent press;
    press.action = ScriptEvent::Action::Press;
    press.sensorId = 59; // the doorbell
    ASSERT_TRUE(world->apply(press).ok());
    const Millis release = world->nextChange();
    EXPECT_GT(release, now());
    const quint64 id = world->robot().start(RobotCommand::say(QStringLiteral("Hello there")));
    EXPECT_EQ(world->nextChange(),
              std::min(release, now() + ScriptedRobot::speechTime(QStringLiteral("Hello there"))));
    fx.clock.advance(10 * kSecond);
    world->step(10 * kSecond);
    EXPECT_TRUE(world->robot().status(id).finished());
    EXPECT_EQ(world->nextChange(), kNever);
}

} // namespace
} // namespace ts
