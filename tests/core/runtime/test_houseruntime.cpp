// The house runtime: ticks every 500 ms of house time exactly however it is driven, applies script
// events at their times, resumes a reopened house at the house time it was left at (issue 11 item 4),
// says so when a start is earlier than the stored time, runs the recogniser on learnt activities and
// "tell a carer" into its outbox.
#include "core/house/houseinstaller.h"
#include "core/learning/recorder.h"
#include "core/runtime/houseruntime.h"
#include "core/runtime/savedtime.h"
#include "core/scenario/scriptedworld.h"
#include "support/testdb.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace ts {
namespace {

constexpr int kDoorbell = 59;
constexpr int kTv = 49;
constexpr int kMicrowave = 54;

ScriptEvent setEvent(Millis at, int sensor, double value)
{
    ScriptEvent e;
    e.action = ScriptEvent::Action::Set;
    e.at = at;
    e.sensorId = sensor;
    e.value = value;
    e.source = QStringLiteral("test");
    return e;
}

QByteArray behaviours(const char* userBehaviours)
{
    return QByteArray(R"({"format":"teachshow-behaviours","version":1,"user_behaviours":[)") +
           userBehaviours + "]}";
}

/// "Someone at the door", written by a technical user with no memory: it speaks whenever the doorbell
/// rang within the last minute, so any stale ring it counted would show.
const QByteArray kVisitor = R"({"format":"teachshow-behaviours","version":1,"behaviours":[{"name":"Visitor",
    "priority":30,"conditions":[{"kind":"within","within":"1m","sensor":"Doorbell","value":"Ringing"}],
    "actions":[{"do":"say","text":"There is someone at the door"}]}]})";

struct RuntimeTest : testing::Test
{
    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    ScriptedWorld world{*fx.store, fx.house, fx.clock};
    HouseRuntime runtime{*fx.db, *fx.store, fx.clock, world};
    QList<Millis> ticks;
    QList<HistoryEntry> log;

    void SetUp() override
    {
        ASSERT_TRUE(runtime.open().ok());
        QObject::connect(&runtime, &HouseRuntime::ticking, [this](Millis now) { ticks << now; });
        QObject::connect(&runtime.scheduler(), &Scheduler::recorded,
                         [this](const HistoryEntry& e) { log << e; });
    }
    void expectHalfSeconds(Millis from) const
    {
        ASSERT_FALSE(ticks.isEmpty());
        EXPECT_EQ(ticks.first(), from);
        for (qsizetype i = 1; i < ticks.size(); ++i)
            ASSERT_EQ(ticks[i] - ticks[i - 1], Scheduler::kTickPeriod) << "tick " << i;
    }
    int said(const QString& words) const
    {
        int n = 0;
        for (const HistoryEntry& e : log)
            n += e.event == HistoryEntry::Event::Action && e.detail.contains(words) ? 1 : 0;
        return n;
    }
};

TEST_F(RuntimeTest, TicksEveryHalfSecondOfHouseTimeHoweverItIsDriven)
{
    const Millis start = fx.clock.now();
    runtime.runUntil(start + kMinute);
    EXPECT_EQ(ticks.size(), 121) << "start, +0.5 s ... +60 s";
    for (int i = 0; i < 50; ++i) // one step at a time, as the window's "until" does
        runtime.step();
    runtime.runUntil(fx.clock.now() + 7 * kSecond + 123); // ends between two ticks
    runtime.runUntil(fx.clock.now() + 10 * kSecond);
    expectHalfSeconds(start);
    EXPECT_EQ(runtime.ticks(), ticks.size());
}

TEST_F(RuntimeTest, AJumpTicksAtOnceAndThenEveryHalfSecond)
{
    const Millis target = fx.clock.now() + kHour + 17;
    ASSERT_TRUE(runtime.jumpTo(target));
    EXPECT_FALSE(runtime.jumpTo(target - kSecond)) << "only forward";
    ticks.clear();
    runtime.runUntil(target + 5 * kSecond);
    expectHalfSeconds(target + Scheduler::kTickPeriod);
}

TEST_F(RuntimeTest, ScriptEventsHappenAtTheirTimes)
{
    const Millis start = fx.clock.now();
    runtime.setEvents(
        {setEvent(start + 10 * kSecond + 30, kTv, 1), setEvent(start - kSecond, kMicrowave, 1)});
    runtime.runUntil(start + 10 * kSecond);
    EXPECT_EQ(fx.store->value(kTv), 0.0);
    runtime.runUntil(start + 11 * kSecond);
    EXPECT_EQ(fx.store->value(kTv), 1.0);
    EXPECT_EQ(fx.store->find(kTv)->changedAt, start + 10 * kSecond + 30);
    EXPECT_EQ(fx.store->value(kMicrowave), 0.0) << "an event before the start is skipped";
    EXPECT_TRUE(runtime.problems().isEmpty());
}

