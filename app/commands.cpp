#include "app/commands.h"

namespace ts::app {

const QList<Command>& commands()
{
    static const QList<Command> all = {
        guiCommand(), screenshotsCommand(), sensorsCommand(),  renderCommand(), simulateCommand(),
        runCommand(), evaluateCommand(),    importUhCommand(), exportCommand(), importCommand(),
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
