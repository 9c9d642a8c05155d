// Simulator benchmark (issue 4). Runs the robot house headless with the robot, the person and a busy
// script (the person walks, sits and switches things every minute; the robot is sent somewhere every
// two minutes, talks and moves its tray), and reports how many times faster than real time it runs
// and the time per fixed step (1/30 s of house time). The baseline, measured in the same run, is
// the same hour with the path planner's cache turned off (every plan is a fresh A* search), and the
// same again with a naive planner that asks the walls and furniture about every cell it visits
// instead of reading the precomputed clearance map.
// BM_StepWithBodies shows how a step's cost grows with the number of moving bodies in the house.
#include "core/clock/clock.h"
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"
#include "sim/simrunner.h"
#include "sim/simworld.h"

#include <QCoreApplication>
#include <benchmark/benchmark.h>
#include <cmath>
#include <cstdio>

using namespace ts;
using namespace ts::sim;

namespace {

const Millis kStart = housetime::parse(QStringLiteral("2026-12-14 08:00")).value();
constexpr qint64 kTicksPerHour = 30 * 3600;

struct Scene
{
    explicit Scene(bool planCache, int clutter = 0, bool naive = false) : clock(Clock::stepped(kStart))
    {
        house = housefile::load(housefile::builtInPath()).value();
        db = std::move(Database::open(QStringLiteral(":memory:"))).value();
        store = std::move(SensorStore::open(*db, clock)).value();
        (void)houseinstaller::install(*db, *store, house);
        SimOptions o;
        o.planCache = planCache;
        o.naivePlanner = naive;
        world = std::make_unique<SimWorld>(house, *store, clock, o);
        runner = std::make_unique<SimRunner>(*world, clock);
        for (int i = 0; i < clutter; ++i) {
            // Small balls bouncing around the living and dining rooms (they touch walls and each other only).
            const double x = -1.2 + std::fmod(i * 0.37, 7.5), y = -2.0 + std::fmod(i * 0.53, 4.8);
            world->physics().createClutter({x, y}, 0.08, {0.4 * std::cos(i), 0.4 * std::sin(i)});
        }
    }

    ScriptEvent event(ScriptEvent::Action a, Millis at, int id, double value = 0) const
    {
        ScriptEvent e;
        e.action = a;
        e.at = at;
        (a == ScriptEvent::Action::Set || a == ScriptEvent::Action::Press ? e.sensorId : e.placeId) = id;
        e.value = value;
        return e;
    }

    /// Busy hours of house life (the same pattern every hour); returns the sensor changes logged.
    qint64 busyHours(int hours)
    {
        for (int h = 0; h < hours; ++h)
            busyHour();
        return store->logSize();
    }

    void busyHour()
    {
        const Millis t0 = clock.now();
        QList<ScriptEvent> events;
        const int walks[] = {46, 15, 14, 43, 7, 41, 40, 44, 23, 6};
        const int seats[] = {50, 51, 52, 55, 56, 57};
        const int switches[] = {51, 54, 62, 56, 49, 43, 1, 3, 61, 64, 13, 44};
        using A = ScriptEvent::Action;
        for (int m = 0; m < 60; ++m) {
            const Millis at = t0 + m * kMinute;
            if (m % 4 == 0)
                events.append(event(A::Walk, at, walks[(m / 4) % 10]));
            if (m % 4 == 2)
                events.append(event(seats[(m / 4) % 6] == 57 ? A::Lie : A::Sit, at, seats[(m / 4) % 6]));
            if (m % 4 == 3)
                events.append(event(A::Stand, at, 0));
            for (int k = 0; k < 3; ++k)
                events.append(event(A::Set, at + k * 10 * kSecond, switches[(m * 3 + k) % 12], (m + k) % 2));
            if (m % 10 == 5)
                events.append(event(A::Press, at + 30 * kSecond, 59));
        }
        runner->addEvents(events);
        const int goals[] = {40, 44, 15, 42, 14, 43, 5};
        for (int m = 0; m < 60; m += 2) {
            runner->runUntil(t0 + m * kMinute);
            Robot& r = world->robot();
            r.start(m % 6 == 4 ? RobotCommand::moveToPerson() : RobotCommand::moveTo(goals[(m / 2) % 7]));
            r.start(RobotCommand::say(
                QStringLiteral("It is %1 minutes past eight, time for a cup of tea").arg(m)));
            if (m % 6 == 0)
                r.start(RobotCommand::tray(m % 12 == 0));
        }
        runner->runUntil(t0 + kHour);
    }

