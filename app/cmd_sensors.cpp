// `teachshow sensors`: the house's sensors with their current values, headless. It only reads: the
// database is opened read-only (no lock, no install); with no database yet it shows the house's
// sensors from an empty database in memory, and creates nothing.
#include "app/appcontext.h"
#include "app/commands.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

namespace ts::app {

namespace {

QString placeName(const AppContext& ctx, double id)
{
    if (id == 0)
        return QStringLiteral("(none)");
    const int i = static_cast<int>(id);
    if (const HouseRoom* r = ctx.house.room(i))
        return r->name;
    if (const HousePlace* p = ctx.house.place(i))
        return p->name;
    return QString::number(i);
}

int run(QCommandLineParser& parser)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    AppContext::Options options;
    options.readOnly = true;
    options.memoryIfMissing = true;
    auto ctx = AppContext::open(parser, nullptr, options);
    if (!ctx) {
        err << ctx.error() << Qt::endl;
        return 1;
    }
    const AppContext& c = **ctx;
    const bool json = parser.isSet(QStringLiteral("json"));
    if (c.inMemoryStandIn)
        err << QStringLiteral("There is no database yet; these are the sensors of the house \"%1\" as a new "
                              "database would start with them.")
                   .arg(c.house.name)
            << Qt::endl;
    if (!json)
        out << QStringLiteral("%1: %2 sensors\n").arg(c.house.name, QString::number(c.store->all().size()));
    if (!json)
        out << QStringLiteral("%1  %2  %3  %4  %5\n")
                   .arg(QStringLiteral("id"), 4)
                   .arg(QStringLiteral("name"), -30)
                   .arg(QStringLiteral("kind"), -9)
                   .arg(QStringLiteral("room"), -12)
                   .arg(QStringLiteral("value (since)"));
    for (const SensorState& s : c.store->all()) {
        const QString room = s.locationId ? placeName(c, s.locationId) : QStringLiteral("-");
        const QString value = s.kind == SensorKind::Location ? placeName(c, s.value) : s.valueWord();
        const QString since = housetime::format(s.changedAt);
        if (json) {
            const QJsonObject o{{QStringLiteral("id"), s.id},
                                {QStringLiteral("name"), s.name},
                                {QStringLiteral("kind"), sensorKindName(s.kind)},
                                {QStringLiteral("room"), room},
                                {QStringLiteral("value"), s.value},
                                {QStringLiteral("word"), value},
                                {QStringLiteral("since"), since}};
            out << QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact)) << '\n';
        } else {
            // One arg() call for all the text, so a name holding "%1" stays as it is.
            out << QStringLiteral("%1  %2  %3  %4  %5 (since %6)\n")
                       .arg(QStringLiteral("%1").arg(s.id, 4), s.name.left(30).leftJustified(30),
                            sensorKindName(s.kind).leftJustified(9), room.left(12).leftJustified(12), value,
                            since);
        }
    }
    return 0;
}

} // namespace

Command sensorsCommand()
{
    Command c;
    c.name = QStringLiteral("sensors");
    c.summary = QStringLiteral("Print the house's sensors with their current values.");
    c.needs = Command::Needs::Core;
    c.addOptions = [](QCommandLineParser& p) {
        p.addOption(QCommandLineOption(QStringLiteral("json"), QStringLiteral("One JSON object per line.")));
    };
    c.run = run;
    return c;
}

} // namespace ts::app
