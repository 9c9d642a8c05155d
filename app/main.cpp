// teachshow: Teach Me - Show Me. Parses the command line and runs one command (commands.h).
#include "app/commands.h"

#include <QApplication>
#include <QCoreApplication>
#include <QGuiApplication>
#include <QLocale>
#include <QTextStream>
#include <cstdio>
#include <cstring>
#include <memory>

using namespace ts::app;

namespace {

void describeCommands(QCommandLineParser& parser)
{
    QString text = QStringLiteral("\nCommands (the window opens when none is given):\n");
    for (const Command& c : commands())
        text += QStringLiteral("  %1 %2\n").arg(c.name, -10).arg(c.summary);
    parser.setApplicationDescription(
        QStringLiteral("Teach Me - Show Me: teach a companion robot what to do in a sensorised home.") +
        text);
}

bool hasDisplay()
{
    return !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") ||
           !qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
}

/// Refuses the words on the command line that no command or option takes (returns 2), so that none is
/// ignored: `teachshow --db home.db sensors` would open the window, `teachshow evaluate DIR` would judge
/// the default data set. 0 when there are none.
int refuseStrayWords(const QCommandLineParser& parser, const Command& command, bool nameDefaulted)
{
    QStringList words = parser.positionalArguments();
    QTextStream err(stderr);
    if (nameDefaulted) { // the first word was an option, so no command was seen
        if (words.isEmpty())
            return 0;
        if (findCommand(words.first()))
            err << QStringLiteral("teachshow: the command comes first, then its options: teachshow %1 ...\n")
                       .arg(words.first());
        else
            err << QStringLiteral(
                       "teachshow: \"%1\" is neither a command nor an option. Try teachshow --help.\n")
                       .arg(words.first());
        return 2;
    }
    words.removeFirst(); // the command's own name
    const qsizetype allowed = command.argument.isEmpty() ? 0 : 1;
    if (words.size() <= allowed)
        return 0;
    const QString stray = words.at(allowed);
    if (allowed == 0)
        err << QStringLiteral("teachshow %1: it takes no \"%2\", only options (each starts with --). "
                              "Try teachshow %1 --help.\n")
                   .arg(command.name, stray);
    else
        err << QStringLiteral("teachshow %1: it takes one %2, and \"%3\" is one too many. Try teachshow %1 "
                              "--help.\n")
                   .arg(command.name, command.argument, stray);
    return 2;
}

} // namespace

int main(int argc, char** argv)
{
    // The command decides which application object it needs, so find it before creating one.
    const bool named = argc > 1 && argv[1][0] != '-';
    const QString name = named ? QString::fromLocal8Bit(argv[1]) : QStringLiteral("gui");
    const Command* command = findCommand(name);
    const bool wantsHelp =
        argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0 ||
                     std::strcmp(argv[1], "--version") == 0 || std::strcmp(argv[1], "-v") == 0);

    std::unique_ptr<QCoreApplication> app;
    const auto needs = (command && !wantsHelp) ? command->needs : Command::Needs::Core;
    if (needs != Command::Needs::Core && !hasDisplay()) {
        if (command && command->name == QLatin1String("gui")) {
            std::fputs(
                "teachshow: there is no screen to open the window on (no DISPLAY). Start it from a desktop,\n"
                "or use a command that needs none: teachshow --help lists them.\n",
                stderr);
            return 1;
        }
        qputenv("QT_QPA_PLATFORM", "offscreen"); // pictures need no screen
    }
    if (needs == Command::Needs::Widgets)
        app = std::make_unique<QApplication>(argc, argv);
    else if (needs == Command::Needs::Gui)
        app = std::make_unique<QGuiApplication>(argc, argv);
    else
        app = std::make_unique<QCoreApplication>(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("teachshow"));
    QCoreApplication::setOrganizationName(QStringLiteral("teachshow"));
    QCoreApplication::setApplicationVersion(QStringLiteral(TEACHSHOW_VERSION));
    // The command line speaks English whatever the system's language (its output is read by scripts);
    // the window installs the person's language (gui/i18n/language.h).
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedKingdom));

    QCommandLineParser parser;
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("command"), QStringLiteral("What to do (see below)."),
                                 QStringLiteral("[command]"));
    parser.addOption(dbOption());
    parser.addOption(houseOption());
    parser.addOption(readOnlyOption());
    parser.addOption(replaceHouseOption());
    if (command && command->addOptions)
        command->addOptions(parser);
    describeCommands(parser);
    parser.process(*app); // handles --help and --version, and refuses unknown options

    if (!command) {
        QTextStream(stderr)
            << QStringLiteral("teachshow: there is no command \"%1\". Try teachshow --help.\n").arg(name);
        return 2;
    }
    if (int code = refuseStrayWords(parser, *command, !named))
        return code;
    return command->run(parser);
}
