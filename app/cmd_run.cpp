// `teachshow run`: the house with no window, in real time, as a home runs it: the simulated house, or with
// --mqtt a real home's sensors and robot through an MQTT broker (docs/mqtt.md). It runs until SIGTERM or
// SIGINT, then finishes the step it is in, saves the house time and exits 0. One line per robot action goes
// to stdout as it happens (line-buffered, for a journal); what it starts on and why it stops go to stderr.
#include "app/appcontext.h"
#include "app/commands.h"
#include "app/mqttoptions.h"
#include "app/stopsignals.h"
#include "core/runtime/houseruntime.h"
#include "sim/simworld.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTextStream>
#include <cstdio>
#include <ctime>

namespace ts::app {

namespace {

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
    // The MQTT options are checked before the database is touched, so a wrong one changes nothing.
    auto mqttWanted = mqttChoice(parser);
    if (!mqttWanted) {
        err << mqttWanted.error() << Qt::endl;
        return 2;
    }
    // A stepped clock that this loop moves with the wall clock; a house that ran before resumes from the
    // house time it was left at (the runtime's default).
    auto ctx = AppContext::open(parser, std::make_unique<Clock>(Clock::stepped(
                                            housetime::fromDateTime(QDateTime::currentDateTime()))));
    if (!ctx) {
        err << ctx.error() << Qt::endl;
        return 1;
    }
    AppContext& c = **ctx;
    std::unique_ptr<sim::SimWorld> simulated;
    std::unique_ptr<mqtt::MqttHome> home;
    HouseRuntimeOptions options = defaultRuntimeOptions();
    if (*mqttWanted) {
        home = std::make_unique<mqtt::MqttHome>((*mqttWanted)->settings, *c.store, c.house,
                                                (*mqttWanted)->robot);
        QObject::connect(&home->bridge(), &mqtt::MqttBridge::logLine,
                         [&err](const QString& line) { err << line << Qt::endl; });
        options.delivery = &home->carers();
        options.resume = false; // a real home's time is the wall clock's
    } else {
        simulated = std::make_unique<sim::SimWorld>(c.house, *c.store, *c.clock);
    }
    World& world = home ? static_cast<World&>(home->world()) : static_cast<World&>(*simulated);
    HouseRuntime runtime(*c.db, *c.store, *c.clock, world, options);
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

    if (home) {
        if (Status s = home->start(); !s) {
            err << s.error() << Qt::endl;
            return 2;
        }
    }
    const Millis houseStart = c.clock->now();
    const Millis step = world.stepSize();
    QElapsedTimer real;
    real.start();
    while (!stopRequested()) {
        runtime.runUntil(houseStart + real.elapsed());
        QCoreApplication::processEvents(); // the broker's news comes through queued signals
        sleepFor(step);                    // a signal cuts it short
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
        addMqttOptions(p);
    };
    c.run = run;
    return c;
}

} // namespace ts::app
