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

} // namespace

int main(int argc, char** argv)
{
    // The command decides which application object it needs, so find it before creating one.
    QString name = QStringLiteral("gui");
    if (argc > 1 && argv[1][0] != '-')
        name = QString::fromLocal8Bit(argv[1]);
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
    return command->run(parser);
}
