// Fast headless time (issue 13 items 4 and 6): a week of the paper's behaviours (every case of
// tests/data/behaviours taught at once) with a resident's ordinary day (resources/scenarios/soak/
// busy-day.script.json) on the Box2D house, run by a HouseRuntime twice in the same process: stepping
// every 1/30 s (the baseline) and jumping over the moments in which nothing can change, as
// `teachshow simulate` does. It reports each run's wall time, its speed against real time, the
// runtime's steps and ticks and what one advance costs, the speed-up of jumping over stepping, and
// checks that both runs recorded exactly the same history, sensor log, sensors and outbox (exit code 1
// when not).
//   bench_fasttime [--days N] [--world sim|scripted] [--only jump]
// (Google Benchmark's --benchmark_* options, which scripts/bench.sh passes to every bench_*, are ignored.)
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "core/runtime/houseruntime.h"
#include "core/scenario/script.h"
#include "core/scenario/scriptedworld.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"
#include "sim/simworld.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QSqlRecord>
#include <QTemporaryDir>
#include <cstdio>
#include <ctime>

using namespace ts;

namespace {

struct RunResult
{
    double wallS = 0, cpuS = 0;
    qint64 steps = 0, jumps = 0, ticks = 0, skipped = 0;
    QStringList history, log, sensors, outbox;
    QString error;
};

QStringList rows(Database& db, const QString& table)
{
    QStringList out;
    auto q = db.run(QStringLiteral("SELECT * FROM %1 ORDER BY id").arg(table));
    if (!q)
        return out;
    while (q->next()) {
        QStringList cols;
        for (int i = 0; i < q->record().count(); ++i)
            cols << q->value(i).toString();
        out << cols.join(QLatin1Char('|'));
    }
    return out;
}

double cpuSeconds()
{
    return double(std::clock()) / CLOCKS_PER_SEC;
}

RunResult runWeek(const QString& dbPath, const QString& data, bool box2d, bool jumping, int days)
{
    RunResult r;
    auto house = housefile::load(housefile::builtInPath());
    auto db = Database::open(dbPath);
    if (!house || !db) {
        r.error = house ? db.error() : house.error();
        return r;
    }
    const Millis start = housetime::parse(QStringLiteral("2026-12-14 06:00")).value(); // a Monday
    Clock clock = Clock::stepped(start);
    auto storeOpened = std::move(SensorStore::open(**db, clock)).value();
    SensorStore& store = *storeOpened;
    if (Status s = houseinstaller::install(**db, store, *house); !s) {
        r.error = s.error();
        return r;
    }
    std::unique_ptr<World> world;
    if (box2d)
        world = std::make_unique<sim::SimWorld>(*house, store, clock);
    else
        world = std::make_unique<ScriptedWorld>(store, *house, clock);
    HouseRuntimeOptions options = defaultRuntimeOptions();
    options.jumping = jumping;
    HouseRuntime runtime(**db, store, clock, *world, options);
    if (Status s = runtime.open(); !s) {
        r.error = s.error();
        return r;
    }
    const QString cases = data + QStringLiteral("/tests/data/behaviours");
    for (const QString& c : QDir(cases).entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        QFile f(cases + QLatin1Char('/') + c + QStringLiteral("/behaviours.json"));
        if (!f.open(QIODevice::ReadOnly))
            continue;
        if (auto n = runtime.behaviours().importJson(f.readAll(), c); !n) {
            r.error = n.error();
            return r;
        }
    }
    auto script =
        script::load(data + QStringLiteral("/resources/scenarios/soak/busy-day.script.json"), *house);
    if (!script) {
        r.error = script.error();
        return r;
    }
    runtime.setEvents(ScriptStream(*script, start, start + days * kDay));

    QElapsedTimer wall;
    const double cpu0 = cpuSeconds();
    wall.start();
    for (int d = 0; d < days; ++d)
        runtime.runUntil(start + (d + 1) * kDay);
    r.wallS = double(wall.nsecsElapsed()) / 1e9;
    r.cpuS = cpuSeconds() - cpu0;
    r.steps = runtime.steps();
    r.jumps = runtime.jumps();
    r.ticks = runtime.ticks();
    r.skipped = runtime.skippedTicks();
    r.history = rows(**db, QStringLiteral("action_history"));
    r.log = rows(**db, QStringLiteral("sensor_log"));
    r.sensors = rows(**db, QStringLiteral("sensors"));
    r.outbox = rows(**db, QStringLiteral("outbox"));
    if (!runtime.problems().isEmpty())
        r.error = runtime.problems().join(QStringLiteral("; "));
    return r;
}

void print(const char* name, const RunResult& r, double span)
{
    const qint64 advances = r.steps + r.jumps;
    std::printf("%-22s %8.2f s %8.2f s %12.0fx %11lld %9lld %11lld %11lld %9.2f µs\n", name, r.wallS, r.cpuS,
                span / r.wallS, static_cast<long long>(r.steps), static_cast<long long>(r.jumps),
                static_cast<long long>(r.ticks), static_cast<long long>(r.skipped),
                advances ? r.wallS * 1e6 / double(advances) : 0.0);
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    int days = 7;
    bool box2d = true, onlyJump = false;
    for (int i = 1; i < argc; ++i) {
        const QByteArray a = argv[i];
        if (a == "--days" && i + 1 < argc)
            days = QByteArray(argv[++i]).toInt();
        else if (a == "--world" && i + 1 < argc)
            box2d = QByteArray(argv[++i]) != "scripted";
        else if (a == "--only" && i + 1 < argc)
            onlyJump = QByteArray(argv[++i]) == "jump";
        else if (!a.startsWith("--benchmark_")) {
            std::fprintf(stderr, "bench_fasttime: unknown option %s\n", argv[i]);
            return 2;
        }
    }
    if (days < 1) {
        std::fprintf(stderr, "bench_fasttime: --days must be 1 or more\n");
        return 2;
    }
    QTemporaryDir tmp;
    const QString data = QStringLiteral(TEACHSHOW_SOURCE_DIR);
    const double span = double(days) * 86400.0;
    std::printf("fast headless time: %d days of every behaviour case with the busy resident, %s house\n",
                days, box2d ? "Box2D" : "scripted");
    std::printf("%-22s %10s %10s %13s %11s %9s %11s %11s %12s\n", "run", "wall", "CPU", "vs real time",
                "steps", "jumps", "ticks", "skipped", "per advance");
    std::fflush(stdout);
    RunResult stepped;
    if (!onlyJump) {
        stepped = runWeek(tmp.filePath(QStringLiteral("stepped.db")), data, box2d, false, days);
        if (!stepped.error.isEmpty()) {
            std::fprintf(stderr, "bench_fasttime: %s\n", qPrintable(stepped.error));
            return 1;
        }
        print(box2d ? "stepping every 1/30 s" : "stepping every 100 ms", stepped, span);
        std::fflush(stdout);
    }
    const RunResult jumped = runWeek(tmp.filePath(QStringLiteral("jumped.db")), data, box2d, true, days);
    if (!jumped.error.isEmpty()) {
        std::fprintf(stderr, "bench_fasttime: %s\n", qPrintable(jumped.error));
        return 1;
    }
    print("jumping", jumped, span);
    std::printf("robot actions and sensor changes: %lld history rows, %lld log rows\n",
                static_cast<long long>(jumped.history.size()), static_cast<long long>(jumped.log.size()));
    if (onlyJump)
        return 0;
    std::printf("jumping is %.1fx faster than stepping (wall), %.1fx (CPU); %.1f%% of the steps\n",
                stepped.wallS / jumped.wallS, stepped.cpuS / jumped.cpuS,
                100.0 * double(jumped.steps) / double(std::max<qint64>(1, stepped.steps)));
    const bool same = stepped.history == jumped.history && stepped.log == jumped.log &&
                      stepped.sensors == jumped.sensors && stepped.outbox == jumped.outbox;
    std::printf(same ? "same history, sensor log, sensors and outbox, row for row: yes\n"
                     : "same history, sensor log, sensors and outbox, row for row: NO\n");
    return same ? 0 : 1;
}
