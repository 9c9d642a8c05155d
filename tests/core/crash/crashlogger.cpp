// A child process for the crash tests, killed with SIGKILL by the test while it writes:
//   crashlogger log    PATH   logs sensor changes as fast as it can
//   crashlogger teach  PATH   teaches diary reminders one after another (each a group of behaviours)
//   crashlogger record PATH   records "Showing N" activities of a few samples each, one after another
// After each committed step it prints the number of steps committed so far.
// For the two-process tests:
//   crashlogger open   PATH      opens (creating and migrating) the database, prints "opened", exits
//   crashlogger hold   PATH MS   holds the database's write lock for MS milliseconds, in the middle
//                                of a write, printing "locked" once it has it
//   crashlogger lock   PATH      takes the database's DatabaseLock, prints "locked", then logs as "log"
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/houseindex.h"
#include "core/clock/clock.h"
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "core/learning/activitystore.h"
#include "core/learning/recorder.h"
#include "core/store/database.h"
#include "core/store/databaselock.h"
#include "core/store/sensorstore.h"

#include <QCoreApplication>
#include <QThread>
#include <cstdio>

using namespace ts;

namespace {

void committed(long n)
{
    std::printf("%ld\n", n);
    std::fflush(stdout);
}

int logForever(SensorStore& store, Clock& clock)
{
    for (long i = 1;; ++i) {
        clock.advance(kSecond);
        if (!store.setMany({{51, 1 - store.find(51)->value, {}}})) // always a change, always a log row
            return 5;
        committed(i);
    }
}

int teachForever(Database& db, SensorStore& store)
{
    auto indexOpened = HouseIndex::open(db, store);
    if (!indexOpened)
        return 3;
    HouseIndex& index = **indexOpened;
    BehaviourService service(db, store, index);
    if (!service.ensureBuiltInSkills())
        return 6;
    for (long i = 1;; ++i) {
        TemplateSpec spec;
        spec.kind = TemplateSpec::Kind::Diary;
        spec.name = QStringLiteral("Reminder %1 %2").arg(QCoreApplication::applicationPid()).arg(i);
        spec.time = 9 * kHour + (i % 600) * kMinute;
        spec.text = QStringLiteral("Reminder number %1").arg(i);
        // A repeat makes the answerable group (four sensors: issue 12); one of them keeps the ~90 reminders
        // of the three rounds within the 200 sensors a house has for what is taught.
        spec.repeatAfter = i == 1 ? kMinute : 0;
        spec.actions = {makeGoToPerson()};
        auto id = service.create(spec);
        if (!id) {
            std::fprintf(stderr, "%s\n", qPrintable(id.error()));
            return 7;
        }
        committed(i);
    }
}

int recordForever(Database& db, SensorStore& store, Clock& clock)
{
    learn::ActivityStore activities(db, store);
    learn::Recorder recorder(activities);
    for (long i = 1;; ++i) {
        if (!recorder.start(QStringLiteral("Showing %1 %2").arg(QCoreApplication::applicationPid()).arg(i)))
            return 8;
        for (int s = 0; s < 5; ++s) {
            clock.advance(kSecond);
            (void)store.set(51, 1 - store.find(51)->value);
            recorder.onSensorChanged(51);
            recorder.onTick(clock.now());
        }
        if (!recorder.finishAll())
            return 9;
        committed(i);
    }
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    if (argc < 3)
        return 2;
    const QByteArray mode = argv[1];
    const QString path = QString::fromLocal8Bit(argv[2]);
    std::unique_ptr<DatabaseLock> lock;
    if (mode == "lock") {
        auto taken = DatabaseLock::acquire(path);
        if (!taken) {
            std::fprintf(stderr, "%s\n", qPrintable(taken.error()));
            return 3;
        }
        lock = std::move(taken).value();
        std::puts("locked");
        std::fflush(stdout);
    }
    auto db = Database::open(path);
    if (!db) {
        std::fprintf(stderr, "%s\n", qPrintable(db.error()));
        return 3;
    }
    if (mode == "open") {
        std::puts("opened");
        return 0;
    }
    if (mode == "hold" && argc > 3) {
        Transaction tx(**db, Transaction::Mode::Exclusive);
        if (!tx.started() ||
            !(*db)->exec(QStringLiteral("INSERT INTO settings (key, value) VALUES ('held', 'yes')"
                                        " ON CONFLICT(key) DO UPDATE SET value = 'again'")))
            return 10;
        std::puts("locked");
        std::fflush(stdout);
        QThread::msleep(QByteArray(argv[3]).toULong());
        return tx.commit() ? 0 : 11;
    }
    Clock clock = Clock::stepped(housetime::parse(QStringLiteral("2026-12-14 08:00")).value());
    auto storeOpened = SensorStore::open(**db, clock);
    if (!storeOpened)
        return 3;
    SensorStore& store = **storeOpened;
    auto house = housefile::load(housefile::builtInPath());
    if (!house || !houseinstaller::install(**db, store, *house))
        return 4;
    if (mode == "log" || mode == "lock")
        return logForever(store, clock);
    if (mode == "teach")
        return teachForever(**db, store);
    if (mode == "record")
        return recordForever(**db, store, clock);
    return 2;
}
