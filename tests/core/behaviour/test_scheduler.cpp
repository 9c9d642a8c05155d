// The scheduler's rules (paper III-B11, DESIGN.md section 8): priority, seeded ties, pre-emption,
// non-interruptible behaviours, stop-on-false, post-conditions, failures, skills as guarded sequences.
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/houseindex.h"
#include "core/behaviour/outbox.h"
#include "core/behaviour/scheduler.h"
#include "core/scenario/scriptedworld.h"
#include "support/testdb.h"
#include "support/testindex.h"

#include <QJsonDocument>
#include <gtest/gtest.h>

namespace ts {
namespace {

struct SchedulerTest : testing::Test
{
    SchedulerTest()
    {
        SensorDef flag;
        flag.id = 700;
        flag.name = QStringLiteral("Not yet reminded");
        flag.kind = SensorKind::Semantic;
        flag.type = QStringLiteral("state");
        EXPECT_TRUE(fx.store->define(flag).ok());
        index = ts::test::openIndex(*fx.db, *fx.store);
        world = std::make_unique<ScriptedWorld>(*fx.store, fx.house, fx.clock);
        history = std::make_unique<ActionHistory>(*fx.db);
        makeScheduler(1);
    }
    void makeScheduler(quint64 seed)
    {
        scheduler = std::make_unique<Scheduler>(*fx.store, *index, world->robot(), seed);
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
    Behaviour behaviour(int id, const QString& name, int priority, QList<ConditionPtr> pre,
                        QList<ActionPtr> actions)
    {
        Behaviour b;
        b.id = id;
        b.name = name;
        b.priority = priority;
        b.preconditions = pre;
        b.actions = actions;
        return b;
    }
    void set(int sensor, double v) { ASSERT_TRUE(fx.store->set(sensor, v).ok()); }
    /// Ticks n times, 500 ms apart, as the runner does.
    void ticks(int n)
    {
        for (int i = 0; i < n; ++i) {
            fx.clock.advance(Scheduler::kTickPeriod);
            world->step(Scheduler::kTickPeriod);
            scheduler->tick();
        }
    }
    int count(HistoryEntry::Event e, const QString& name) const
    {
        int n = 0;
        for (const HistoryEntry& h : log)
            n += h.event == e && h.behaviourName == name ? 1 : 0;
        return n;
    }
    const HistoryEntry* last(HistoryEntry::Event e) const
    {
        for (auto it = log.crbegin(); it != log.crend(); ++it)
            if (it->event == e)
                return &*it;
        return nullptr;
    }

    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    std::unique_ptr<HouseIndex> index;
    std::unique_ptr<ScriptedWorld> world;
    std::unique_ptr<ActionHistory> history;
    std::unique_ptr<Scheduler> scheduler;
    QList<HistoryEntry> log;
};

const char* kTvOn = R"({"kind":"sensor","sensor":"TV","value":"On"})";
const char* kKettleOn = R"({"kind":"sensor","sensor":"Kettle","value":"On"})";

TEST_F(SchedulerTest, HighestPriorityEligibleBehaviourRuns)
{
    scheduler->setBehaviours(
        {behaviour(1, QStringLiteral("low"), 30, {cond(kTvOn)}, {makeWait(kMinute)}),
         behaviour(2, QStringLiteral("high"), 50, {cond(kTvOn)}, {makeWait(kMinute)}),
         behaviour(3, QStringLiteral("never"), 90, {cond(kKettleOn)}, {makeWait(kMinute)})});
    ticks(2);
    EXPECT_EQ(scheduler->running(), nullptr);
    set(49, 1);
    ticks(1);
    ASSERT_NE(scheduler->running(), nullptr);
    EXPECT_EQ(scheduler->running()->name, QStringLiteral("high"));
    EXPECT_EQ(count(HistoryEntry::Event::Started, QStringLiteral("low")), 0);
    EXPECT_EQ(last(HistoryEntry::Event::Started)->reason, QStringLiteral("the TV is On"));
}

TEST_F(SchedulerTest, TiesAreBrokenAtRandomAndReproduciblyBySeed)
{
    QHash<QString, int> wins;
    QHash<quint64, QString> firstRun;
    for (quint64 seed = 1; seed <= 200; ++seed) {
        for (int repeat = 0; repeat < 2; ++repeat) {
            makeScheduler(seed);
            scheduler->setBehaviours({behaviour(1, QStringLiteral("a"), 30, {}, {makeWait(kMinute)}),
                                      behaviour(2, QStringLiteral("b"), 30, {}, {makeWait(kMinute)}),
                                      behaviour(3, QStringLiteral("c"), 30, {}, {makeWait(kMinute)})});
            scheduler->tick();
            ASSERT_NE(scheduler->running(), nullptr);
            const QString name = scheduler->running()->name;
            if (repeat == 0) {
                firstRun.insert(seed, name);
                ++wins[name];
            } else {
                EXPECT_EQ(name, firstRun.value(seed)) << "seed " << seed;
            }
        }
    }
    for (const char* n : {"a", "b", "c"})
        EXPECT_GT(wins.value(QString::fromLatin1(n)), 40) << n;
}

TEST_F(SchedulerTest, StrictlyHigherPriorityPreemptsAnInterruptibleBehaviour)
{
    scheduler->setBehaviours(
        {behaviour(1, QStringLiteral("low"), 30, {},
                   {makeSay(QStringLiteral("a long story about the old days")), makeWait(10 * kMinute)}),
         behaviour(2, QStringLiteral("same"), 30, {cond(kTvOn)}, {makeWait(kMinute)}),
         behaviour(3, QStringLiteral("high"), 50, {cond(kKettleOn)}, {makeWait(kMinute)})});
    ticks(1);
    ASSERT_EQ(scheduler->running()->name, QStringLiteral("low"));
    EXPECT_EQ(fx.store->value(sensorid::kRobotSpeaking), 1.0);
    set(49, 1); // equal priority: no pre-emption
    ticks(4);
    EXPECT_EQ(scheduler->running()->name, QStringLiteral("low"));
    set(51, 1);
    ticks(1);
    EXPECT_EQ(scheduler->running()->name, QStringLiteral("high"));
    ASSERT_NE(last(HistoryEntry::Event::Preempted), nullptr);
    EXPECT_EQ(last(HistoryEntry::Event::Preempted)->behaviourName, QStringLiteral("low"));
    EXPECT_EQ(last(HistoryEntry::Event::Preempted)->reason,
              QStringLiteral("“high” (priority 50) has a higher priority"));
    EXPECT_EQ(fx.store->value(sensorid::kRobotSpeaking), 0.0) << "the pre-empted speech is cancelled";
}

TEST_F(SchedulerTest, NonInterruptibleBehaviourFinishesFirst)
{
    Behaviour low = behaviour(1, QStringLiteral("taps"), 30, {}, {makeWait(2 * kMinute)});
    low.interruptible = false;
    scheduler->setBehaviours(
        {low, behaviour(2, QStringLiteral("high"), 50, {cond(kKettleOn)}, {makeWait(kMinute)})});
    ticks(1);
    set(51, 1);
    ticks(200);
    EXPECT_EQ(scheduler->running()->name, QStringLiteral("taps"));
    EXPECT_EQ(count(HistoryEntry::Event::Preempted, QStringLiteral("taps")), 0);
    ticks(50);
    EXPECT_EQ(count(HistoryEntry::Event::Completed, QStringLiteral("taps")), 1);
    EXPECT_EQ(scheduler->running()->name, QStringLiteral("high"));
}

TEST_F(SchedulerTest, RunningBehaviourStopsWhenAPreconditionFails)
{
    scheduler->setBehaviours({behaviour(1, QStringLiteral("tv"), 30, {cond(kTvOn)},
                                        {makeMoveTo(42), makeSay(QStringLiteral("never said"))})});
    set(49, 1);
    ticks(2);
    ASSERT_NE(scheduler->running(), nullptr);
    EXPECT_EQ(fx.store->value(sensorid::kRobotMoving), 1.0);
    set(49, 0);
    ticks(1);
    EXPECT_EQ(scheduler->running(), nullptr);
    ASSERT_NE(last(HistoryEntry::Event::Stopped), nullptr);
    EXPECT_EQ(last(HistoryEntry::Event::Stopped)->reason, QStringLiteral("the TV is On no longer holds"));
    EXPECT_EQ(fx.store->value(sensorid::kRobotMoving), 0.0) << "the drive is cancelled";
    ticks(100);
    for (const HistoryEntry& e : log)
        EXPECT_FALSE(e.detail.contains(QStringLiteral("never said")));
}

TEST_F(SchedulerTest, OwnPostConditionDoesNotStopTheBehaviourAndItFiresOnce)
{
    set(700, 1);
    scheduler->setBehaviours(
        {behaviour(1, QStringLiteral("remind"), 30, {cond(R"({"kind":"semantic","sensor":700,"value":1})")},
                   {makeSet(700, 0), makeSay(QStringLiteral("Have you taken your medicine?"))})});
    ticks(60);
    EXPECT_EQ(count(HistoryEntry::Event::Started, QStringLiteral("remind")), 1);
    EXPECT_EQ(count(HistoryEntry::Event::Completed, QStringLiteral("remind")), 1);
    EXPECT_EQ(count(HistoryEntry::Event::Stopped, QStringLiteral("remind")), 0);
}

TEST_F(SchedulerTest, FailedActionEndsTheBehaviourWithItsReason)
{
    world->scriptedRobot().setUnreachable(42, true);
    scheduler->setBehaviours({behaviour(1, QStringLiteral("door"), 30, {cond(kTvOn)},
                                        {makeMoveTo(42), makeSay(QStringLiteral("not reached"))})});
    set(49, 1);
    ticks(1);
    ASSERT_NE(last(HistoryEntry::Event::Failed), nullptr);
    EXPECT_EQ(last(HistoryEntry::Event::Failed)->reason,
              QStringLiteral(
                  "could not go to the Front door: the Front door cannot be reached: the way is blocked"));
    EXPECT_EQ(scheduler->running(), nullptr);
    auto stored = history->between(0, fx.clock.now() + 1);
    ASSERT_TRUE(stored.ok());
    EXPECT_EQ(stored->size(), log.size());
    EXPECT_EQ(stored->last().event, HistoryEntry::Event::Failed);
}

TEST_F(SchedulerTest, DisabledBehavioursAndSkillsDoNotRunOnTheirOwn)
{
    Behaviour off = behaviour(1, QStringLiteral("off"), 30, {}, {makeWait(kMinute)});
    off.enabled = false;
    Behaviour skill = behaviour(2, QStringLiteral("a skill"), 30, {}, {makeWait(kMinute)});
    skill.isSkill = true;
    scheduler->setBehaviours({off, skill});
    ticks(10);
    EXPECT_TRUE(log.isEmpty());
}

TEST_F(SchedulerTest, SkillGuardsSkipASkillWhoseConditionsDoNotHold)
{
    Behaviour lower = behaviour(10, QStringLiteral("lower the tray if it is empty"), 30,
                                {cond(R"({"kind":"tray","state":"empty"})")}, {makeTray(false)});
    lower.isSkill = true;
    Behaviour come =
        behaviour(11, QStringLiteral("come to me"), 30, {},
                  {makeGoToPerson(), makeSkill(QStringLiteral("lower the tray if it is empty"))});
    come.isSkill = true;
    set(sensorid::kTrayRaised, 1);
    set(sensorid::kTrayFull, 1);
    scheduler->setBehaviours(
        {lower, come,
         behaviour(1, QStringLiteral("go"), 30, {cond(kTvOn)}, {makeSkill(QStringLiteral("come to me"))})});
    set(49, 1);
    ticks(120);
    EXPECT_EQ(fx.store->value(sensorid::kTrayRaised), 1.0) << "something is on the tray: it stays up";
    EXPECT_GE(count(HistoryEntry::Event::Completed, QStringLiteral("go")), 1);
    set(sensorid::kTrayFull, 0);
    set(49, 0);
    ticks(2);
    set(49, 1);
    ticks(120);
    EXPECT_EQ(fx.store->value(sensorid::kTrayRaised), 0.0);
}

TEST_F(SchedulerTest, TellingACarerPutsTheMessageInTheOutbox)
{
    Outbox outbox(*fx.db);
    scheduler->setOutbox(&outbox);
    scheduler->setBehaviours(
        {behaviour(1, QStringLiteral("bed"), 30, {cond(kTvOn)},
                   {makeTellCarer(QStringLiteral("Anna"), QStringLiteral("Ça va? Still in bed"))})});
    set(49, 1);
    ticks(1);
    auto messages = outbox.messages();
    ASSERT_TRUE(messages.ok());
    ASSERT_GE(messages->size(), 1);
    EXPECT_EQ(messages->first().contact, QStringLiteral("Anna"));
    EXPECT_EQ(messages->first().message, QStringLiteral("Ça va? Still in bed"));
    EXPECT_EQ(messages->first().status, QStringLiteral("queued"));
}

TEST_F(SchedulerTest, SqlEvaluationChoosesTheSameAsFastEvaluation)
{
    const QList<Behaviour> list{
        behaviour(1, QStringLiteral("tv"), 30, {cond(kTvOn)}, {makeWait(kMinute)}),
        behaviour(2, QStringLiteral("kettle"), 40, {cond(kKettleOn)}, {makeWait(kMinute)})};
    scheduler->setBehaviours(list);
    set(49, 1);
    set(51, 1);
    for (auto mode : {Scheduler::Evaluation::Fast, Scheduler::Evaluation::Sql}) {
        scheduler->setEvaluation(mode);
        for (const Behaviour& b : list)
            EXPECT_TRUE(scheduler->isEligible(b));
    }
    scheduler->setEvaluation(Scheduler::Evaluation::Sql);
    ticks(1);
    EXPECT_EQ(scheduler->running()->name, QStringLiteral("kettle"));
}

} // namespace
} // namespace ts

namespace ts {
namespace {

TEST_F(SchedulerTest, AFailedBehaviourWaitsLongerEachTimeBeforeTryingAgain)
{
    world->scriptedRobot().setUnreachable(42, true);
    scheduler->setBehaviours({behaviour(1, QStringLiteral("door"), 30, {cond(kTvOn)}, {makeMoveTo(42)})});
    set(49, 1);
    ticks(2 * 60 * 60); // an hour with the TV on and the place unreachable
    // Tried at 0, +1, +3, +7, +15, +31 minutes: never every tick.
    EXPECT_EQ(count(HistoryEntry::Event::Failed, QStringLiteral("door")), 6);
    ASSERT_NE(last(HistoryEntry::Event::Failed), nullptr);
    EXPECT_EQ(last(HistoryEntry::Event::Failed)->detail,
              QStringLiteral("it will try again after 30 minutes, at 09:01 at the earliest"));
    // Once the way is clear it succeeds at its next try, not before.
    world->scriptedRobot().setUnreachable(42, false);
    ticks(2 * 60 * 10); // to 09:10
    EXPECT_GE(count(HistoryEntry::Event::Completed, QStringLiteral("door")), 1);
    EXPECT_EQ(count(HistoryEntry::Event::Failed, QStringLiteral("door")), 6);
}

} // namespace
} // namespace ts
