// `teachshow import FILE`: behaviours from another home (a file `teachshow export` wrote). First it
// checks that this home has every sensor, place, room and skill they use, and lists what is missing;
// then it imports all of them or none.
#include "app/appcontext.h"
#include "app/commands.h"
#include "core/behaviour/behaviourcheck.h"
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/houseindex.h"
#include "core/util/jsonfile.h"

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
        err << "import: give the behaviours file to read: teachshow import FILE [--db PATH]" << Qt::endl;
        return 2;
    }
    const QString path = args.at(1);
    auto bytes = jsonfile::read(path, QStringLiteral("behaviours"), 16);
    if (!bytes) {
        err << bytes.error() << Qt::endl;
        return 1;
    }
    const QString name = QFileInfo(path).fileName();
    auto root = jsonfile::parseObject(
        *bytes, name, QStringLiteral("a behaviours file is a JSON object, not a list or a value"));
    if (!root) {
        err << root.error() << Qt::endl;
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
    QStringList skills;
    if (auto here = service.skills())
        for (const Behaviour& b : *here)
            skills << b.name;
    if (const QStringList missing = missingInHome(*root, index, skills); !missing.isEmpty()) {
        err << QStringLiteral("Nothing was imported: %1 lacks what these behaviours use:\n")
                   .arg(c.house.name);
        for (const QString& m : missing)
            err << QStringLiteral("- %1\n").arg(m);
        err.flush();
        return 1;
    }
    auto n = service.importJson(*bytes, name);
    if (!n) {
        err << QStringLiteral("Nothing was imported: %1").arg(n.error()) << Qt::endl;
        return 1;
    }
    out << QStringLiteral("Imported %1 behaviours and skills from %2.\n").arg(*n).arg(name);
    return 0;
}

} // namespace

Command importCommand()
{
    Command c;
    c.name = QStringLiteral("import");
    c.summary = QStringLiteral("Import behaviours from a file another home exported (FILE).");
    c.needs = Command::Needs::Core;
    c.argument = QStringLiteral("FILE");
    c.run = run;
    return c;
}

} // namespace ts::app
