// `teachshow` (or `teachshow gui`): the window, on the built-in robot house unless --house says otherwise.
#include "appcontext.h"
#include "commands.h"
#include "i18n/language.h"
#include "main/mainwindow.h"
#include "main/windowhost.h"
#include "session/session.h"
#include "show/showme.h"
#include "style/style.h"

#include <QApplication>
#include <QMessageBox>

namespace ts::app {

namespace {

int run(QCommandLineParser& parser)
{
    auto* app = qobject_cast<QApplication*>(QCoreApplication::instance());
    gui::style::apply(*app);
    gui::Language language;
    const QString wanted = parser.isSet(QStringLiteral("language")) ? parser.value(QStringLiteral("language"))
                                                                    : gui::Language::startChoice();
    if (Status s = language.set(wanted); !s)
        qWarning("%s", qPrintable(s.error()));
    // The session moves the house's clock in fixed steps (a stepped clock), starting now.
    auto ctx = AppContext::open(parser, std::make_unique<Clock>(Clock::stepped(
                                            housetime::fromDateTime(QDateTime::currentDateTime()))));
    auto refuse = [](const QString& why) {
        QMessageBox::critical(nullptr, QApplication::translate("teachshow", "Teach Me - Show Me"),
                              QApplication::translate("teachshow", "The program could not start:\n\n%1").arg(why));
        return 1;
    };
    if (!ctx)
        return refuse(ctx.error());
    AppContext& c = **ctx;
    gui::Session session(*c.db, *c.store, *c.clock, c.house);
    if (Status s = session.open(); !s)
        return refuse(s.error());
    gui::ShowMe showMe(session); // before the window: its panel uses it
    gui::WindowHost host(session, showMe, language);
    host.show();
    session.start();
    return QApplication::exec();
}

} // namespace

Command guiCommand()
{
    Command c;
    c.name = QStringLiteral("gui");
    c.summary = QStringLiteral("Open the window (the default).");
    c.needs = Command::Needs::Widgets;
    c.addOptions = [](QCommandLineParser& p) {
        p.addOption({QStringLiteral("language"),
                     QStringLiteral("en, fr, nl, de, es, it or nb (default: as chosen in the window, else the system's)."),
                     QStringLiteral("code")});
    };
    c.run = run;
    return c;
}

} // namespace ts::app
