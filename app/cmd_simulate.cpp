// `teachshow simulate`: runs behaviours against a script of events, headless and as fast as possible,
// and prints what the robot did and why, with the simulated times.
#include "behaviour/behaviourservice.h"
#include "behaviour/houseindex.h"
#include "behaviour/outbox.h"
#include "behaviour/scheduler.h"
#include "commands.h"
#include "house/housefile.h"
#include "house/houseinstaller.h"
#include "scenario/runner.h"
#include "scenario/script.h"
#include "store/database.h"
#include "store/sensorstore.h"
#include "worldfactory.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTextStream>

namespace ts::app {

namespace {

std::optional<Millis> parseSpan(const QString& text)
{
    static const QRegularExpression re(QStringLiteral("^\\s*(\\d+)\\s*(d|h|m|s)\\s*$"));
    const auto m = re.match(text.toLower());
    if (!m.hasMatch())
        return std::nullopt;
    const qint64 n = m.captured(1).toLongLong();
    const QString u = m.captured(2);
    const Millis unit = u == QLatin1String("d")   ? kDay
                        : u == QLatin1String("h") ? kHour
                        : u == QLatin1String("m") ? kMinute
                                                  : kSecond;
    if (n <= 0 || n * unit > 366 * kDay)
        return std::nullopt;
    return n * unit;
}

QString eventWord(HistoryEntry::Event e)
{
    switch (e) {
    case HistoryEntry::Event::Started:
        return QStringLiteral("start");
    case HistoryEntry::Event::Stopped:
        return QStringLiteral("stop");
    case HistoryEntry::Event::Preempted:
        return QStringLiteral("preempt");
    case HistoryEntry::Event::Completed:
        return QStringLiteral("done");
    case HistoryEntry::Event::Action:
        return QStringLiteral("action");
    case HistoryEntry::Event::Failed:
        return QStringLiteral("FAILED");
    }
    return {};
}

QString line(const QJsonObject& o)
{
    return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact));
}

