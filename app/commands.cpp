#include "commands.h"

namespace ts::app {

const QList<Command>& commands()
{
    static const QList<Command> all = {
        guiCommand(),
        screenshotsCommand(),
        sensorsCommand(),
        renderCommand(),
        simulateCommand(),
        evaluateCommand(),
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
