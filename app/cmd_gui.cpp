// `teachshow` (or `teachshow gui`): the window, on the built-in robot house unless --house says otherwise.
#include "appcontext.h"
#include "commands.h"
#include "mainwindow.h"

#include <QApplication>
#include <QMessageBox>

namespace ts::app {

namespace {

int run(QCommandLineParser& parser)
{
    auto ctx = AppContext::open(parser, std::make_unique<Clock>(Clock::simulated(
                                            housetime::fromDateTime(QDateTime::currentDateTime()), 1.0)));
    if (!ctx) {
        QMessageBox::critical(nullptr, QApplication::translate("teachshow", "Teach Me - Show Me"),
                              QApplication::translate("teachshow", "The program could not start:\n\n%1")
                                  .arg(ctx.error()));
        return 1;
    }
    gui::MainWindow window(*(*ctx)->store, *(*ctx)->clock, (*ctx)->house);
    window.show();
    return QApplication::exec();
}

} // namespace

Command guiCommand()
{
    Command c;
    c.name = QStringLiteral("gui");
    c.summary = QStringLiteral("Open the window (the default).");
    c.needs = Command::Needs::Widgets;
    c.run = run;
    return c;
}

} // namespace ts::app
