// `teachshow export --out FILE`: this home's behaviours as a behaviours file (docs/behaviour-format.md),
// to take them to another home.
#include "app/appcontext.h"
#include "app/commands.h"
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/houseindex.h"

#include <QSaveFile>
#include <QTextStream>

namespace ts::app {

namespace {

int run(QCommandLineParser& parser)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (!parser.isSet(QStringLiteral("out"))) {
        err << "export: say where to write the behaviours: teachshow export --out FILE" << Qt::endl;
        return 2;
    }
    auto ctx = AppContext::open(parser);
    if (!ctx) {
        err << ctx.error() << Qt::endl;
        return 1;
    }
    AppContext& c = **ctx;
    auto indexOpened = HouseIndex::open(*c.db, *c.store);
    if (!indexOpened) {
        err << indexOpened.error() << Qt::endl;
        return 1;
    }
    HouseIndex& index = **indexOpened;
    BehaviourService service(*c.db, *c.store, index);
    auto json = service.exportJson();
    if (!json) {
        err << json.error() << Qt::endl;
        return 1;
    }
    // Written whole or not at all: a half-written file is never left behind.
    QSaveFile f(parser.value(QStringLiteral("out")));
    if (!f.open(QIODevice::WriteOnly) || f.write(*json) != json->size() || !f.commit()) {
        err << QStringLiteral("The behaviours could not be written to %1: %2")
                   .arg(f.fileName(), f.errorString())
            << Qt::endl;
        return 1;
    }
    out << QStringLiteral("Wrote the behaviours of %1 to %2.\n").arg(c.house.name, f.fileName());
    return 0;
}

} // namespace

Command exportCommand()
{
    Command c;
    c.name = QStringLiteral("export");
    c.summary =
        QStringLiteral("Write this home's behaviours to a file (--out FILE) to take to another home.");
    c.needs = Command::Needs::Core;
    c.addOptions = [](QCommandLineParser& p) {
        p.addOption(QCommandLineOption(QStringLiteral("out"), QStringLiteral("The behaviours file to write."),
                                       QStringLiteral("FILE")));
    };
    c.run = run;
    return c;
}

} // namespace ts::app
