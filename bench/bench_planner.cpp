// Planner benchmark (issue 15): one plan for each shipped domain's task in the robot house (the target is
// under 1 ms), reading the domains, and a day of fetching (60 fetch-and-carry tasks, each done step by
// step on the plan state) three ways, all in this run: planning once per task (the baseline), our
// executor's way (after every action the rest of the plan is checked and the plan made again only when
// it no longer holds, here once in four tasks because the person moved the object), and the paper's way
// (the planner called again after every action).
#include "core/behaviour/houseindex.h"
#include "core/behaviour/planbridge.h"
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"

#include <QCoreApplication>
#include <benchmark/benchmark.h>
#include <random>

using namespace ts;
using namespace ts::planning;

namespace {

struct House
{
    House()
        : db(std::move(Database::open(QStringLiteral(":memory:"))).value()),
          clock(Clock::stepped(housetime::parse(QStringLiteral("2026-12-14 08:00")).value())),
          store(std::move(SensorStore::open(*db, clock)).value())
    {
        const HouseModel house = housefile::load(housefile::builtInPath()).value();
        (void)houseinstaller::install(*db, *store, house);
        (void)store->set(sensorid::kPersonPlace, 50); // on the sofa
        (void)store->set(sensorid::kPersonRoom, 2);
        index = std::move(HouseIndex::open(*db, *store)).value();
        world = planbridge::world(*index);
        domain = planbridge::domain(*index, world).value();
        start = planbridge::state(world, *store);
    }
    std::unique_ptr<Database> db;
    Clock clock;
    std::unique_ptr<SensorStore> store;
    std::unique_ptr<HouseIndex> index;
    PlanWorld world;
    Domain domain;
    PlanState start;
};

House* house = nullptr;

int place(const char* name)
{
    return house->world.placeByName(QString::fromLatin1(name));
}
int object(const char* name)
{
    return house->world.objectByName(QString::fromLatin1(name));
}

void planOnce(benchmark::State& state, const QString& task, const QList<int>& args, PlanState s)
{
    const Planner planner(house->domain, house->world);
    int steps = 0;
    for (auto _ : state) {
        const PlanResult r = planner.plan(task, args, s);
        if (!r.found)
            state.SkipWithError(r.reason.toStdString().c_str());
        steps = static_cast<int>(r.steps.size());
        benchmark::DoNotOptimize(r);
    }
    state.counters["steps"] = steps;
}

void BM_PlanBring(benchmark::State& state)
{
    planOnce(state, QStringLiteral("bring"), {object("pills box")}, house->start);
}
void BM_PlanTake(benchmark::State& state)
{
    planOnce(state, QStringLiteral("take"), {object("cup"), place("Dining Room Table")}, house->start);
}
void BM_PlanServeMeal(benchmark::State& state)
{
    PlanState s = house->start;
    s.personRoom = house->world.roomOf(place("In the Kitchen"));
    planOnce(state, QStringLiteral("serve"), {object("meal"), place("Dining Room Table")}, s);
}
void BM_PlanClearTable(benchmark::State& state)
{
    PlanState s = house->start; // cup, glass and newspaper join the plate on the table
    for (const char* o : {"cup", "glass of water", "newspaper"})
        s.where[object(o)] = place("Dining Room Table");
    planOnce(state, QStringLiteral("clear"), {place("Dining Room Table"), place("Kitchen Worktop")}, s);
}
void BM_ReadDomains(benchmark::State& state)
{
    for (auto _ : state)
        benchmark::DoNotOptimize(planbridge::domain(*house->index, house->world));
}

enum class Replanning { Once, WhenBroken, AfterEveryAction };

/// A day of fetching: 60 tasks; in one in four the person moves the object to another table after the
/// robot's first step. Returns the plans made.
int day(Replanning how)
{
    const Planner planner(house->domain, house->world);
    std::mt19937 rng(15);
    PlanState s = house->start;
    const QList<int> objects{object("cup"),       object("glass of water"), object("pills box"),
                             object("newspaper"), object("TV remote"),      object("plate")};
    const QList<int> tables{place("Dining Room Table"), place("Kitchen Worktop"), place("Living Room Table"),
                            place("Dining Room Small Cupboard")};
    int plans = 0;
    for (int task = 0; task < 60; ++task) {
        const int o = objects[rng() % objects.size()];
        const bool bring = task % 2 == 0;
        const QString name = bring ? QStringLiteral("bring") : QStringLiteral("take");
        const QList<int> args = bring ? QList<int>{o} : QList<int>{o, tables[rng() % tables.size()]};
        if (s.placeOf(o) <= 0)
            s.where[o] = tables[rng() % tables.size()]; // the person put it down somewhere
        PlanResult r = planner.plan(name, args, s);
        ++plans;
        const bool disturbed = task % 4 == 1;
        for (int step = 0; r.found && !r.steps.isEmpty() && step < 50; ++step) {
            const PlanStep next = r.steps.takeFirst();
            if (!Planner::apply(next, house->world, s))
                break;
            if (disturbed && step == 0 && s.placeOf(o) > 0)
                s.where[o] = tables[(tables.indexOf(s.placeOf(o)) + 1) % tables.size()];
            if (how == Replanning::AfterEveryAction ||
                (how == Replanning::WhenBroken && !Planner::holds(r.steps, house->world, s))) {
                r = planner.plan(name, args, s);
                ++plans;
            }
        }
    }
    return plans;
}

void dayBenchmark(benchmark::State& state, Replanning how)
{
    int plans = 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(plans = day(how));
    state.counters["plans"] = plans;
}
void BM_DayBaselinePlanOnce(benchmark::State& state)
{
    dayBenchmark(state, Replanning::Once);
}
void BM_DayCheckAfterEachAction(benchmark::State& state)
{
    dayBenchmark(state, Replanning::WhenBroken);
}
void BM_DayReplanAfterEachAction(benchmark::State& state)
{
    dayBenchmark(state, Replanning::AfterEveryAction);
}

} // namespace

BENCHMARK(BM_PlanBring)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanTake)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanServeMeal)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanClearTable)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReadDomains)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DayBaselinePlanOnce)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DayCheckAfterEachAction)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DayReplanAfterEachAction)->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    house = new House;
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    delete house;
    return 0;
}
