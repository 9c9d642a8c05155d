// The soak (issue 7): N simulated days (default 30) on the Box2D robot house with every behaviour of
// tests/data/behaviours/ taught at once and a busy resident (resources/scenarios/soak/). Each day it
// checks that the diary behaviours fired exactly when they should (every day at 12:00 and 16:00; Mon,
// Wed, Fri at 12:15; Tue and Thu at 13:00; Thursdays at 14:00), and it reports the memory in use, the
// database size and the sensor log's growth; the log is kept 7 days, and each day it checks that
// retention thinned it. Exit code 0 when every check held and memory stayed flat.
//   soak [--days N] [--db PATH] [--data DIR]
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "core/runtime/houseruntime.h"
#include "core/scenario/script.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"
#include "sim/simworld.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTextStream>
#include <cstdio>

using namespace ts;

namespace {

long rssKiB()
{
    QFile f(QStringLiteral("/proc/self/status"));
    if (!f.open(QIODevice::ReadOnly))
        return 0;
    for (const QByteArray& line : f.readAll().split('\n'))
        if (line.startsWith("VmRSS:"))
            return line.mid(6).trimmed().split(' ').first().toLong();
    return 0;
}

/// The soak keeps the detailed log for the shortest choice, so a month exercises retention.
constexpr Millis kKeepLog = 7 * kDay;

struct Expect
{
    const char* behaviour;
    QSet<int> weekdays; ///< empty: every day
    Millis from, to;    ///< time of day window of the start
};

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QTextStream out(stdout);
    int days = 30;
    QString dbPath;
    QString data = QStringLiteral(TEACHSHOW_SOURCE_DIR);
    for (int i = 1; i + 1 < argc; i += 2) {
        const QByteArray a = argv[i];
        if (a == "--days")
            days = QByteArray(argv[i + 1]).toInt();
        else if (a == "--db")
            dbPath = QString::fromLocal8Bit(argv[i + 1]);
        else if (a == "--data")
            data = QString::fromLocal8Bit(argv[i + 1]);
    }
    if (days < 1) {
        std::fprintf(stderr, "soak: --days must be 1 or more\n");
        return 2;
    }
    QTemporaryDir tmp;
    if (dbPath.isEmpty())
        dbPath = tmp.filePath(QStringLiteral("soak.db"));

    auto house = housefile::load(housefile::builtInPath());
    auto db = Database::open(dbPath);
    if (!house || !db) {
        std::fprintf(stderr, "soak: %s\n", qPrintable(house ? db.error() : house.error()));
        return 1;
    }
    const Millis start = housetime::parse(QStringLiteral("2026-12-14 06:00")).value(); // a Monday
    Clock clock = Clock::stepped(start);
    auto storeOpened = std::move(SensorStore::open(**db, clock)).value();
    SensorStore& store = *storeOpened;
    if (Status s = houseinstaller::install(**db, store, *house); !s) {
        std::fprintf(stderr, "soak: %s\n", qPrintable(s.error()));
        return 1;
    }
    sim::SimWorld world(*house, store, clock);
    HouseRuntime runtime(**db, store, clock, world);
    if (Status s = runtime.open(); !s) {
        std::fprintf(stderr, "soak: %s\n", qPrintable(s.error()));
        return 1;
    }
    // Retention runs as at home: the shortest choice, so a month thins the log three times over.
    if (Status s = runtime.retention().setPeriod(kKeepLog); !s) {
        std::fprintf(stderr, "soak: %s\n", qPrintable(s.error()));
        return 1;
    }
    BehaviourService& service = runtime.behaviours();
    const QString cases = data + QStringLiteral("/tests/data/behaviours");
    int taught = 0;
    for (const QString& c : QDir(cases).entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        QFile f(cases + QLatin1Char('/') + c + QStringLiteral("/behaviours.json"));
        if (!f.open(QIODevice::ReadOnly))
            continue;
        auto n = service.importJson(f.readAll(), c);
        if (!n) {
            std::fprintf(stderr, "soak: %s\n", qPrintable(n.error()));
            return 1;
        }
        taught += *n;
    }
    auto script =
        script::load(data + QStringLiteral("/resources/scenarios/soak/busy-day.script.json"), *house);
    if (!script) {
        std::fprintf(stderr, "soak: %s\n", qPrintable(script.error()));
        return 1;
    }

    Scheduler& scheduler = runtime.scheduler();
    QList<HistoryEntry> today;
    int failures = 0;
    qint64 actions = 0;
    QObject::connect(&scheduler, &Scheduler::recorded, [&](const HistoryEntry& e) {
        today.append(e);
        failures += e.event == HistoryEntry::Event::Failed ? 1 : 0;
        actions += e.event == HistoryEntry::Event::Action ? 1 : 0;
    });
    runtime.setEvents(ScriptStream(*script, start, start + days * kDay));