TEST_F(RuntimeTest, TellACarerGoesToTheOutbox)
{
    auto n = runtime.behaviours().importJson(behaviours(R"({"template":"whenever","name":"TV on",
        "trigger":{"kind":"sensor","sensor":"TV","value":"On"},
        "actions":[{"do":"tell_carer","contact":"Anna","message":"The TV is on"}]})"),
                                             QStringLiteral("b.json"));
    ASSERT_TRUE(n.ok()) << n.error().toStdString();
    runtime.setEvents({setEvent(fx.clock.now() + kSecond, kTv, 1)});
    runtime.runUntil(fx.clock.now() + kMinute);
    auto messages = runtime.outbox().messages();
    ASSERT_TRUE(messages.ok());
    ASSERT_FALSE(messages->isEmpty());
    EXPECT_EQ(messages->first().contact, QStringLiteral("Anna"));
    EXPECT_EQ(messages->first().behaviourName.isEmpty(), false);
    for (const HistoryEntry& e : log)
        EXPECT_NE(e.event, HistoryEntry::Event::Failed) << e.reason.toStdString();
}

// Issue 18 item 3: "Test it" finds a skill by its name regardless of case, as the scheduler does (it
// looked the name up exactly, so a step saved as "tell ANNA" ran on its own and failed when tested).
TEST_F(RuntimeTest, TestingABehaviourFindsItsSkillAsTheSchedulerDoes)
{
    auto n = runtime.behaviours().importJson(R"({"format":"teachshow-behaviours","version":1,
        "skills":[{"name":"Tell Anna","actions":[{"do":"tell_carer","contact":"Anna","message":"Hello"}]}],
        "behaviours":[{"name":"Door","priority":30,
            "conditions":[{"kind":"sensor","sensor":"Doorbell","value":"Ringing"}],
            "actions":[{"do":"skill","skill":"tell ANNA"}]}]})",
                                             QStringLiteral("b.json"));
    ASSERT_TRUE(n.ok()) << n.error().toStdString();
    const Behaviour* door = nullptr;
    for (const Behaviour& b : runtime.scheduler().behaviours())
        if (b.name == QLatin1String("Door"))
            door = &b;
    ASSERT_NE(door, nullptr);
    ASSERT_NE(runtime.scheduler().skill(QStringLiteral("TELL anna")), nullptr);
    runtime.tryOut(*door, QStringLiteral("tested"));
    runtime.runUntil(fx.clock.now() + 10 * kSecond);
    auto messages = runtime.outbox().messages();
    ASSERT_TRUE(messages.ok());
    ASSERT_EQ(messages->size(), 1);
    EXPECT_EQ(messages->first().message, QStringLiteral("Hello"));
}

TEST_F(RuntimeTest, ALearntActivitySetsItsSensorBeforeTheBehavioursRun)
{
    // Taught as Show Me does: record it, record what it is not, learn.
    learn::Recorder recorder(runtime.activities());
    QObject::connect(&runtime, &HouseRuntime::ticking, [&](Millis now) { recorder.onTick(now); });
    ASSERT_TRUE(fx.store->set(kMicrowave, 1).ok());
    ASSERT_TRUE(recorder.start(QStringLiteral("Preparing food")).ok());
    runtime.runUntil(fx.clock.now() + kMinute);
    ASSERT_TRUE(recorder.finishLevel().ok());
    ASSERT_TRUE(fx.store->set(kMicrowave, 0).ok());
    ASSERT_TRUE(recorder.startNegative().ok());
    runtime.runUntil(fx.clock.now() + kMinute);
    ASSERT_TRUE(recorder.finishLevel().ok());
    const learn::Activity food = *runtime.activities().findByName(QStringLiteral("Preparing food"));
    auto model = learn::ActivityTrainer(runtime.activities()).train(food.id);
    ASSERT_TRUE(model.ok()) << model.error().toStdString();
    runtime.recogniser().setModel(std::move(model).value());

    auto n = runtime.behaviours().importJson(behaviours(R"({"template":"whenever","name":"Meal",
        "trigger":{"kind":"activity","activity":"Preparing food"},
        "actions":[{"do":"say","text":"Shall I carry your meal?"}]})"),
                                             QStringLiteral("b.json"));
    ASSERT_TRUE(n.ok()) << n.error().toStdString();
    runtime.runUntil(fx.clock.now() + kMinute);
    EXPECT_EQ(said(QStringLiteral("carry your meal")), 0);
    runtime.setEvents({setEvent(fx.clock.now() + kSecond, kMicrowave, 1)});
    runtime.runUntil(fx.clock.now() + kMinute);
    EXPECT_EQ(fx.store->value(food.sensorId), 1.0);
    EXPECT_EQ(said(QStringLiteral("carry your meal")), 1);
}

