// Fetch and carry through the one runtime (issue 15): "bring me the pills box" with and without driving,
// the person moving the cup while the robot is on its way (a new plan), a "no plan" a carer can read, and
// the paper's opening example (microwave on: to the kitchen; off: the meal carried to the table).
#include "core/house/houseobjects.h"
#include "core/runtime/houseruntime.h"
#include "core/scenario/scriptedworld.h"
#include "support/testdb.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace ts {
namespace {

constexpr int kCup = 120, kPills = 123, kMeal = 126;
constexpr int kMicrowave = 54;
constexpr int kSmallCupboard = 18, kTable = 15, kInKitchen = 40, kSofaSeat = 50, kKitchenEntrance = 7;

ScriptEvent event(ScriptEvent::Action a, Millis at, int sensor = 0, int place = 0, double value = 0)
{
    ScriptEvent e;
    e.action = a;
    e.at = at;
    e.sensorId = sensor;
    e.placeId = place;
    e.value = value;
    e.source = QStringLiteral("test");
    return e;
}

QByteArray behaviours(const char* list)
{
    return QByteArray(R"({"format":"teachshow-behaviours","version":1,"behaviours":[)") + list + "]}";
}

struct FetchTest : testing::Test
{
    test::HouseFixture fx{test::at("2026-12-14 12:00")};
    ScriptedWorld world{*fx.store, fx.house, fx.clock};
    HouseRuntime runtime{*fx.db, *fx.store, fx.clock, world};
    QList<HistoryEntry> log;

    void SetUp() override
    {
        ASSERT_TRUE(runtime.open().ok());
        QObject::connect(&runtime.scheduler(), &Scheduler::recorded,
                         [this](const HistoryEntry& e) { log << e; });
        world.scriptedRobot().setPersonLocator(
            [this] { return std::optional<QPointF>(world.personPosition()); });
    }
    void import(const char* list)
    {
        auto n = runtime.behaviours().importJson(behaviours(list), QStringLiteral("b.json"));
        ASSERT_TRUE(n.ok()) << n.error().toStdString();
    }
    /// The robot drives somewhere first, with nothing else going on.
    void robotTo(int place)
    {
        const quint64 id = world.robot().start(RobotCommand::moveTo(place));
        for (int i = 0; i < 1000 && !world.robot().status(id).finished(); ++i)
            runtime.runUntil(fx.clock.now() + kSecond);
        ASSERT_EQ(world.robot().status(id).state, CommandStatus::State::Succeeded);
    }
    const HistoryEntry* find(const QString& detail) const
    {
        for (const HistoryEntry& e : log)
            if (e.detail.contains(detail))
                return &e;
        return nullptr;
    }
    /// The step recorded with exactly this text.
    const HistoryEntry* step(const QString& detail) const
    {
        for (const HistoryEntry& e : log)
            if (e.detail == detail)
                return &e;
        return nullptr;
    }
    int count(const QString& detail) const
    {
        int n = 0;
        for (const HistoryEntry& e : log)
            n += e.detail.contains(detail) ? 1 : 0;
        return n;
    }
    double value(int id) const { return fx.store->value(id).value_or(-99); }
    QString dump() const
    {
        QString s;
        for (const HistoryEntry& e : log)
            s += QStringLiteral("%1 %2 | %3\n").arg(historyEventName(e.event), e.detail, e.reason);
        return s;
    }
};

constexpr char kBringPills[] = R"({"name":"Pills","priority":30,
    "conditions":[{"kind":"sensor","sensor":"Microwave door","value":"Open"}],
    "actions":[{"do":"bring","object":"pills box"}]})";

