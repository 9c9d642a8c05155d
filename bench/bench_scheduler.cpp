// Scheduler benchmark (issue 3): the cost of one scheduler tick for 10, 100, 1,000 and 10,000
// behaviours of 3 preconditions each on the robot house, evaluated on the in-memory sensor rows
// (Fast), against the paper's own method measured in the same run (Sql: one query per precondition,
// every tick, with statements prepared once, which is kinder to the baseline than the original's
// query strings). The preconditions are a mix of every common kind; about half of them hold.
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/houseindex.h"
#include "core/behaviour/scheduler.h"
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "core/robot/robot.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"

#include <QCoreApplication>
#include <QJsonObject>
#include <benchmark/benchmark.h>
#include <random>

using namespace ts;

namespace {

// A robot that accepts everything and never finishes: the benchmark measures scheduling only.
class IdleRobot : public Robot
{
public:
    quint64 start(const RobotCommand&) override { return ++m_next; }
    CommandStatus status(quint64) const override { return {CommandStatus::State::Running, {}}; }
    void cancel(quint64) override {}
    void cancelAll() override {}

private:
    quint64 m_next = 0;
};

struct House
{
    House()
        : db(std::move(Database::open(QStringLiteral(":memory:"))).value()),
          clock(Clock::stepped(housetime::parse(QStringLiteral("2026-12-14 08:00")).value())),
          store(std::move(SensorStore::open(*db, clock)).value())
    {
        const HouseModel house = housefile::load(housefile::builtInPath()).value();
        (void)houseinstaller::install(*db, *store, house);
        index = std::move(HouseIndex::open(*db, *store)).value();
        std::mt19937 rng(7);
        for (int id = 1; id <= 64; ++id)
            (void)store->set(id, double(rng() % 2));
        clock.advance(10 * kMinute);
    }
    std::unique_ptr<Database> db;
    Clock clock;
    std::unique_ptr<SensorStore> store;
    std::unique_ptr<HouseIndex> index;
};

House* house = nullptr;

ConditionPtr randomCondition(std::mt19937& rng)
{
    const int sensor = int(rng() % 64) + 1;
    const int value = int(rng() % 2);
    QJsonObject o;
    switch (rng() % 6) {
    case 0:
        o = {{"kind", "sensor"}, {"sensor", sensor}, {"value", value}};
        break;
    case 1:
        o = {{"kind", "sensor"}, {"sensor", sensor}, {"op", "!="}, {"value", value}};
        break;
    case 2:
        o = {{"kind", "held"}, {"for", "5m"}, {"sensor", sensor}, {"value", value}};
        break;
    case 3:
        o = {{"kind", "within"}, {"within", "30s"}, {"sensor", sensor}, {"value", 1}};
        break;
    case 4:
        o = {{"kind", "time"}, {"from", "07:00"}, {"to", rng() % 2 ? "12:00" : "08:00"}};
        break;
    default:
        o = {{"kind", "person_in"}, {"room", rng() % 2 ? "Living Room" : "Kitchen"}};
        break;
    }
    return ConditionFactory::instance().create(o, *house->index, QStringLiteral("bench")).value();
}

QList<Behaviour> behaviours(int n)
{
    std::mt19937 rng(42);
    QList<Behaviour> list;
    for (int i = 0; i < n; ++i) {
        Behaviour b;
        b.id = i + 1;
        b.name = QStringLiteral("behaviour %1").arg(i);
        b.priority = int(rng() % 5) * 10;
        for (int k = 0; k < 3; ++k)
            b.preconditions << randomCondition(rng);
        b.actions << makeWait(kHour);
        list << b;
    }
    return list;
}

void tick(benchmark::State& state, Scheduler::Evaluation mode)
{
    IdleRobot robot;
    Scheduler scheduler(*house->store, *house->index, robot, 1);
    scheduler.setEvaluation(mode);
    scheduler.setBehaviours(behaviours(int(state.range(0))));
    qint64 eligible = 0;
    for (auto _ : state) {
        house->clock.advance(Scheduler::kTickPeriod);
        scheduler.tick();
        eligible += scheduler.eligible().size();
    }
    state.counters["eligible"] = benchmark::Counter(double(eligible) / double(state.iterations()));
    state.counters["preconditions"] = double(state.range(0) * 3);
}

void BM_TickFast(benchmark::State& state)
{
    tick(state, Scheduler::Evaluation::Fast);
}

void BM_TickSqlPerPrecondition(benchmark::State& state)
{
    tick(state, Scheduler::Evaluation::Sql);
}

} // namespace

BENCHMARK(BM_TickFast)->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TickSqlPerPrecondition)->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMicrosecond);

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