int run(QCommandLineParser& parser)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    const bool json = parser.isSet(QStringLiteral("json"));

    const QString startText = parser.value(QStringLiteral("start"));
    const auto start = housetime::parse(startText);
    if (!start) {
        err << "--start: " << startText << " is not a date and time (write it like \"2026-12-14 08:00\")"
            << Qt::endl;
        return 2;
    }
    const auto span = parseSpan(parser.value(QStringLiteral("span")));
    if (!span) {
        err << "--span: " << parser.value(QStringLiteral("span"))
            << " is not a span of time (write it like 1d, 12h or 90m, at most a year)" << Qt::endl;
        return 2;
    }
    bool seedOk = false;
    const quint64 seed = parser.value(QStringLiteral("seed")).toULongLong(&seedOk);
    if (!seedOk) {
        err << "--seed: " << parser.value(QStringLiteral("seed")) << " is not a whole number" << Qt::endl;
        return 2;
    }

    const QString housePath =
        parser.isSet(houseOption()) ? parser.value(houseOption()) : housefile::builtInPath();
    auto house = housefile::load(housePath);
    if (!house) {
        err << house.error() << Qt::endl;
        return 1;
    }
    Script script;
    if (parser.isSet(QStringLiteral("script"))) {
        auto s = script::load(parser.value(QStringLiteral("script")), *house);
        if (!s) {
            err << s.error() << Qt::endl;
            return 1;
        }
        script = *s;
    }
    // A run is an experiment: by default it uses a database of its own, in memory.
    auto db =
        Database::open(parser.isSet(dbOption()) ? parser.value(dbOption()) : QStringLiteral(":memory:"));
    if (!db) {
        err << db.error() << Qt::endl;
        return 1;
    }
    Clock clock = Clock::stepped(*start);
    SensorStore sensors(**db, clock);
    if (Status s = houseinstaller::install(**db, sensors, *house); !s) {
        err << s.error() << Qt::endl;
        return 1;
    }
    HouseIndex index(**db, sensors);
    BehaviourService service(**db, sensors, index);
    if (Status s = service.ensureBuiltInSkills(); !s) {
        err << s.error() << Qt::endl;
        return 1;
    }
    if (parser.isSet(QStringLiteral("behaviours"))) {
        auto n = service.importFile(parser.value(QStringLiteral("behaviours")));
        if (!n) {
            err << n.error() << Qt::endl;
            return 1;
        }
    }
    auto world = makeWorld(parser.value(QStringLiteral("world")), sensors, *house, clock);
    if (!world) {
        err << world.error() << Qt::endl;
        return 2;
    }
    ActionHistory history(**db);
    Outbox outbox(**db);
    Scheduler scheduler(sensors, index, (*world)->robot(), seed);
    scheduler.setHistory(&history);
    scheduler.setOutbox(&outbox);
    if (Status s = scheduler.reload(); !s) {
        err << s.error() << Qt::endl;
        return 1;
    }
    if (!json) {
        out << QStringLiteral("%1: %2 behaviours, from %3 for %4 (seed %5)\n")
                   .arg(house->name, QString::number(scheduler.behaviours().size()), housetime::format(*start),
                        housetime::formatDuration(*span), QString::number(seed));
    }
    QObject::connect(&scheduler, &Scheduler::recorded, [&](const HistoryEntry& e) {
        if (json) {
            out << line({{QStringLiteral("at"), housetime::format(e.at)},
                         {QStringLiteral("t"), double(e.at)},
                         {QStringLiteral("event"), historyEventName(e.event)},
                         {QStringLiteral("behaviour"), e.behaviourName},
                         {QStringLiteral("detail"), e.detail},
                         {QStringLiteral("reason"), e.reason}})
                << '\n';
            return;
        }
        QString text = QStringLiteral("%1  %2 %3")
                           .arg(housetime::format(e.at))
                           .arg(eventWord(e.event), -8)
                           .arg(e.behaviourName);
        if (!e.detail.isEmpty())
            text += QStringLiteral(": ") + e.detail;
        if (!e.reason.isEmpty())
            text += QStringLiteral("  (%1)").arg(e.reason);
        out << text << '\n';
    });
    ScenarioRunner runner(**world, scheduler, clock);
    runner.setEvents(ScriptStream(script, *start, *start + *span));
    runner.onEvent([&](const ScriptEvent& e, const Status& s) {
        QString what = scriptActionName(e.action);
        if (e.sensorId)
            what += QLatin1Char(' ') + index.sensorName(e.sensorId);
        if (e.placeId)
            what += QLatin1Char(' ') + index.locationName(e.placeId);
        if (e.action == ScriptEvent::Action::Set)
            what += QStringLiteral(" to ") + index.valueWord(e.sensorId, e.value);
        if (e.action == ScriptEvent::Action::Tray)
            what += e.value != 0 ? QStringLiteral(" full") : QStringLiteral(" empty");
        if (json) {
            out << line({{QStringLiteral("at"), housetime::format(e.at)},
                         {QStringLiteral("t"), double(e.at)},
                         {QStringLiteral("event"), QStringLiteral("script")},
                         {QStringLiteral("detail"), what},
                         {QStringLiteral("source"), e.source},
                         {QStringLiteral("error"), s ? QString() : s.error()}})
                << '\n';
        } else {
            out << QStringLiteral("%1  %2 %3")
                       .arg(housetime::format(e.at))
                       .arg(QStringLiteral("script"), -8)
                       .arg(what)
                << (s ? QString() : QStringLiteral("  (could not: %1)").arg(s.error())) << '\n';
        }
    });
    int starts = 0, said = 0, failures = 0;
    QObject::connect(&scheduler, &Scheduler::recorded, [&](const HistoryEntry& e) {
        starts += e.event == HistoryEntry::Event::Started ? 1 : 0;
        said += e.event == HistoryEntry::Event::Action && e.detail.startsWith(QStringLiteral("say ")) ? 1 : 0;
        failures += e.event == HistoryEntry::Event::Failed ? 1 : 0;
    });
    runner.runUntil(*start + *span);
    if (!json)
        out << QStringLiteral(
                   "%1 behaviour starts, %2 things said, %3 failures, %4 script events that could not be "
                   "applied\n")
                   .arg(starts)
                   .arg(said)
                   .arg(failures)
                   .arg(runner.problems().size());
    out.flush();
    return runner.problems().isEmpty() ? 0 : 3;
}

} // namespace

Command simulateCommand()
{
    Command c;
    c.name = QStringLiteral("simulate");
    c.summary =
        QStringLiteral("Run behaviours against a script of events, headless, and print what the robot did.");
    c.needs = Command::Needs::Core;
    c.addOptions = [](QCommandLineParser& p) {
        p.addOption({QStringLiteral("behaviours"),
                     QStringLiteral("Behaviours to run (docs/behaviour-format.md)."),
                     QStringLiteral("FILE")});
        p.addOption({QStringLiteral("script"), QStringLiteral("Timed events (docs/script-format.md)."),
                     QStringLiteral("FILE")});
        p.addOption({QStringLiteral("start"),
                     QStringLiteral("House time to start at (default 2026-12-14 08:00)."),
                     QStringLiteral("TIME"), QStringLiteral("2026-12-14 08:00")});
        p.addOption({QStringLiteral("span"), QStringLiteral("How long to run: 1d, 12h, 90m (default 1d)."),
                     QStringLiteral("SPAN"), QStringLiteral("1d")});
        p.addOption({QStringLiteral("seed"), QStringLiteral("Seed for breaking priority ties (default 1)."),
                     QStringLiteral("N"), QStringLiteral("1")});
        p.addOption({QStringLiteral("world"),
                     QStringLiteral("What to run against: %1 (default sim).")
                         .arg(worldNames().join(QStringLiteral(", "))),
                     QStringLiteral("NAME"), QStringLiteral("sim")});
        p.addOption({QStringLiteral("json"), QStringLiteral("One JSON object per line.")});
    };
    c.run = run;
    return c;
}

} // namespace ts::app