TEST_F(FetchTest, BringsThePillsBoxWithoutDrivingWhenAlreadyThere)
{
    robotTo(kSmallCupboard);
    ASSERT_TRUE(runtime.jumpTo(fx.clock.now() + kSecond));
    ASSERT_TRUE(world.apply(event(ScriptEvent::Action::Sit, fx.clock.now(), 0, kSofaSeat)));
    import(kBringPills);
    runtime.setEvents({event(ScriptEvent::Action::Set, fx.clock.now() + kSecond, 62, 0, 1)});
    runtime.runUntil(fx.clock.now() + 3 * kMinute);
    ASSERT_TRUE(find(QStringLiteral("plan to bring me the pills box"))) << dump().toStdString();
    EXPECT_FALSE(find(QStringLiteral("go to the Small cupboard"))) << dump().toStdString();
    const HistoryEntry* grasp = step(QStringLiteral("pick up the pills box onto the tray"));
    ASSERT_TRUE(grasp) << dump().toStdString();
    EXPECT_EQ(grasp->reason, QStringLiteral("because the pills box was here at the Small cupboard"));
    EXPECT_TRUE(find(QStringLiteral("offer the pills box on the tray")));
    EXPECT_EQ(value(kPills), houseobjects::kWithPerson) << dump().toStdString();
    EXPECT_EQ(count(QStringLiteral("plan again")), 0);
}

TEST_F(FetchTest, DrivesToThePillsBoxWhenElsewhere)
{
    ASSERT_TRUE(world.apply(event(ScriptEvent::Action::Sit, fx.clock.now(), 0, kSofaSeat)));
    import(kBringPills);
    runtime.setEvents({event(ScriptEvent::Action::Set, fx.clock.now() + kSecond, 62, 0, 1)});
    runtime.runUntil(fx.clock.now() + 3 * kMinute);
    const HistoryEntry* drive = step(QStringLiteral("go to the Small cupboard"));
    ASSERT_TRUE(drive) << dump().toStdString();
    EXPECT_EQ(drive->reason, QStringLiteral("because the pills box was at the Small cupboard"));
    EXPECT_TRUE(find(QStringLiteral("pick up the pills box onto the tray")));
    EXPECT_EQ(value(kPills), houseobjects::kWithPerson) << dump().toStdString();
    for (const HistoryEntry& e : log)
        EXPECT_NE(e.event, HistoryEntry::Event::Failed) << e.reason.toStdString();
}

TEST_F(FetchTest, PlansAgainWhenThePersonMovesTheCupWhileTheRobotIsOnItsWay)
{
    ASSERT_TRUE(world.apply(event(ScriptEvent::Action::Sit, fx.clock.now(), 0, kSofaSeat)));
    import(R"({"name":"Cup","priority":30,
        "conditions":[{"kind":"sensor","sensor":"Microwave door","value":"Open"}],
        "actions":[{"do":"bring","object":"cup"}]})");
    const Millis t = fx.clock.now();
    // The robot needs about 8 s from the charging station to the worktop; at 4 s the cup is on the table.
    runtime.setEvents({event(ScriptEvent::Action::Set, t + kSecond, 62, 0, 1),
                       event(ScriptEvent::Action::PutDown, t + 4 * kSecond, kCup, kTable)});
    runtime.runUntil(t + 4 * kMinute);
    ASSERT_TRUE(step(QStringLiteral("go to the Kitchen worktop"))) << dump().toStdString();
    const HistoryEntry* again = find(QStringLiteral("plan again to bring me the cup (the house changed)"));
    ASSERT_TRUE(again) << dump().toStdString();
    EXPECT_TRUE(again->detail.contains(QStringLiteral("go to the Dining table")))
        << again->detail.toStdString();
    const HistoryEntry* drive = step(QStringLiteral("go to the Dining table"));
    ASSERT_TRUE(drive);
    EXPECT_EQ(drive->reason, QStringLiteral("because the cup was at the Dining table"));
    EXPECT_EQ(value(kCup), houseobjects::kWithPerson) << dump().toStdString();
}