/// A house on a database file, opened at `start` (as a window opens at the wall clock).
struct FileHouse
{
    FileHouse(const QString& path, Millis start, HouseRuntimeOptions options = defaultRuntimeOptions())
        : db(Database::open(path).value()), clock(Clock::stepped(start)), house(test::robotHouse())
    {
        store = ts::test::openStore(*db, clock);
        EXPECT_TRUE(houseinstaller::install(*db, *store, house).ok());
        world = std::make_unique<ScriptedWorld>(*store, house, clock);
        runtime = std::make_unique<HouseRuntime>(*db, *store, clock, *world, options);
        Status s = runtime->open();
        EXPECT_TRUE(s.ok()) << s.error().toStdString();
        QObject::connect(&runtime->scheduler(), &Scheduler::recorded, [this](const HistoryEntry& e) {
            if (e.event == HistoryEntry::Event::Action &&
                e.detail.contains(QStringLiteral("someone at the door")))
                ++visitors;
        });
    }
    std::unique_ptr<Database> db;
    Clock clock;
    HouseModel house;
    std::unique_ptr<SensorStore> store;
    std::unique_ptr<ScriptedWorld> world;
    std::unique_ptr<HouseRuntime> runtime;
    int visitors = 0;
};

TEST(RuntimeRestartTest, AReopenedHouseResumesAndNothingFiresFromTheOldEvents)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("house.db"));
    const Millis start = test::at("2026-12-14 10:00");
    Millis left = 0;
    {
        FileHouse h(path, start);
        ASSERT_TRUE(h.runtime->behaviours().importJson(kVisitor, QStringLiteral("b.json")).ok());
        ScriptEvent bell;
        bell.action = ScriptEvent::Action::Press;
        bell.sensorId = kDoorbell;
        bell.at = start + 5 * kHour; // run at 600x: house time is far ahead of the wall clock
        h.runtime->setEvents({bell});
        h.runtime->runUntil(start + 5 * kHour + 5 * kMinute);
        EXPECT_GE(h.visitors, 1);
        left = h.clock.now();
    }
    EXPECT_EQ(savedtime::load(*Database::open(path).value()), left);

    FileHouse again(path, start + kMinute); // the window starts at the wall clock
    EXPECT_EQ(again.clock.now(), left) << "resumes from the house time it was left at";
    again.runtime->runUntil(left + 10 * kMinute);
    EXPECT_EQ(again.visitors, 0) << "the bell rang before the restart: no new visitor";
}

TEST(RuntimeRestartTest, AStartBeforeTheStoredTimeSaysSoAndIgnoresTheStaleEvents)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("house.db"));
    const Millis start = test::at("2026-12-14 10:00");
    {
        FileHouse h(path, start);
        ASSERT_TRUE(h.runtime->behaviours().importJson(kVisitor, QStringLiteral("b.json")).ok());
        ASSERT_TRUE(h.runtime->jumpTo(start + 5 * kHour));
        ASSERT_TRUE(h.store->set(kDoorbell, 1).ok());
        h.runtime->runUntil(start + 5 * kHour + 10 * kSecond);
        EXPECT_GE(h.visitors, 1);
    }
    HouseRuntimeOptions experiment = defaultRuntimeOptions();
    experiment.resume = false; // as `teachshow simulate --start` does
    FileHouse again(path, start + 5 * kHour - 30 * kSecond, experiment);
    ASSERT_EQ(again.runtime->notices().size(), 1);
    EXPECT_TRUE(again.runtime->notices().first().contains(QStringLiteral("moved backwards")));
    again.runtime->runUntil(start + 5 * kHour - kSecond);
    EXPECT_EQ(again.visitors, 0) << "the bell of the later run is not a visitor now";
}

TEST(RuntimeRestartTest, AHouseThatDidNotRunWritesNothing)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("house.db"));
    {
        FileHouse h(path, test::at("2026-12-14 10:00"));
    }
    EXPECT_FALSE(savedtime::load(*Database::open(path).value()).has_value());
}

} // namespace
} // namespace ts
