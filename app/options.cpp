// The options every command shares (commands.h). Kept apart from the list of commands so that
// AppContext, which reads them, builds as a library of its own that tests link.
#include "app/commands.h"

namespace ts::app {

QCommandLineOption dbOption()
{
    return QCommandLineOption(
        QStringLiteral("db"),
        QStringLiteral("The database file to use (default: teachshow.db in your data folder)."),
        QStringLiteral("PATH"));
}

QCommandLineOption houseOption()
{
    return QCommandLineOption(
        QStringLiteral("house"),
        QStringLiteral("A house file (JSON) to use instead of the built-in robot house."),
        QStringLiteral("FILE"));
}

QCommandLineOption readOnlyOption()
{
    return QCommandLineOption(
        QStringLiteral("read-only"),
        QStringLiteral("Open the database read-only: nothing is saved and the house does not "
                       "run (for a database another program is using)."));
}

QCommandLineOption replaceHouseOption()
{
    return QCommandLineOption(
        QStringLiteral("replace-house"),
        QStringLiteral("Replace the database's house with the one of --house (or the built-in "
                       "one). A backup copy of the database is written first; sensors the new "
                       "house lacks keep their history."));
}

} // namespace ts::app
