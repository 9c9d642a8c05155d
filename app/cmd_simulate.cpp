// `teachshow simulate`: runs behaviours against a script of events, headless and as fast as possible,
// and prints what the robot did and why, with the simulated times.
#include "app/appcontext.h"
#include "app/commands.h"
#include "app/worldfactory.h"
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "core/runtime/houseruntime.h"
#include "core/scenario/script.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"
#include "core/util/faults.h"

#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>
#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace ts::app {

namespace {

/// The longest run: a year (a leap year's days).
constexpr Millis kMaxSpan = 366 * kDay;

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

/// What the command line asks for, checked.
struct Request
{
    Millis start = 0;
    Millis span = 0;
    quint64 seed = 1;
    bool json = false;
    bool jumping = true;
};

Result<Request> readRequest(const QCommandLineParser& parser)
{
    Request r;
    r.json = parser.isSet(QStringLiteral("json"));
    // Headless, time in which nothing can change is jumped over: the same lines at the same times.
    r.jumping = !parser.isSet(QStringLiteral("step-every-frame"));
    const QString startText = parser.value(QStringLiteral("start"));
    const auto start = housetime::parse(startText);
    if (!start)
        return fail(QStringLiteral("--start: %1 is not a date and time (write it like \"2026-12-14 08:00\")")
                        .arg(startText));
    r.start = *start;
    // The one duration parser (the behaviour files' too): 1d, 12h, 90m, 1h30m, 30s, 500ms.
    const QString spanText = parser.value(QStringLiteral("span"));
    const housetime::ParsedDuration span = housetime::parseDuration(spanText.trimmed().toLower(), kMaxSpan);
    if (span.problem == housetime::ParsedDuration::Problem::TooLong)
        return fail(QStringLiteral("--span: %1 is longer than a simulation may run: at most a year (366d)")
                        .arg(spanText));
    if (span.problem != housetime::ParsedDuration::Problem::None || span.value <= 0)
        return fail(
            QStringLiteral("--span: %1 is not a span of time (write it like 1d, 12h or 90m)").arg(spanText));
    r.span = span.value;
    bool seedOk = false;
    r.seed = parser.value(QStringLiteral("seed")).toULongLong(&seedOk);
    if (!seedOk)
        return fail(
            QStringLiteral("--seed: %1 is not a whole number").arg(parser.value(QStringLiteral("seed"))));
    return r;
}

/// The home a run uses. A run is an experiment: by default it uses a database of its own, in memory,
/// with the house of --house (or the built-in one). With --db it opens that database as every command
/// does (AppContext): its lock, and the house it remembers, which another --house may not replace
/// without --replace-house, so an experiment never deletes a home's sensors or their history.
struct Home
{
    std::unique_ptr<AppContext> ctx;
    std::unique_ptr<Database> ownDb;
    std::unique_ptr<Clock> ownClock;
    std::unique_ptr<SensorStore> ownStore;
    HouseModel ownHouse;

