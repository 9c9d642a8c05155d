// Fast headless time (issue 13 item 4): a HouseRuntime jumping over the moments in which nothing can
// change gives exactly what it gives stepping every frame. Every behaviour case of tests/data/behaviours
// with its script, and a busy resident's days with all of them taught at once (with log retention
// thinning daily), run on the Box2D house (stepped every 1/30 s) and on the scripted house, once
// stepping and once jumping: the action history, the sensor log, the sensors' rows and the outbox must
// be the same row for row, every time included.
#include "core/runtime/houseruntime.h"
#include "core/scenario/script.h"
#include "core/scenario/scriptedworld.h"
#include "sim/simworld.h"
#include "support/testdb.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlRecord>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace ts;

namespace {

const QString kCases = QStringLiteral(TEACHSHOW_TEST_DATA "/behaviours");
const QString kBusyDay =
    QStringLiteral(TEACHSHOW_SOURCE_DIR "/resources/scenarios/soak/busy-day.script.json");

QByteArray readFile(const QString& path)
{
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
    return f.readAll();
}

/// Every row of a table, all columns, in order.
QStringList rows(Database& db, const QString& table)
{
    QStringList out;
    auto q = db.run(QStringLiteral("SELECT * FROM %1 ORDER BY id").arg(table));
    EXPECT_TRUE(q.ok()) << table.toStdString();
    if (!q.ok())
        return out;
    while (q->next()) {
        QStringList cols;
        for (int i = 0; i < q->record().count(); ++i)
            cols << q->value(i).toString();
        out << cols.join(QLatin1Char('|'));
    }
    return out;
}

struct Trace
{
    QStringList history, log, sensors, outbox, problems;
    qint64 steps = 0, skipped = 0;
};

struct Scenario
{
    QStringList behaviourFiles;
    QByteArray behaviours; ///< inline, besides the files
    QString script;
    Millis start = 0, span = 0;
    Millis keepLog = 0; ///< log retention (0: for ever)
};

Trace runOnce(const Scenario& r, bool box2d, bool jumping)
{
    test::HouseFixture f(r.start);
    auto script = script::parse(readFile(r.script), r.script, f.house);
    EXPECT_TRUE(script.ok()) << script.error().toStdString();
    std::unique_ptr<World> world;
    if (box2d)
        world = std::make_unique<sim::SimWorld>(f.house, *f.store, f.clock);
    else
        world = std::make_unique<ScriptedWorld>(*f.store, f.house, f.clock);
    HouseRuntimeOptions options = defaultRuntimeOptions();
    options.jumping = jumping;
    HouseRuntime runtime(*f.db, *f.store, f.clock, *world, options);
    if (r.keepLog) {
        EXPECT_TRUE(runtime.retention().setPeriod(r.keepLog).ok());
    }
    EXPECT_TRUE(runtime.open().ok());
    for (const QString& file : r.behaviourFiles) {
        auto n = runtime.behaviours().importJson(readFile(file), file);
        EXPECT_TRUE(n.ok()) << n.error().toStdString();
    }
    if (!r.behaviours.isEmpty()) {
        auto n = runtime.behaviours().importJson(r.behaviours, QStringLiteral("inline"));
        EXPECT_TRUE(n.ok()) << n.error().toStdString();
    }
    if (script.ok())
        runtime.setEvents(script->expand(r.start, r.start + r.span));
    // In pieces, as the soak runs day by day: a jump never crosses the end of a run.
    for (Millis until = r.start + r.span / 3; until < r.start + r.span; until += r.span / 3)
        runtime.runUntil(until);
    runtime.runUntil(r.start + r.span);
    EXPECT_EQ(f.clock.now(), r.start + r.span);
    EXPECT_EQ(runtime.ticks() + runtime.skippedTicks(), r.span / Scheduler::kTickPeriod + 1);
    Trace t{rows(*f.db, QStringLiteral("action_history")),
            rows(*f.db, QStringLiteral("sensor_log")),
            rows(*f.db, QStringLiteral("sensors")),
            rows(*f.db, QStringLiteral("outbox")),
            runtime.problems(),
            runtime.steps(),
            runtime.skippedTicks()};
    if (!jumping) {
        EXPECT_EQ(runtime.skippedTicks(), 0);
    }
    return t;
}

void expectSame(const QStringList& stepped, const QStringList& jumped, const char* what)
{
    ASSERT_EQ(stepped.size(), jumped.size())
        << what << ": " << stepped.size() << " rows stepping, " << jumped.size() << " jumping";
    for (qsizetype i = 0; i < stepped.size(); ++i)
        ASSERT_EQ(stepped.at(i), jumped.at(i))
            << what << " row " << i << "; rows before, stepping:\n  "
            << stepped.mid(std::max<qsizetype>(0, i - 6), 6).join(QStringLiteral("\n  ")).toStdString()
            << "\njumping:\n  "
            << jumped.mid(std::max<qsizetype>(0, i - 6), 6).join(QStringLiteral("\n  ")).toStdString();
}

void compare(const Scenario& r, bool box2d)
{
    const Trace stepped = runOnce(r, box2d, false);
    const Trace jumped = runOnce(r, box2d, true);
    EXPECT_TRUE(stepped.problems.isEmpty()) << stepped.problems.join(QLatin1Char('\n')).toStdString();
    EXPECT_EQ(stepped.problems, jumped.problems);
    expectSame(stepped.history, jumped.history, "action history");
    expectSame(stepped.log, jumped.log, "sensor log");
    expectSame(stepped.sensors, jumped.sensors, "sensors");
    expectSame(stepped.outbox, jumped.outbox, "outbox");
    EXPECT_FALSE(stepped.history.isEmpty()); // the robot did something to compare
    // And it did jump: most of the time nothing can change.
    EXPECT_GT(jumped.skipped, 0);
    EXPECT_LT(jumped.steps * 4, stepped.steps)
        << jumped.steps << " steps jumping, " << stepped.steps << " stepping";
}

Scenario caseRun(const QString& name)
{
    const QString dir = kCases + QLatin1Char('/') + name;
    const QJsonObject expected =
        QJsonDocument::fromJson(readFile(dir + QStringLiteral("/expected.json"))).object();
    Scenario r;
    r.behaviourFiles = {dir + QStringLiteral("/behaviours.json")};
    r.script = dir + QStringLiteral("/script.json");
    r.start = housetime::parse(expected.value(QStringLiteral("start")).toString()).value_or(0);
    const housetime::ParsedDuration span =
        housetime::parseDuration(expected.value(QStringLiteral("span")).toString(), 366 * kDay);
    EXPECT_EQ(span.problem, housetime::ParsedDuration::Problem::None) << name.toStdString();
    r.span = span.value;
    return r;
}

Scenario busyDays(int days, Millis keepLog = 0)
{
    Scenario r;
    r.keepLog = keepLog;
    for (const QString& c : QDir(kCases).entryList(QDir::Dirs | QDir::NoDotAndDotDot))
        r.behaviourFiles << kCases + QLatin1Char('/') + c + QStringLiteral("/behaviours.json");
    r.script = kBusyDay;
    r.start = test::at("2026-12-14 06:00"); // a Monday, as the soak
    r.span = days * kDay;
    return r;
}

struct FastTimeCase : testing::TestWithParam<QString>
{
};

} // namespace

