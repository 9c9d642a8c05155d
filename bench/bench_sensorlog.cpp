// Sensor log benchmark (issue: foundation). Builds a database holding a year of house history
// (TEACHSHOW_BENCH_LOG_ROWS rows, default 20 million, over 60 sensors) and times the questions the
// engine asks of it through SensorStore: value at time T, had value V within the last D, current
// value and time in value. The baseline, measured in the same run, asks the same of a copy of the
// log without the covering index, as a naive schema would.
#include "core/clock/clock.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QRandomGenerator>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <benchmark/benchmark.h>
#include <cstdio>

using namespace ts;

namespace {

constexpr int kSensors = 60;
const Millis kStart = housetime::parse(QStringLiteral("2026-01-01 00:00")).value();
const Millis kYear = 365 * kDay;

struct World
{
    QTemporaryDir dir;
    std::unique_ptr<Database> db;
    std::unique_ptr<Clock> clock;
    std::unique_ptr<SensorStore> store;
    qint64 rows = 0;
};

World* world = nullptr;

void build(qint64 rows)
{
    world = new World;
    const QString path = world->dir.filePath(QStringLiteral("year.db"));
    world->db = std::move(Database::open(path)).value();
    world->clock = std::make_unique<Clock>(Clock::stepped(kStart + kYear));
    world->store = std::move(SensorStore::open(*world->db, *world->clock)).value();
    QList<SensorDef> defs;
    for (int i = 1; i <= kSensors; ++i) {
        SensorDef d;
        d.id = i;
        d.name = QStringLiteral("Sensor %1").arg(i);
        d.type = QStringLiteral("power");
        defs.append(d);
    }
    (void)world->store->defineMany(defs);
    QElapsedTimer t;
    t.start();
    // Rows spread evenly over the year, sensors interleaved, values alternating 0/1.
    Database& db = *world->db;
    (void)db.exec(QStringLiteral("PRAGMA synchronous=OFF"));
    (void)db.exec(QStringLiteral("DROP INDEX sensor_log_by_sensor_time"));
    (void)db.exec(QStringLiteral("DROP INDEX sensor_log_by_time"));
    const double step = static_cast<double>(kYear) / static_cast<double>(rows);
    (void)db.exec(
        QStringLiteral("WITH RECURSIVE n(i) AS (SELECT 0 UNION ALL SELECT i + 1 FROM n WHERE i < %1)"
                       " INSERT INTO sensor_log (sensor_id, at, value)"
                       " SELECT 1 + (i %% %2), %3 + CAST(i * %4 AS INTEGER), (i / %2) %% 2 FROM n")
            .arg(rows - 1)
            .arg(kSensors)
            .arg(kStart)
            .arg(step, 0, 'f', 6)
            .replace(QStringLiteral("%%"), QStringLiteral("%")));
    // The unindexed copy for the baseline.
    (void)db.exec(QStringLiteral("CREATE TABLE naive_log AS SELECT * FROM sensor_log"));
    (void)db.exec(
        QStringLiteral("CREATE INDEX sensor_log_by_sensor_time ON sensor_log(sensor_id, at, value)"));
    (void)db.exec(QStringLiteral("CREATE INDEX sensor_log_by_time ON sensor_log(at)"));
    (void)db.exec(QStringLiteral("ANALYZE"));
    (void)db.exec(
        QStringLiteral("PRAGMA synchronous=NORMAL")); // as the program runs: appends are timed honestly
    world->rows = world->store->logSize();
    std::fprintf(stderr, "built %lld log rows in %.1f s\n", static_cast<long long>(world->rows),
                 t.elapsed() / 1000.0);
}

Millis randomTime()
{
    return kStart + static_cast<Millis>(QRandomGenerator::global()->bounded(static_cast<double>(kYear)));
}

void BM_ValueAt(benchmark::State& state)
{
    for (auto _ : state) {
        const int id = 1 + QRandomGenerator::global()->bounded(kSensors);
        benchmark::DoNotOptimize(world->store->valueAt(id, randomTime()));
    }
    state.counters["rows"] = static_cast<double>(world->rows);
}

void BM_HadValueWithin(benchmark::State& state)
{
    for (auto _ : state) {
        const int id = 1 + QRandomGenerator::global()->bounded(kSensors);
        benchmark::DoNotOptimize(world->store->hadValueWithin(id, 1, 30 * kMinute));
    }
}

void BM_CurrentValueAndDuration(benchmark::State& state)
{
    for (auto _ : state) {
        const int id = 1 + QRandomGenerator::global()->bounded(kSensors);
        benchmark::DoNotOptimize(world->store->value(id));
        benchmark::DoNotOptimize(world->store->timeInValue(id));
    }
}

void BM_Append(benchmark::State& state)
{
    int id = 1;
    for (auto _ : state) {
        world->clock->advance(kSecond);
        const SensorState* s = world->store->find(id);
        benchmark::DoNotOptimize(world->store->set(id, s->value == 0 ? 1 : 0));
        id = id % kSensors + 1;
    }
}

void BM_BaselineValueAtWithoutIndex(benchmark::State& state)
{
    QSqlQuery q(world->db->sql());
    q.prepare(QStringLiteral(
        "SELECT value FROM naive_log WHERE sensor_id = ? AND at <= ? ORDER BY at DESC LIMIT 1"));
    for (auto _ : state) {
        q.bindValue(0, 1 + QRandomGenerator::global()->bounded(kSensors));
        q.bindValue(1, randomTime());
        q.exec();
        benchmark::DoNotOptimize(q.next());
        q.finish();
    }
}

} // namespace

BENCHMARK(BM_ValueAt)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HadValueWithin)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CurrentValueAndDuration)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Append)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BaselineValueAtWithoutIndex)->Unit(benchmark::kMillisecond)->Iterations(5);

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    const qint64 rows = qEnvironmentVariableIntValue("TEACHSHOW_BENCH_LOG_ROWS") > 0
                            ? qEnvironmentVariableIntValue("TEACHSHOW_BENCH_LOG_ROWS")
                            : 20'000'000;
    build(rows);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    delete world;
    return 0;
}
