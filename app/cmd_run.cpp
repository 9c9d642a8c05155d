// `teachshow run`: the house with no window, in real time, as a home runs it (today the simulated house;
// later the real-home bridge). It runs until SIGTERM or SIGINT, then finishes the step it is in, saves
// the house time and exits 0. One line per robot action goes to stdout as it happens (line-buffered,
// for a journal); what it starts on and why it stops go to stderr.
#include "appcontext.h"
#include "commands.h"
#include "runtime/houseruntime.h"
#include "sim/simworld.h"

#include <QElapsedTimer>
#include <QTextStream>
#include <csignal>
#include <cstdio>
#include <ctime>

namespace ts::app {

namespace {

volatile std::sig_atomic_t g_stop = 0;

extern "C" void onStopSignal(int)
{
    g_stop = 1;
}

void catchStopSignals()
{
    struct sigaction sa = {};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0; // no SA_RESTART: a signal ends the sleep between steps at once
    sigaction(SIGTERM, &sa, nullptr);
    sigaction(SIGINT, &sa, nullptr);
}

void sleepFor(Millis ms)
{
    if (ms <= 0)
        return;
    timespec t{time_t(ms / 1000), long(ms % 1000) * 1000000L};
    nanosleep(&t, nullptr);
}

QString actionLine(const HistoryEntry& e)
{
    QString text = QStringLiteral("%1  %2").arg(housetime::format(e.at), e.behaviourName);
    if (e.event == HistoryEntry::Event::Failed)
        text += QStringLiteral(": FAILED");
    if (!e.detail.isEmpty())
        text += QStringLiteral(": ") + e.detail;
    if (!e.reason.isEmpty())
        text += QStringLiteral("  (%1)").arg(e.reason);
    return text;
}

int run(QCommandLineParser& parser)
{
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    QTextStream out(stdout);
    QTextStream err(stderr);
    catchStopSignals();
    // A stepped clock that this loop moves with the wall clock; a house that ran before resumes from the
    // house time it was left at (the runtime's default).
    auto ctx = AppContext::open(parser, std::make_unique<Clock>(Clock::stepped(
                                            housetime::fromDateTime(QDateTime::currentDateTime()))));
    if (!ctx) {
        err << ctx.error() << Qt::endl;
        return 1;
    }
    AppContext& c = **ctx;
    sim::SimWorld world(c.house, *c.store, *c.clock);
    HouseRuntime runtime(*c.db, *c.store, *c.clock, world);
    if (Status s = runtime.open(); !s) {
        err << s.error() << Qt::endl;
        return 1;
    }
    if (parser.isSet(QStringLiteral("behaviours"))) {
        auto n = runtime.behaviours().importFile(parser.value(QStringLiteral("behaviours")));
        if (!n) {
            err << n.error() << Qt::endl;
            return 1;
        }
    }
    QObject::connect(&runtime.scheduler(), &Scheduler::recorded, [&](const HistoryEntry& e) {
        if (e.event == HistoryEntry::Event::Action || e.event == HistoryEntry::Event::Failed)
            out << actionLine(e) << Qt::endl;
    });
    err << QStringLiteral("teachshow run: %1, %2 behaviours, house time %3. Stop with Ctrl+C or SIGTERM.")
               .arg(c.house.name)
               .arg(runtime.scheduler().behaviours().size())
               .arg(housetime::format(c.clock->now()))
        << Qt::endl;

    const Millis houseStart = c.clock->now();
    const Millis step = world.stepSize();
    QElapsedTimer real;
    real.start();
    while (!g_stop) {
        runtime.runUntil(houseStart + real.elapsed());
        sleepFor(step); // a signal cuts it short
    }
    if (Status s = runtime.saveTime(); !s) {
        err << s.error() << Qt::endl;
        return 1;
    }
    err << QStringLiteral("teachshow run: stopped at house time %1.").arg(housetime::format(c.clock->now()))
        << Qt::endl;
    return 0;
}

} // namespace

Command runCommand()
{
    Command c;
    c.name = QStringLiteral("run");
    c.summary =
        QStringLiteral("Run the house with no window, in real time, until stopped (a home's service).");
    c.needs = Command::Needs::Core;
    c.addOptions = [](QCommandLineParser& p) {
        p.addOption({QStringLiteral("behaviours"),
                     QStringLiteral("Behaviours to import first (docs/behaviour-format.md)."),
                     QStringLiteral("FILE")});
    };
    c.run = run;
    return c;
}

} // namespace ts::app