TEST_P(FastTimeCase, JumpingOnTheScriptedHouseIsExactlyStepping)
{
    compare(caseRun(GetParam()), false);
}

TEST_P(FastTimeCase, JumpingOnTheBox2DHouseIsExactlyStepping)
{
    compare(caseRun(GetParam()), true);
}

INSTANTIATE_TEST_SUITE_P(Cases, FastTimeCase,
                         testing::ValuesIn(QDir(kCases).entryList(QDir::Dirs | QDir::NoDotAndDotDot)),
                         [](const testing::TestParamInfo<QString>& info) {
                             QString n = info.param;
                             return n.replace(QLatin1Char('-'), QLatin1Char('_')).toStdString();
                         });

TEST(FastTime, ABusyWeekOnTheScriptedHouseIsExactlyStepping)
{
    compare(busyDays(7), false);
}

// Retention thins the log at the first tick of each house day (cutting at that tick's time less the
// period): a jump over midnight must stop there, or the cut, and so the log, would differ.
TEST(FastTime, RetentionThinsAtTheSameTicksJumping)
{
    compare(busyDays(9, 7 * kDay), false);
}

// A gesture ends by time alone (2 s) inside the robot's signal parts, on both houses: the next step
// waits for it, so the jump must not go past its end (it did: "say" came at the next event instead).
TEST(FastTime, AGestureEndsAtTheSameTimeJumping)
{
    QTemporaryDir dir;
    const QString script = dir.filePath(QStringLiteral("s.json"));
    QFile f(script);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(R"({"format":"teachshow-script","version":1,"events":[
        {"at":"10:00","do":"set","sensor":"TV","value":"On"},
        {"at":"15:00","do":"set","sensor":"TV","value":"Off"}]})");
    f.close();
    Scenario r;
    r.behaviours = R"({"format":"teachshow-behaviours","version":1,"behaviours":[{"name":"Nod at the TV",
        "priority":40,"conditions":[{"kind":"sensor","sensor":"TV","value":"On"}],
        "actions":[{"do":"gesture","gesture":"nod"},{"do":"say","text":"Enjoy the programme"},
                   {"do":"light","colour":"yellow"},{"do":"gesture","gesture":"look_down"},
                   {"do":"wait","for":"3h"}]}]})";
    r.script = script;
    r.start = test::at("2026-12-14 08:00");
    r.span = 12 * kHour;
    for (bool box2d : {false, true}) {
        const Trace stepped = runOnce(r, box2d, false);
        const Trace jumped = runOnce(r, box2d, true);
        expectSame(stepped.history, jumped.history, "action history");
        expectSame(stepped.log, jumped.log, "sensor log");
        expectSame(stepped.sensors, jumped.sensors, "sensors");
        EXPECT_GT(jumped.skipped, 0);
        EXPECT_TRUE(stepped.history.filter(QStringLiteral("Enjoy the programme")).size() >= 1)
            << stepped.history.join(QLatin1Char('\n')).toStdString();
    }
}

