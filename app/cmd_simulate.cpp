// `teachshow simulate`: runs behaviours against a script of events, headless and as fast as possible,
// and prints what the robot did and why, with the simulated times.
#include "appcontext.h"
#include "commands.h"
#include "house/housefile.h"
#include "house/houseinstaller.h"
#include "runtime/houseruntime.h"
#include "scenario/script.h"
#include "store/database.h"
#include "store/sensorstore.h"
#include "worldfactory.h"

#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTextStream>

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace ts::app {

namespace {

/// The longest run: a year (a leap year's days).
constexpr Millis kMaxSpan = 366 * kDay;

std::optional<Millis> parseSpan(const QString& text)
{
    static const QRegularExpression re(QStringLiteral("^\\s*(\\d+)\\s*(d|h|m|s)\\s*$"));
    const auto m = re.match(text.toLower());
    if (!m.hasMatch())
        return std::nullopt;
    bool ok = false;
    const qint64 n = m.captured(1).toLongLong(&ok);
    const QString u = m.captured(2);
    const Millis unit = u == QLatin1String("d")   ? kDay
                        : u == QLatin1String("h") ? kHour
                        : u == QLatin1String("m") ? kMinute
                                                  : kSecond;
    if (!ok || n <= 0)
        return std::nullopt;
    if (n > kMaxSpan / unit) // compared before multiplying, so no count overflows
        return Millis(-1);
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
    auto span = parseSpan(parser.value(QStringLiteral("span")));
    if (span && *span < 0) {
        err << "--span: " << parser.value(QStringLiteral("span"))
            << " is longer than a simulation may run: at most a year (366d)" << Qt::endl;
        return 2;
    }
    if (!span) {
        err << "--span: " << parser.value(QStringLiteral("span"))
            << " is not a span of time (write it like 1d, 12h or 90m)" << Qt::endl;
        return 2;
    }
    bool seedOk = false;
    const quint64 seed = parser.value(QStringLiteral("seed")).toULongLong(&seedOk);
    if (!seedOk) {
        err << "--seed: " << parser.value(QStringLiteral("seed")) << " is not a whole number" << Qt::endl;
        return 2;
    }

    // A run is an experiment: by default it uses a database of its own, in memory, with the house of
    // --house (or the built-in one). With --db it opens that database as every command does
    // (AppContext): its lock, and the house it remembers, which another --house may not replace
    // without --replace-house, so an experiment never deletes a home's sensors or their history.
    std::unique_ptr<AppContext> ctx;
    std::unique_ptr<Database> ownDb;
    std::unique_ptr<Clock> ownClock;
    std::unique_ptr<SensorStore> ownStore;
    HouseModel ownHouse;
    if (parser.isSet(dbOption())) {
        auto opened = AppContext::open(parser, std::make_unique<Clock>(Clock::stepped(*start)));
        if (!opened) {
            err << opened.error() << Qt::endl;
            return 1;
        }
        ctx = std::move(opened).value();
        if (ctx->readOnly) {
            err << "--read-only: simulate runs the house, which writes to the database; leave out --read-only, "
                   "or leave out --db to run in memory"
                << Qt::endl;
            return 2;
        }
    } else {
        const QString housePath =
            parser.isSet(houseOption()) ? parser.value(houseOption()) : housefile::builtInPath();
        auto loaded = housefile::load(housePath);
        if (!loaded) {
            err << loaded.error() << Qt::endl;
            return 1;
        }
        ownHouse = std::move(loaded).value();
        auto opened = Database::open(QStringLiteral(":memory:"));
        if (!opened) {
            err << opened.error() << Qt::endl;
            return 1;
        }
        ownDb = std::move(opened).value();
        ownClock = std::make_unique<Clock>(Clock::stepped(*start));
        ownStore = std::make_unique<SensorStore>(*ownDb, *ownClock);
        if (Status s = houseinstaller::install(*ownDb, *ownStore, ownHouse); !s) {
            err << s.error() << Qt::endl;
            return 1;
        }
    }
    Database& database = ctx ? *ctx->db : *ownDb;
    Clock& clock = ctx ? *ctx->clock : *ownClock;
    SensorStore& sensors = ctx ? *ctx->store : *ownStore;
    const HouseModel& houseModel = ctx ? ctx->house : ownHouse;
    const HouseModel* house = &houseModel;
    Script script;
    if (parser.isSet(QStringLiteral("script"))) {
        auto loadedScript = script::load(parser.value(QStringLiteral("script")), *house);
        if (!loadedScript) {
            err << loadedScript.error() << Qt::endl;
            return 1;
        }
        script = *loadedScript;
    }
    auto world = makeWorld(parser.value(QStringLiteral("world")), sensors, *house, clock);
    if (!world) {
        err << world.error() << Qt::endl;
        return 2;
    }
    // An experiment starts at --start, not where the database's house was left.
    HouseRuntimeOptions options = defaultRuntimeOptions();
    options.seed = seed;
    options.resume = false;
    // Headless, time in which nothing can change is jumped over: the same lines at the same times.
    options.jumping = !parser.isSet(QStringLiteral("step-every-frame"));
    HouseRuntime runtime(database, sensors, clock, **world, options);
    if (Status s = runtime.open(); !s) {
        err << s.error() << Qt::endl;
        return 1;
    }
    for (const QString& notice : runtime.notices())
        err << notice << Qt::endl;
    if (parser.isSet(QStringLiteral("behaviours"))) {
        auto n = runtime.behaviours().importFile(parser.value(QStringLiteral("behaviours")));
        if (!n) {
            err << n.error() << Qt::endl;
            return 1;
        }
    }
    const HouseIndex& index = runtime.houseIndex();
    Scheduler& scheduler = runtime.scheduler();
    // Each line as it happens (a long run is watched); progress on stderr when a person watches.
    const bool progress = isatty(fileno(stderr)) != 0;
    bool progressShown = false;
    auto emitLine = [&](const QString& text) {
        if (progressShown) {
            err << "\r\x1b[K" << Qt::flush;
            progressShown = false;
        }
        out << text << Qt::endl;
    };
    if (!json) {
        emitLine(QStringLiteral("%1: %2 behaviours, from %3 for %4 (seed %5)")
                     .arg(house->name, QString::number(scheduler.behaviours().size()), housetime::format(*start),
                          housetime::formatDuration(*span), QString::number(seed)));
    }
    QObject::connect(&scheduler, &Scheduler::recorded, [&](const HistoryEntry& e) {
        if (json) {
            emitLine(line({{QStringLiteral("at"), housetime::format(e.at)},
                           {QStringLiteral("t"), double(e.at)},
                           {QStringLiteral("event"), historyEventName(e.event)},
                           {QStringLiteral("behaviour"), e.behaviourName},
                           {QStringLiteral("detail"), e.detail},
                           {QStringLiteral("reason"), e.reason}}));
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
        emitLine(text);
    });
    // Where the house's objects go (issue 15): picked up, on the tray, handed over, put down.
    QObject::connect(&sensors, &SensorStore::sensorChanged, [&](int id, double value, double previous, Millis at) {
        const SensorState* s = sensors.find(id);
        if (!s || s->type != QLatin1String("object"))
            return;
        if (json) {
            emitLine(line({{QStringLiteral("at"), housetime::format(at)},
                           {QStringLiteral("t"), double(at)},
                           {QStringLiteral("event"), QStringLiteral("object")},
                           {QStringLiteral("object"), s->name},
                           {QStringLiteral("from"), index.valueWord(id, previous)},
                           {QStringLiteral("to"), index.valueWord(id, value)}}));
        } else {
            emitLine(QStringLiteral("%1  %2 the %3: %4 -> %5")
                         .arg(housetime::format(at))
                         .arg(QStringLiteral("object"), -8)
                         .arg(s->name, index.valueWord(id, previous), index.valueWord(id, value)));
        }
    });
    runtime.setEvents(ScriptStream(script, *start, *start + *span));
    runtime.onEvent([&](const ScriptEvent& e, const Status& s) {
        QString what = scriptActionName(e.action);
        if (e.sensorId)
            what += QLatin1Char(' ') + index.sensorName(e.sensorId);
        if (e.placeId > 0)
            what += QLatin1Char(' ') + index.locationName(e.placeId);
        if (e.action == ScriptEvent::Action::Set)
            what += QStringLiteral(" to ") + index.valueWord(e.sensorId, e.value);
        if (e.action == ScriptEvent::Action::Tray)
            what += e.value != 0 ? QStringLiteral(" full") : QStringLiteral(" empty");
        if (e.action == ScriptEvent::Action::PutDown && e.placeId < 0)
            what += QStringLiteral(" on the tray");
        if (json) {
            emitLine(line({{QStringLiteral("at"), housetime::format(e.at)},
                           {QStringLiteral("t"), double(e.at)},
                           {QStringLiteral("event"), QStringLiteral("script")},
                           {QStringLiteral("detail"), what},
                           {QStringLiteral("source"), e.source},
                           {QStringLiteral("error"), s ? QString() : s.error()}}));
        } else {
            emitLine(QStringLiteral("%1  %2 %3")
                         .arg(housetime::format(e.at))
                         .arg(QStringLiteral("script"), -8)
                         .arg(what) +
                     (s ? QString() : QStringLiteral("  (could not: %1)").arg(s.error())));
        }
    });
    int starts = 0, said = 0, failures = 0;
    QObject::connect(&scheduler, &Scheduler::recorded, [&](const HistoryEntry& e) {
        starts += e.event == HistoryEntry::Event::Started ? 1 : 0;
        said += e.event == HistoryEntry::Event::Action && e.detail.startsWith(QStringLiteral("say ")) ? 1 : 0;
        failures += e.event == HistoryEntry::Event::Failed ? 1 : 0;
    });
    // In hours of house time: their ends are on the 500 ms tick grid, so the run is the same run.
    const Millis end = *start + *span;
    QElapsedTimer shown;
    shown.start();
    for (Millis t = *start; t < end;) {
        t = std::min(t + kHour, end);
        runtime.runUntil(t);
        if (progress && (shown.elapsed() >= 200 || t == end)) {
            err << QStringLiteral("\rsimulated %1 of %2 (%3 %)\x1b[K")
                       .arg(housetime::formatDuration(t - *start), housetime::formatDuration(*span))
                       .arg(100.0 * double(t - *start) / double(*span), 0, 'f', 1)
                << Qt::flush;
            progressShown = true;
            shown.restart();
        }
    }
    if (progressShown) {
        err << "\r\x1b[K" << Qt::flush;
        progressShown = false;
    }
    if (!json)
        emitLine(
            QStringLiteral("%1 behaviour starts, %2 things said, %3 failures, %4 script events that could "
                           "not be applied")
                .arg(starts)
                .arg(said)
                .arg(failures)
                .arg(runtime.problems().size()));
    return runtime.problems().isEmpty() ? 0 : 3;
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
        p.addOption({QStringLiteral("step-every-frame"),
                     QStringLiteral("Step the house every frame (1/30 s) instead of jumping over the time in "
                                    "which nothing can change (the same result, slower).")});
    };
    c.run = run;
    return c;
}

} // namespace ts::app