TEST_F(FetchTest, NoPlanIsReportedInWordsACarerReads)
{
    ASSERT_TRUE(fx.store->set(kCup, kSofaSeat).ok()); // on a seat the robot cannot drive to
    ASSERT_TRUE(world.apply(event(ScriptEvent::Action::Walk, fx.clock.now(), 0, kTable)));
    import(R"({"name":"Cup","priority":30,
        "conditions":[{"kind":"sensor","sensor":"Microwave door","value":"Open"}],
        "actions":[{"do":"bring","object":"cup"}]})");
    runtime.setEvents({event(ScriptEvent::Action::Set, fx.clock.now() + kSecond, 62, 0, 1)});
    runtime.runUntil(fx.clock.now() + kMinute);
    const HistoryEntry* failed = nullptr;
    for (const HistoryEntry& e : log)
        if (e.event == HistoryEntry::Event::Failed)
            failed = &e;
    ASSERT_TRUE(failed) << dump().toStdString();
    EXPECT_TRUE(failed->reason.contains(QStringLiteral("the cup is not anywhere I can reach")) ||
                failed->detail.contains(QStringLiteral("the cup is not anywhere I can reach")))
        << dump().toStdString();
}

TEST_F(FetchTest, ThePapersOpeningExample)
{
    // Whenever the microwave is on the robot comes to the kitchen and waits; when it goes off it carries
    // the meal on its tray to the dining table.
    import(R"({"name":"Microwave on","priority":30,
        "conditions":[{"kind":"sensor","sensor":"Microwave","value":"On"}],
        "actions":[{"do":"move_to","place":"Kitchen Entrance"},{"do":"wait","for":"10m"}]},
        {"name":"Meal ready","priority":30,
        "conditions":[{"kind":"sensor","sensor":"Microwave","value":"Off"},
                      {"kind":"within","within":"2m","sensor":"Microwave","value":"On"},
                      {"kind":"sensor","sensor":"meal","value":"In the Kitchen"}],
        "actions":[{"do":"serve","object":"meal","place":"Dining Room Table"}]})");
    const Millis t = fx.clock.now();
    runtime.setEvents({event(ScriptEvent::Action::Walk, t + kSecond, 0, kInKitchen),
                       event(ScriptEvent::Action::Set, t + 10 * kSecond, kMicrowave, 0, 1),
                       event(ScriptEvent::Action::Set, t + 3 * kMinute, kMicrowave, 0, 0),
                       event(ScriptEvent::Action::Walk, t + 3 * kMinute + 20 * kSecond, 0, kTable)});
    runtime.runUntil(t + 2 * kMinute);
    EXPECT_EQ(value(sensorid::kRobotPlace), double(kKitchenEntrance)) << dump().toStdString();
    EXPECT_EQ(value(kMeal), double(kInKitchen));
    runtime.runUntil(t + 8 * kMinute);
    ASSERT_TRUE(find(QStringLiteral("plan to carry the meal to the Dining table"))) << dump().toStdString();
    EXPECT_TRUE(step(QStringLiteral("go into the Kitchen")));
    const HistoryEntry* ask = step(QStringLiteral("ask for the meal to be put on the tray"));
    ASSERT_TRUE(ask) << dump().toStdString();
    EXPECT_TRUE(ask->reason.contains(QStringLiteral("my arm cannot pick up the meal")));
    EXPECT_TRUE(find(QStringLiteral("offer the meal on the tray")));
    EXPECT_EQ(value(kMeal), houseobjects::kWithPerson) << dump().toStdString();
    EXPECT_EQ(count(QStringLiteral("plan to carry the meal")), 1)
        << "once per meal: " << dump().toStdString();
    for (const HistoryEntry& e : log)
        EXPECT_NE(e.event, HistoryEntry::Event::Failed) << dump().toStdString();
}

/// A technician's planning folder (docs/planning.md, decision 150) holding one file.
struct TechnicianDomainTest : testing::Test
{
    double value(int id) const { return fx.store->value(id).value_or(-99); }
    test::HouseFixture fx{test::at("2026-12-14 12:00")};
    ScriptedWorld world{*fx.store, fx.house, fx.clock};
    QTemporaryDir dir;
    std::unique_ptr<HouseRuntime> runtime;
    QList<HistoryEntry> log;