    Clock clock;
    HouseModel house;
    std::unique_ptr<Database> db;
    std::unique_ptr<SensorStore> store;
    std::unique_ptr<SimWorld> world;
    std::unique_ptr<SimRunner> runner;
};

void BM_BusyHour(benchmark::State& state) // CPU time: the machine is shared
{
    // 0: as shipped; 1: baseline without the plan cache; 2: baseline without the clearance map either.
    const int variant = static_cast<int>(state.range(0));
    const bool cache = variant == 0, naive = variant == 2;
    const int hours = static_cast<int>(state.range(1));
    qint64 changes = 0;
    quint64 searches = 0, hits = 0, fields = 0;
    for (auto _ : state) {
        state.PauseTiming();
        auto scene = std::make_unique<Scene>(cache, 0, naive);
        state.ResumeTiming();
        changes = scene->busyHours(hours);
        searches = scene->world->planner().searches();
        hits = scene->world->planner().cacheHits();
        fields = scene->world->planner().fieldsBuilt();
        state.PauseTiming();
        scene.reset();
        state.ResumeTiming();
    }
    state.SetLabel(variant == 0   ? "as shipped"
                   : variant == 1 ? "baseline: no plan cache"
                                  : "baseline: no clearance map, no cache");
    const auto n = static_cast<double>(state.iterations());
    state.counters["x_realtime"] = benchmark::Counter(3600.0 * hours * n, benchmark::Counter::kIsRate);
    state.counters["step"] = benchmark::Counter(static_cast<double>(kTicksPerHour) * hours * n,
                                                benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["sensor_changes"] = static_cast<double>(changes);
    state.counters["searches"] = static_cast<double>(searches);
    state.counters["cache_hits"] = static_cast<double>(hits);
    state.counters["fields"] = static_cast<double>(fields);
}

void BM_StepWithBodies(benchmark::State& state)
{
    const int clutter = static_cast<int>(state.range(0));
    Scene scene(true, clutter);
    // Keep the robot and the person busy so the step includes driving and walking.
    scene.world->robot().start(RobotCommand::moveTo(44));
    (void)scene.world->person().walkTo({-2.6, -2.05});
    Millis t = scene.clock.now();
    int goal = 0;
    for (auto _ : state) {
        for (int i = 0; i < 300; ++i) {
            t += 33;
            scene.clock.jumpTo(t);
            scene.world->tick();
        }
        if (!scene.world->simRobot().moving())
            scene.world->robot().start(RobotCommand::moveTo(++goal % 2 ? 15 : 44));
    }
    state.SetLabel(QStringLiteral("%1 moving bodies").arg(2 + clutter).toStdString());
    state.counters["step"] = benchmark::Counter(300.0 * static_cast<double>(state.iterations()),
                                                benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Planning alone, charging station to the bedroom (about 10 m through two doorways).
void BM_Plan(benchmark::State& state)
{
    const int variant = static_cast<int>(state.range(0)); // 0 A*, 1 build a goal field, 2 plan from a field
    const HouseModel house = housefile::load(housefile::builtInPath()).value();
    const ClearanceMap map = ClearanceMap::forHouse(house);
    PathPlanner planner(map);
    PlanOptions o;
    o.reusable = variant != 0;
    const QPointF from(house.place(5)->x, house.place(5)->y), to(house.place(44)->x, house.place(44)->y);
    if (variant == 2)
        (void)planner.plan(from, to, o);
    for (auto _ : state) {
        if (variant == 1)
            planner.setCaching(true); // forget the field: every plan builds it again
        benchmark::DoNotOptimize(planner.plan(from, to, o));
    }
    state.SetLabel(variant == 0 ? "A* search" : variant == 1 ? "building a goal field" : "from a goal field");
}

} // namespace

BENCHMARK(BM_Plan)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
// {variant, hours}: four busy hours as shipped and without the plan cache; the naive planner one hour.
BENCHMARK(BM_BusyHour)
    ->Args({0, 4})
    ->Args({1, 4})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);
BENCHMARK(BM_StepWithBodies)->Arg(0)->Arg(16)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv); // Qt Sql finds its SQLite driver through the application
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
