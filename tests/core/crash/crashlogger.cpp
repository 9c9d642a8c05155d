// A child process for the crash tests: logs sensor changes into a database file as fast as it can
// and prints, after each committed change, how many it has committed. The test kills it with SIGKILL.
#include "clock/clock.h"
#include "store/database.h"
#include "store/sensorstore.h"

#include <QCoreApplication>

#include <cstdio>

using namespace ts;

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    if (argc < 2)
        return 2;
    auto db = Database::open(QString::fromLocal8Bit(argv[1]));
    if (!db)
        return 3;
    Clock clock = Clock::stepped(housetime::parse(QStringLiteral("2026-12-14 08:00")).value());
    SensorStore store(**db, clock);
    SensorDef d;
    d.id = 51;
    d.name = QStringLiteral("Kettle");
    d.type = QStringLiteral("power");
    if (!store.define(d))
        return 4;
    for (long i = 1;; ++i) {
        clock.advance(kSecond);
        if (!store.setMany({{51, 1 - store.find(51)->value, {}}})) // always a change, always a log row
            return 5;
        std::printf("%ld\n", i);
        std::fflush(stdout);
    }
}
