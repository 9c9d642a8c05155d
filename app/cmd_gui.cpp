// `teachshow` (or `teachshow gui`): the window, on the built-in robot house unless --house says otherwise.
#include "app/appcontext.h"
#include "app/commands.h"
#include "app/stopsignals.h"
#include "app/windowhome.h"
#include "gui/i18n/language.h"
#include "gui/main/mainwindow.h"
#include "gui/main/windowhost.h"
#include "gui/session/session.h"
#include "gui/show/showme.h"
#include "gui/style/style.h"

#include <QApplication>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>

namespace ts::app {

namespace {

/// The two questions the window asks before it opens; true when the person chose a way on.
bool askAboutDatabase(const AppContext::Problem& problem, AppContext::Options& options)
{
    QMessageBox box;
    box.setWindowTitle(QApplication::translate("teachshow", "Teach Me - Show Me"));
    box.setIcon(QMessageBox::Question);
    QPushButton* on = nullptr;
    if (problem.kind == AppContext::Problem::Kind::Locked) {
        const DatabaseLock::Holder& h = problem.holder;
        // Which program, where known: a lock being written at that moment does not say yet.
        if (h.pid > 0 && !h.host.isEmpty())
            box.setText(QApplication::translate("teachshow", "This database is in use by another program: %1 "
                                                             "(process %2) on %3, since %4.")
                            .arg(h.program, QString::number(h.pid), h.host,
                                 QLocale().toString(h.since, QLocale::ShortFormat)));
        else
            box.setText(QApplication::translate("teachshow", "This database is in use by another program."));
        box.setInformativeText(QApplication::translate(
            "teachshow", "You can look at it read-only: nothing is saved and the house does not run."));
        on = box.addButton(QApplication::translate("teachshow", "&Open read-only"), QMessageBox::AcceptRole);
    } else {
        box.setText(QApplication::translate("teachshow",
                                            "This database belongs to the house \"%1\"; replace it with "
                                            "\"%2\"?")
                        .arg(problem.storedHouse, problem.wantedHouse));
        box.setInformativeText(QApplication::translate(
            "teachshow",
            "A backup copy of the database is written first. Sensors the new house lacks keep their "
            "history but are no longer shown."));
        on = box.addButton(QApplication::translate("teachshow", "&Replace the house"),
                           QMessageBox::DestructiveRole);
    }
    QPushButton* quit = box.addButton(QApplication::translate("teachshow", "&Quit"), QMessageBox::RejectRole);
    box.setDefaultButton(quit);
    box.setEscapeButton(quit);
    box.exec();
    if (box.clickedButton() != on)
        return false;
    if (problem.kind == AppContext::Problem::Kind::Locked)
        options.readOnly = true;
    else
        options.replaceHouse = true;
    return true;
}

int run(QCommandLineParser& parser)
{
    auto* app = qobject_cast<QApplication*>(QCoreApplication::instance());
    // A logout or shutdown (SIGTERM) or Ctrl+C closes the window as its own Quit does: the house time is
    // saved and the lock removed. Caught before the database is opened, so no signal finds it half-opened.
    catchStopSignals(false);
    quitOnStopSignal(*app);
    // The MQTT options are checked before the database is touched, so a wrong one changes nothing.
    auto mqttWanted = mqttChoice(parser);
    gui::style::apply(*app);
    gui::Language language;
    const QString wanted = parser.isSet(QStringLiteral("language")) ? parser.value(QStringLiteral("language"))
                                                                    : gui::Language::startChoice();
    if (Status s = language.set(wanted); !s)
        qWarning("%s", qPrintable(s.error()));
    // The session moves the house's clock in fixed steps (a stepped clock), starting now.
    auto clock = [] {
        return std::make_unique<Clock>(Clock::stepped(housetime::fromDateTime(QDateTime::currentDateTime())));
    };
    AppContext::Options options;
    AppContext::Problem problem;
    auto ctx = AppContext::open(parser, clock(), options, &problem);
    // A database in use, or one that belongs to another house: ask, then try once more.
    if (!ctx && (problem.kind == AppContext::Problem::Kind::Locked ||
                 problem.kind == AppContext::Problem::Kind::OtherHouse)) {
        if (!askAboutDatabase(problem, options))
            return 1;
        ctx = AppContext::open(parser, clock(), options, &problem);
    }
    auto refuse = [](const QString& why) {
        QMessageBox::critical(
            nullptr, QApplication::translate("teachshow", "Teach Me - Show Me"),
            QApplication::translate("teachshow", "The program could not start:\n\n%1").arg(why));
        return 1;
    };
    if (!mqttWanted)
        return refuse(mqttWanted.error());
    if (!ctx)
        return refuse(ctx.error());
    AppContext& c = **ctx;
    std::unique_ptr<WindowHome> realHome;
    gui::SessionOptions sessionOptions;
    if (*mqttWanted) {
        realHome = std::make_unique<WindowHome>(**mqttWanted);
        sessionOptions = realHome->sessionOptions(*c.store);
    }
    gui::Session session(*c.db, *c.store, *c.clock, c.house, sessionOptions);
    if (Status s = session.open(); !s)
        return refuse(s.error());
    if (realHome && !c.readOnly) {
        if (Status s = realHome->start(session); !s)
            return refuse(s.error());
    }
    gui::ShowMe showMe(session); // before the window: its panel uses it
    gui::WindowHost host(session, showMe, language);
    host.show();
    if (!c.readOnly) // read-only: the house stands still, so nothing is written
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
        p.addOption(
            {QStringLiteral("language"),
             QStringLiteral(
                 "en, fr, nl, de, es, it or nb (default: as chosen in the window, else the system's)."),
             QStringLiteral("code")});
        addMqttOptions(p); // the window on a real home (docs/mqtt.md)
    };
    c.run = run;
    return c;
}

} // namespace ts::app