    const QList<Expect> expects = {
        {"Medicine at noon", {}, 12 * kHour, 13 * kHour},
        {"Medicine at four", {}, 16 * kHour, 17 * kHour},
        {"Lunch is coming", {1, 3, 5}, 12 * kHour + 15 * kMinute, 13 * kHour},
        {"Irene visits", {2, 4}, 13 * kHour, 14 * kHour},
        {"Call Mary", {4}, 14 * kHour, 15 * kHour},
    };
    out << QStringLiteral("soak: %1 user behaviours, %2 scheduled behaviours, %3 days from %4\n")
               .arg(taught)
               .arg(scheduler.behaviours().size())
               .arg(days)
               .arg(housetime::format(start));
    out << "day  date        wall s  RSS MiB  db MiB  log rows  actions  failed  checks\n";
    out.flush();
    QStringList problems;
    long rssDay2 = 0, rssLast = 0;
    QElapsedTimer wall;
    wall.start();
    for (int d = 0; d < days; ++d) {
        const Millis dayStart = start + d * kDay;
        runtime.runUntil(dayStart + kDay);
        const int wd = housetime::weekday(dayStart);
        QStringList wrong;
        for (const Expect& e : expects) {
            int n = 0;
            for (const HistoryEntry& h : today)
                if (h.event == HistoryEntry::Event::Started &&
                    h.behaviourName == QLatin1String(e.behaviour)) {
                    const Millis tod = housetime::timeOfDay(h.at);
                    n += (tod >= e.from && tod < e.to) ? 1 : 100; // a start outside its window is wrong
                }
            const int want = (e.weekdays.isEmpty() || e.weekdays.contains(wd)) ? 1 : 0;
            if (n != want)
                wrong << QStringLiteral("%1 started %2 (want %3)")
                             .arg(QLatin1String(e.behaviour))
                             .arg(n)
                             .arg(want);
        }
        // Retention thinned the log at midnight: before that cut only each sensor's last value is left.
        const Millis cut = housetime::startOfDay(dayStart + kDay) - kKeepLog;
        if (cut > start) {
            auto old = (*db)->run(QStringLiteral("SELECT COUNT(*), COUNT(DISTINCT sensor_id) FROM sensor_log "
                                                 "WHERE at < ?"),
                                  {qint64(cut)});
            if (!old || !old->next() || old->value(0).toLongLong() != old->value(1).toLongLong())
                wrong << QStringLiteral("the log keeps more than each sensor's last value from before %1")
                             .arg(housetime::format(cut));
        }
        const long rss = rssKiB();
        if (d == 1)
            rssDay2 = rss;
        rssLast = rss;
        const double dbMiB =
            (QFileInfo(dbPath).size() + QFileInfo(dbPath + QStringLiteral("-wal")).size()) / 1048576.0;
        out << QStringLiteral("%1  %2  %3  %4  %5  %6  %7  %8  %9\n")
                   .arg(d + 1, 3)
                   .arg(housetime::format(dayStart).left(10))
                   .arg(wall.elapsed() / 1000.0, 6, 'f', 1)
                   .arg(rss / 1024.0, 7, 'f', 1)
                   .arg(dbMiB, 6, 'f', 2)
                   .arg(store.logSize(), 8)
                   .arg(actions, 7)
                   .arg(failures, 6)
                   .arg(wrong.isEmpty() ? QStringLiteral("ok") : wrong.join(QStringLiteral("; ")));
        out.flush();
        for (const QString& w : wrong)
            problems << QStringLiteral("day %1: %2").arg(d + 1).arg(w);
        today.clear();
    }
    problems << runtime.problems();
    // Flat memory: after the first day's caches fill, the month adds no more than 16 MiB.
    if (days >= 3 && rssLast - rssDay2 > 16 * 1024)
        problems << QStringLiteral("memory grew from %1 to %2 MiB").arg(rssDay2 / 1024).arg(rssLast / 1024);
    auto check = (*db)->run(QStringLiteral("PRAGMA integrity_check"));
    if (!check || !check->next() || check->value(0).toString() != QLatin1String("ok"))
        problems << QStringLiteral("the database failed its integrity check");
    out << (problems.isEmpty() ? QStringLiteral("soak: every check held\n")
                               : QStringLiteral("soak: %1 problems\n  %2\n")
                                     .arg(problems.size())
                                     .arg(problems.join(QStringLiteral("\n  "))));
    return problems.isEmpty() ? 0 : 1;
}