    Database& db() { return ctx ? *ctx->db : *ownDb; }
    Clock& clock() { return ctx ? *ctx->clock : *ownClock; }
    SensorStore& sensors() { return ctx ? *ctx->store : *ownStore; }
    const HouseModel& house() const { return ctx ? ctx->house : ownHouse; }
};

/// Opens the home; on failure `exitCode` is 2 for a refused request, 1 for a file or database fault.
Result<std::unique_ptr<Home>> openHome(const QCommandLineParser& parser, Millis start, int& exitCode)
{
    exitCode = 1;
    auto home = std::make_unique<Home>();
    if (parser.isSet(dbOption())) {
        auto opened = AppContext::open(parser, std::make_unique<Clock>(Clock::stepped(start)));
        if (!opened)
            return fail(opened.error());
        home->ctx = std::move(opened).value();
        if (home->ctx->readOnly) {
            exitCode = 2;
            return fail(QStringLiteral("--read-only: simulate runs the house, which writes to the database; "
                                       "leave out --read-only, or leave out --db to run in memory"));
        }
        return home;
    }
    const QString housePath =
        parser.isSet(houseOption()) ? parser.value(houseOption()) : housefile::builtInPath();
    auto loaded = housefile::load(housePath);
    if (!loaded)
        return fail(loaded.error());
    home->ownHouse = std::move(loaded).value();
    auto opened = Database::open(QStringLiteral(":memory:"));
    if (!opened)
        return fail(opened.error());
    home->ownDb = std::move(opened).value();
    home->ownClock = std::make_unique<Clock>(Clock::stepped(start));
    auto store = SensorStore::open(*home->ownDb, *home->ownClock);
    if (!store)
        return fail(store.error());
    home->ownStore = std::move(store).value();
    if (Status s = houseinstaller::install(*home->ownDb, *home->ownStore, home->ownHouse); !s)
        return fail(s.error());
    return home;
}

/// Prints what happens as it happens (a long run is watched), as text or as one JSON object per line,
/// and the run's progress on stderr when a person watches (a terminal).
class Printer
{
public:
    Printer(QTextStream& out, QTextStream& err, bool json, const HouseIndex& index)
        : m_out(out), m_err(err), m_json(json), m_index(index), m_progress(isatty(fileno(stderr)) != 0)
    {
        m_shown.start();
    }

    void print(const QString& text)
    {
        clearProgress();
        m_out << text << Qt::endl;
    }

    void header(const QString& houseName, int behaviours, const Request& r)
    {
        if (!m_json)
            print(QStringLiteral("%1: %2 behaviours, from %3 for %4 (seed %5)")
                      .arg(houseName, QString::number(behaviours), housetime::format(r.start),
                           housetime::formatDuration(r.span), QString::number(r.seed)));
    }

