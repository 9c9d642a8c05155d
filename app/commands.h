#pragma once
// The sub-commands of `teachshow` (`teachshow sensors`, `teachshow simulate` ...). Each lives in its
// own cmd_<name>.cpp and is listed once in commands.cpp. With no sub-command the window opens.

#include <QCommandLineParser>
#include <QString>
#include <QStringList>
#include <functional>

namespace ts::app {

struct Command
{
    enum class Needs { Core, Gui, Widgets }; ///< which Qt application object it runs under
    QString name;
    QString summary;
    Needs needs = Needs::Core;
    /// What it takes after its name besides options, as its usage writes it ("FILE"); empty: nothing. More
    /// than that is refused before the command runs, so a word meant as an option is never ignored.
    QString argument;
    std::function<void(QCommandLineParser&)> addOptions; ///< may be empty
    std::function<int(QCommandLineParser&)> run;         ///< returns the exit code
};

const QList<Command>& commands();
const Command* findCommand(const QString& name);

// Options every command shares.
QCommandLineOption dbOption();
QCommandLineOption houseOption();
QCommandLineOption readOnlyOption();
QCommandLineOption replaceHouseOption();

// One entry per cmd_*.cpp.
Command sensorsCommand();
Command guiCommand();
Command screenshotsCommand();
Command renderCommand();
Command simulateCommand();
Command runCommand();
Command evaluateCommand();
Command importUhCommand();
Command exportCommand();
Command importCommand();

} // namespace ts::app
