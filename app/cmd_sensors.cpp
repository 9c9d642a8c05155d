// `teachshow sensors`: the house's sensors with their current values, headless.
#include "appcontext.h"
#include "commands.h"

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
    auto ctx = AppContext::open(parser);
    if (!ctx) {
        err << ctx.error() << Qt::endl;
        return 1;
    }
    const AppContext& c = **ctx;
    const bool json = parser.isSet(QStringLiteral("json"));
    out << (json ? "" : QStringLiteral("%1: %2 sensors\n").arg(c.house.name).arg(c.store->all().size()));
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
            out << QStringLiteral("{\"id\":%1,\"name\":\"%2\",\"kind\":\"%3\",\"room\":\"%4\",\"value\":%5,"
                                  "\"word\":\"%6\",\"since\":\"%7\"}\n")
                       .arg(s.id)
                       .arg(QString(s.name).replace(QLatin1Char('"'), QStringLiteral("\\\"")), sensorKindName(s.kind),
                            room)
                       .arg(s.value)
                       .arg(value, since);
        } else {
            out << QStringLiteral("%1  %2  %3  %4  %5 (since %6)\n")
                       .arg(s.id, 4)
                       .arg(s.name.left(30), -30)
                       .arg(sensorKindName(s.kind), -9)
                       .arg(room.left(12), -12)
                       .arg(value, since);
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