TEST(FastTime, ABusyDayOnTheBox2DHouseIsExactlyStepping)
{
    compare(busyDays(1), true);
}

// At rest a skipped stretch leaves the simulation exactly as stepping through it would.
TEST(FastTime, SkippingTheBox2DHouseAtRestIsStepping)
{
    quint64 hashes[2] = {};
    for (int skip = 0; skip < 2; ++skip) {
        test::HouseFixture f(test::at("2026-12-14 08:00"));
        sim::SimWorld world(f.house, *f.store, f.clock);
        EXPECT_LE(world.nextChange(), f.clock.now()); // the bodies are awake at first
        for (int i = 0; i < 60 && world.nextChange() <= f.clock.now(); ++i) {
            f.clock.advance(100);
            world.step(100);
        }
        ASSERT_EQ(world.nextChange(), kNever) << "the house never came to rest";
        f.clock.advance(3 * kHour + 17);
        if (skip)
            world.skip(3 * kHour + 17);
        else
            world.step(3 * kHour + 17);
        f.clock.advance(10 * kSecond);
        world.step(10 * kSecond);
        hashes[skip] = world.stateHash();
        // A command just started is reported by the next step; then the end of the speech is a
        // change the world knows the time of. Driving must be stepped.
        world.robot().start(RobotCommand::say(QStringLiteral("Hello")));
        EXPECT_LE(world.nextChange(), f.clock.now());
        f.clock.advance(100);
        world.step(100);
        EXPECT_GT(world.nextChange(), f.clock.now());
        EXPECT_NE(world.nextChange(), kNever);
        int place = 0;
        for (const HousePlace& p : f.house.places)
            if (p.robot && !place)
                place = p.id;
        world.robot().start(RobotCommand::moveTo(place));
        EXPECT_LE(world.nextChange(), f.clock.now());
    }
    EXPECT_EQ(hashes[0], hashes[1]);
}