    /// The shipped fetch.json with `from` replaced by `to`, written to the folder as `name`.
    void write(const QString& name, const QByteArray& from, const QByteArray& to)
    {
        QFile shipped(QStringLiteral(":/planning/fetch.json"));
        ASSERT_TRUE(shipped.open(QIODevice::ReadOnly));
        QByteArray bytes = shipped.readAll();
        ASSERT_TRUE(bytes.contains(from));
        bytes.replace(from, to);
        ASSERT_TRUE(QDir().mkpath(dir.filePath(QStringLiteral("planning"))));
        QFile f(dir.filePath(QStringLiteral("planning/") + name));
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(bytes);
    }
    void start()
    {
        HouseRuntimeOptions options = defaultRuntimeOptions();
        options.planningFolder = dir.filePath(QStringLiteral("planning"));
        runtime = std::make_unique<HouseRuntime>(*fx.db, *fx.store, fx.clock, world, options);
        ASSERT_TRUE(runtime->open().ok());
        QObject::connect(&runtime->scheduler(), &Scheduler::recorded,
                         [this](const HistoryEntry& e) { log << e; });
        world.scriptedRobot().setPersonLocator(
            [this] { return std::optional<QPointF>(world.personPosition()); });
        ASSERT_TRUE(world.apply(event(ScriptEvent::Action::Sit, fx.clock.now(), 0, kSofaSeat)));
        auto n = runtime->behaviours().importJson(behaviours(kBringPills), QStringLiteral("b.json"));
        ASSERT_TRUE(n.ok()) << n.error().toStdString();
        runtime->setEvents({event(ScriptEvent::Action::Set, fx.clock.now() + kSecond, 62, 0, 1)});
        runtime->runUntil(fx.clock.now() + 3 * kMinute);
    }
    QString reasonOf(const QString& detail) const
    {
        for (const HistoryEntry& e : log)
            if (e.detail == detail)
                return e.reason;
        return QStringLiteral("(no step \"%1\")").arg(detail);
    }
};

TEST_F(TechnicianDomainTest, AFileNamedAsAShippedOneStandsInForIt)
{
    write(QStringLiteral("fetch.json"), R"("drive and grasp",
         "pre": [["at", "?object", "?place"], ["reachable", "?place"], ["graspable", "?object"], ["tray_free"]],
         "do": [["!move_to", "?place"], ["!grasp", "?object"]],
         "because": "the ?object was at the ?place"})",
          R"("drive and grasp",
         "pre": [["at", "?object", "?place"], ["reachable", "?place"], ["graspable", "?object"], ["tray_free"]],
         "do": [["!move_to", "?place"], ["!grasp", "?object"]],
         "because": "the ?object is kept at the ?place"})");
    ASSERT_FALSE(HasFatalFailure());
    start();
    EXPECT_TRUE(runtime->notices().isEmpty()) << runtime->notices().join(QLatin1Char('\n')).toStdString();
    EXPECT_EQ(reasonOf(QStringLiteral("go to the Small cupboard")),
              QStringLiteral("because the pills box is kept at the Small cupboard"));
    EXPECT_EQ(value(kPills), houseobjects::kWithPerson);
}

TEST_F(TechnicianDomainTest, ABadFileIsLeftOutAndTheShippedOneStillPlans)
{
    write(QStringLiteral("fetch.json"), R"("do": [["pick_up", "?object"], ["deliver", "?object"]])",
          R"("do": [["pick_up", "?object"], ["fetch", "?object"]])");
    ASSERT_FALSE(HasFatalFailure());
    start();
    ASSERT_EQ(runtime->notices().size(), 1) << runtime->notices().join(QLatin1Char('\n')).toStdString();
    const QString notice = runtime->notices().first();
    EXPECT_TRUE(
        notice.contains(QStringLiteral("fetch.json: tasks[0].methods[2].do[1]: unknown task \"fetch\"")))
        << notice.toStdString();
    EXPECT_EQ(reasonOf(QStringLiteral("go to the Small cupboard")),
              QStringLiteral("because the pills box was at the Small cupboard"));
    EXPECT_EQ(value(kPills), houseobjects::kWithPerson);
}

} // namespace
} // namespace ts
