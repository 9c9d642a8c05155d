// `teachshow render --out house.png [--at TIME] [--script FILE] [--width W] [--seed N]`: runs the
// simulation headless (optionally a scenario script up to TIME) and writes a picture of the house.
// Without --db it works in a database in memory, so a picture never changes the saved house.
#include "app/commands.h"
#include "core/clock/clock.h"
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "core/scenario/script.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"
#include "sim/houserenderer.h"
#include "sim/simrunner.h"
#include "sim/simworld.h"

#include <QTextStream>

namespace ts::app {

namespace {

const char* kDefaultDay = "2026-12-14"; // a Monday

int run(QCommandLineParser& parser)
{
    QTextStream err(stderr);
    QTextStream out(stdout);
    const QString outPath = parser.value(QStringLiteral("out"));
    if (outPath.isEmpty()) {
        err << "teachshow render: say where the picture goes, e.g. --out house.png\n";
        return 2;
    }
    QString atText =
        parser.isSet(QStringLiteral("at")) ? parser.value(QStringLiteral("at")) : QStringLiteral("08:00");
    if (!atText.contains(QLatin1Char('-')))
        atText = QStringLiteral("%1 %2").arg(QLatin1String(kDefaultDay), atText);
    const auto at = housetime::parse(atText);
    if (!at) {
        err << QStringLiteral(
                   "teachshow render: \"%1\" is not a time (use e.g. 08:30 or \"2026-12-14 08:30\").\n")
                   .arg(parser.value(QStringLiteral("at")));
        return 2;
    }
    bool widthOk = true;
    const int width =
        parser.isSet(QStringLiteral("width")) ? parser.value(QStringLiteral("width")).toInt(&widthOk) : 1200;
    if (!widthOk || width < 200 || width > 8000) {
        err << "teachshow render: --width should be a number of pixels between 200 and 8000.\n";
        return 2;
    }
    const quint64 seed =
        parser.isSet(QStringLiteral("seed")) ? parser.value(QStringLiteral("seed")).toULongLong() : 1;

    const QString housePath =
        parser.isSet(houseOption()) ? parser.value(houseOption()) : housefile::builtInPath();
    auto house = housefile::load(housePath);
    if (!house) {
        err << house.error() << '\n';
        return 1;
    }
    std::optional<Script> script;
    if (parser.isSet(QStringLiteral("script"))) {
        auto s = script::load(parser.value(QStringLiteral("script")), *house);
        if (!s) {
            err << s.error() << '\n';
            return 1;
        }
        script = std::move(s).value();
    }
    auto db =
        Database::open(parser.isSet(dbOption()) ? parser.value(dbOption()) : QStringLiteral(":memory:"));
    if (!db) {
        err << db.error() << '\n';
        return 1;
    }
    // With a script the day is played from its midnight; without one the house is drawn as it starts.
    const Millis start = script ? housetime::startOfDay(*at) : *at;
    Clock clock = Clock::stepped(start);
    auto storeOpened = SensorStore::open(**db, clock);
    if (!storeOpened) {
        err << storeOpened.error() << '\n';
        return 1;
    }
    SensorStore& store = **storeOpened;
    if (Status s = houseinstaller::install(**db, store, *house); !s) {
        err << s.error() << '\n';
        return 1;
    }
    sim::SimOptions options;
    options.seed = seed;
    sim::SimWorld world(*house, store, clock, options);
    sim::SimRunner runner(world, clock, script ? script->expand(start, *at + 1) : QList<ScriptEvent>{});
    runner.runUntil(*at);
    for (const QString& problem : runner.problems())
        err << problem << '\n';

    const QImage image = sim::HouseRenderer().render(world, width);
    if (!image.save(outPath)) {
        err << QStringLiteral(
                   "teachshow render: could not write %1 (is the folder there, and is the name a .png or "
                   ".jpg?).\n")
                   .arg(outPath);
        return 1;
    }
    out << QStringLiteral("Wrote %1 (%2 x %3 pixels): %4 at %5.\n")
               .arg(outPath, QString::number(image.width()), QString::number(image.height()), house->name,
                    housetime::format(clock.now()));
    return 0;
}

} // namespace

Command renderCommand()
{
    Command c;
    c.name = QStringLiteral("render");
    c.summary = QStringLiteral("Draw the simulated house into a picture, without a display.");
    c.needs = Command::Needs::Gui;
    c.addOptions = [](QCommandLineParser& p) {
        p.addOption(QCommandLineOption(QStringLiteral("out"), QStringLiteral("The picture to write (.png)."),
                                       QStringLiteral("FILE")));
        p.addOption(QCommandLineOption(QStringLiteral("at"),
                                       QStringLiteral("The house time to show: 08:30 or \"2026-12-14 08:30\" "
                                                      "(default 08:00 on Monday 14 December 2026)."),
                                       QStringLiteral("TIME")));
        p.addOption(QCommandLineOption(
            QStringLiteral("script"),
            QStringLiteral("A scenario script to play from that day's midnight up to --at."),
            QStringLiteral("FILE")));
        p.addOption(QCommandLineOption(
            QStringLiteral("width"), QStringLiteral("Width in pixels (default 1200)."), QStringLiteral("W")));
        p.addOption(QCommandLineOption(QStringLiteral("seed"),
                                       QStringLiteral("Seed of the simulation (default 1)."),
                                       QStringLiteral("N")));
    };
    c.run = run;
    return c;
}

} // namespace ts::app
