// `teachshow import-uh FILE.sql`: the original UH robot house's behaviours (its MySQL dump, 2013) as
// behaviours of this home, with a table of what became of each one (docs/original-behaviours.md).
#include "app/appcontext.h"
#include "app/commands.h"
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/houseindex.h"
#include "core/import/uhdump.h"
#include "core/import/uhimporter.h"
#include "core/import/uhreport.h"

#include <QFile>
#include <QFileInfo>
#include <QTextStream>

namespace ts::app {

namespace {

int run(QCommandLineParser& parser)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    const QStringList args = parser.positionalArguments();
    if (args.size() != 2) {
        err << "import-uh: give the dump to read: teachshow import-uh FILE.sql [--db PATH] [--report FILE.md]"
            << Qt::endl;
        return 2;
    }
    auto dump = uh::loadDump(args.at(1));
    if (!dump) {
        err << dump.error() << Qt::endl;
        return 1;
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
    if (Status s = service.ensureBuiltInSkills(); !s) {
        err << s.error() << Qt::endl;
        return 1;
    }
    const uh::Mapping mapping = uh::mapDump(*dump, index, *c.store);
    auto saved = uh::save(mapping, *c.db, *c.store, index);
    if (!saved) {
        err << QStringLiteral("Nothing was imported: %1").arg(saved.error()) << Qt::endl;
        return 1;
    }
    out << uh::plainText(mapping);
    out << QStringLiteral("Saved %1 behaviours, %2 skills and %3 semantic sensors.\n")
               .arg(saved->behaviours)
               .arg(saved->skills)
               .arg(saved->sensors);
    if (parser.isSet(QStringLiteral("report"))) {
        QFile f(parser.value(QStringLiteral("report")));
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
            f.write(uh::markdown(mapping, *saved, QFileInfo(args.at(1)).fileName()).toUtf8()) < 0) {
            err << QStringLiteral(
                       "The behaviours were imported, but the report could not be written to %1: %2")
                       .arg(f.fileName(), f.errorString())
                << Qt::endl;
            return 1;
        }
        out << QStringLiteral("The table is in %1.\n").arg(f.fileName());
    }
    return 0;
}

} // namespace

Command importUhCommand()
{
    Command c;
    c.name = QStringLiteral("import-uh");
    c.summary =
        QStringLiteral("Import the original UH robot house's behaviours from its MySQL dump (FILE.sql).");
    c.needs = Command::Needs::Core;
    c.argument = QStringLiteral("FILE.sql");
    c.addOptions = [](QCommandLineParser& p) {
        p.addOption(
            QCommandLineOption(QStringLiteral("report"),
                               QStringLiteral("Also write the table of what became of each one (Markdown)."),
                               QStringLiteral("FILE")));
    };
    c.run = run;
    return c;
}

} // namespace ts::app