    void recorded(const HistoryEntry& e)
    {
        if (m_json) {
            print(line({{QStringLiteral("at"), housetime::format(e.at)},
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
        print(text);
    }

    /// Where the house's objects go (issue 15): picked up, on the tray, handed over, put down.
    void objectMoved(const SensorState& s, double value, double previous, Millis at)
    {
        const QString from = m_index.valueWord(s.id, previous), to = m_index.valueWord(s.id, value);
        if (m_json)
            print(line({{QStringLiteral("at"), housetime::format(at)},
                        {QStringLiteral("t"), double(at)},
                        {QStringLiteral("event"), QStringLiteral("object")},
                        {QStringLiteral("object"), s.name},
                        {QStringLiteral("from"), from},
                        {QStringLiteral("to"), to}}));
        else
            print(QStringLiteral("%1  %2 the %3: %4 -> %5")
                      .arg(housetime::format(at))
                      .arg(QStringLiteral("object"), -8)
                      .arg(s.name, from, to));
    }

    void scriptEvent(const ScriptEvent& e, const Status& s)
    {
        QString what = scriptActionName(e.action);
        if (e.sensorId)
            what += QLatin1Char(' ') + m_index.sensorName(e.sensorId);
        if (e.placeId > 0)
            what += QLatin1Char(' ') + m_index.locationName(e.placeId);
        if (e.action == ScriptEvent::Action::Set)
            what += QStringLiteral(" to ") + m_index.valueWord(e.sensorId, e.value);
        if (e.action == ScriptEvent::Action::Tray)
            what += e.value != 0 ? QStringLiteral(" full") : QStringLiteral(" empty");
        if (e.action == ScriptEvent::Action::PutDown && e.placeId < 0)
            what += QStringLiteral(" on the tray");
        if (m_json)
            print(line({{QStringLiteral("at"), housetime::format(e.at)},
                        {QStringLiteral("t"), double(e.at)},
                        {QStringLiteral("event"), QStringLiteral("script")},
                        {QStringLiteral("detail"), what},
                        {QStringLiteral("source"), e.source},
                        {QStringLiteral("error"), s ? QString() : s.error()}}));
        else
            print(QStringLiteral("%1  %2 %3")
                      .arg(housetime::format(e.at))
                      .arg(QStringLiteral("script"), -8)
                      .arg(what) +
                  (s ? QString() : QStringLiteral("  (could not: %1)").arg(s.error())));
    }

    /// A write that failed where nobody waited for it (util/faults.h): said on stderr, once.
    void fault(const QString& sentence)
    {
        clearProgress();
        m_err << QStringLiteral("problem: %1").arg(sentence) << Qt::endl;
    }

    void progress(Millis done, Millis span)
    {
        if (!m_progress || (m_shown.elapsed() < 200 && done != span))
            return;
        m_err << QStringLiteral("\rsimulated %1 of %2 (%3 %)\x1b[K")
                     .arg(housetime::formatDuration(done), housetime::formatDuration(span))
                     .arg(100.0 * double(done) / double(span), 0, 'f', 1)
              << Qt::flush;
        m_progressShown = true;
        m_shown.restart();
    }

    void clearProgress()
    {
        if (m_progressShown)
            m_err << "\r\x1b[K" << Qt::flush;
        m_progressShown = false;
    }

private:
    QTextStream& m_out;
    QTextStream& m_err;
    const bool m_json;
    const HouseIndex& m_index;
    const bool m_progress;
    bool m_progressShown = false;
    QElapsedTimer m_shown;
};

int run(QCommandLineParser& parser)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    const auto request = readRequest(parser);
    if (!request) {
        err << request.error() << Qt::endl;
        return 2;
    }
    const Request& r = *request;
    int exitCode = 1;
    auto opened = openHome(parser, r.start, exitCode);
    if (!opened) {
        err << opened.error() << Qt::endl;
        return exitCode;
    }
    Home& home = **opened;
    const HouseModel& house = home.house();
    Script script;
    if (parser.isSet(QStringLiteral("script"))) {
        auto loadedScript = script::load(parser.value(QStringLiteral("script")), house);
        if (!loadedScript) {
            err << loadedScript.error() << Qt::endl;
            return 1;
        }
        script = *loadedScript;
    }
    auto world = makeWorld(parser.value(QStringLiteral("world")), home.sensors(), house, home.clock());
    if (!world) {
        err << world.error() << Qt::endl;
        return 2;
    }
    // An experiment starts at --start, not where the database's house was left.
    HouseRuntimeOptions options = defaultRuntimeOptions();
    options.seed = r.seed;
    options.resume = false;
    options.jumping = r.jumping;
    HouseRuntime runtime(home.db(), home.sensors(), home.clock(), **world, options);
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
    Scheduler& scheduler = runtime.scheduler();
    Printer printer(out, err, r.json, runtime.houseIndex());
    printer.header(house.name, int(scheduler.behaviours().size()), r);
    const int faultListener = faults::addListener([&](const QString& s) { printer.fault(s); });
    QObject::connect(&scheduler, &Scheduler::recorded, [&](const HistoryEntry& e) { printer.recorded(e); });
    QObject::connect(&home.sensors(), &SensorStore::sensorChanged,
                     [&](int id, double value, double previous, Millis at) {
                         const SensorState* s = home.sensors().find(id);
                         if (s && s->type == QLatin1String("object"))
                             printer.objectMoved(*s, value, previous, at);
                     });
    runtime.setEvents(ScriptStream(script, r.start, r.start + r.span));
    runtime.onEvent([&](const ScriptEvent& e, const Status& s) { printer.scriptEvent(e, s); });
    int starts = 0, said = 0, failures = 0;
    QObject::connect(&scheduler, &Scheduler::recorded, [&](const HistoryEntry& e) {
        starts += e.event == HistoryEntry::Event::Started ? 1 : 0;
        said += e.event == HistoryEntry::Event::Action && e.detail.startsWith(QStringLiteral("say ")) ? 1 : 0;
        failures += e.event == HistoryEntry::Event::Failed ? 1 : 0;
    });
    // In hours of house time: their ends are on the 500 ms tick grid, so the run is the same run.
    const Millis end = r.start + r.span;
    for (Millis t = r.start; t < end;) {
        t = std::min(t + kHour, end);
        runtime.runUntil(t);
        printer.progress(t - r.start, r.span);
    }
    printer.clearProgress();
    faults::removeListener(faultListener);
    if (!r.json)
        printer.print(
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
