// A child process for the crash tests, killed with SIGKILL by the test while it writes:
//   crashlogger log    PATH   logs sensor changes as fast as it can
//   crashlogger teach  PATH   teaches diary reminders one after another (each a group of behaviours)
//   crashlogger record PATH   records "Showing N" activities of a few samples each, one after another
// After each committed step it prints the number of steps committed so far.
#include "behaviour/behaviourservice.h"
#include "behaviour/houseindex.h"
#include "behaviour/actionfactory.h"
#include "clock/clock.h"
#include "house/housefile.h"
#include "house/houseinstaller.h"
#include "learning/activitystore.h"
#include "learning/recorder.h"
#include "store/database.h"
#include "store/sensorstore.h"

#include <QCoreApplication>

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
    HouseIndex index(db, store);
    BehaviourService service(db, store, index);
    if (!service.ensureBuiltInSkills())
        return 6;
    for (long i = 1;; ++i) {
        TemplateSpec spec;
        spec.kind = TemplateSpec::Kind::Diary;
        spec.name = QStringLiteral("Reminder %1 %2").arg(QCoreApplication::applicationPid()).arg(i);
        spec.time = 9 * kHour + (i % 600) * kMinute;
        spec.text = QStringLiteral("Reminder number %1").arg(i);
        spec.repeatAfter = kMinute;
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
    auto db = Database::open(QString::fromLocal8Bit(argv[2]));
    if (!db)
        return 3;
    Clock clock = Clock::stepped(housetime::parse(QStringLiteral("2026-12-14 08:00")).value());
    SensorStore store(**db, clock);
    auto house = housefile::load(housefile::builtInPath());
    if (!house || !houseinstaller::install(**db, store, *house))
        return 4;
    if (mode == "log")
        return logForever(store, clock);
    if (mode == "teach")
        return teachForever(**db, store);
    if (mode == "record")
        return recordForever(**db, store, clock);
    return 2;
}
