#include "commands.h"

namespace ts::app {

QCommandLineOption dbOption()
{
    return QCommandLineOption(QStringLiteral("db"),
                              QStringLiteral("The database file to use (default: teachshow.db in your data folder)."),
                              QStringLiteral("PATH"));
}

QCommandLineOption houseOption()
{
    return QCommandLineOption(QStringLiteral("house"),
                              QStringLiteral("A house file (JSON) to use instead of the built-in robot house."),
                              QStringLiteral("FILE"));
}

const QList<Command>& commands()
{
    static const QList<Command> all = {
        guiCommand(),
        screenshotsCommand(),
        sensorsCommand(),
        renderCommand(),
        simulateCommand(),
        evaluateCommand(),
        importUhCommand(),
        exportCommand(),
        importCommand(),
    };
    return all;
}

const Command* findCommand(const QString& name)
{
    for (const Command& c : commands())
        if (c.name == name)
            return &c;
    return nullptr;
}

} // namespace ts::app
