// `teachshow screenshots --out DIR [--screen WxH]`: pictures of the main window and every Teach Me page, made
// headlessly on a fresh in-memory house (the person's own database is not touched).
#include "app/commands.h"
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"
#include "gui/i18n/language.h"
#include "gui/main/screenshots.h"
#include "gui/session/session.h"
#include "gui/style/style.h"

#include <QApplication>
#include <QTextStream>

namespace ts::app {

namespace {

QCommandLineOption outOption()
{
    return QCommandLineOption(QStringLiteral("out"), QStringLiteral("The folder for the pictures."),
                              QStringLiteral("DIR"), QStringLiteral("docs/screenshots"));
}

int run(QCommandLineParser& parser)
{
    QTextStream err(stderr);
    auto* app = qobject_cast<QApplication*>(QCoreApplication::instance());
    gui::style::apply(*app);
    gui::Language language;
    if (parser.isSet(QStringLiteral("language"))) {
        if (Status s = language.set(parser.value(QStringLiteral("language"))); !s) {
            err << s.error() << '\n';
            return 1;
        }
    }
    auto house =
        housefile::load(parser.isSet(houseOption()) ? parser.value(houseOption()) : housefile::builtInPath());
    if (!house) {
        err << house.error() << '\n';
        return 1;
    }
    auto db = Database::open(QStringLiteral(":memory:"));
    if (!db) {
        err << db.error() << '\n';
        return 1;
    }
    Clock clock = Clock::stepped(housetime::fromDateTime(QDate(2026, 12, 14), QTime(16, 40)));
    auto storeOpened = SensorStore::open(**db, clock);
    if (!storeOpened) {
        err << storeOpened.error() << '\n';
        return 1;
    }
    SensorStore& store = **storeOpened;
    if (Status s = houseinstaller::install(**db, store, *house); !s) {
        err << s.error() << '\n';
        return 1;
    }
    gui::Session session(**db, store, clock, *house);
    if (Status s = session.open(); !s) {
        err << s.error() << '\n';
        return 1;
    }
    QSize screen(1366, 768);
    if (parser.isSet(QStringLiteral("screen"))) {
        auto size = gui::parseScreenSize(parser.value(QStringLiteral("screen")));
        if (!size) {
            err << size.error() << '\n';
            return 1;
        }
        screen = *size;
    }
    auto written = gui::writeScreenshots(session, language, parser.value(outOption()), screen);
    if (!written) {
        err << written.error() << '\n';
        return 1;
    }
    QTextStream out(stdout);
    for (const QString& name : *written)
        out << parser.value(outOption()) << '/' << name << '\n';
    return 0;
}

} // namespace

Command screenshotsCommand()
{
    Command c;
    c.name = QStringLiteral("screenshots");
    c.summary = QStringLiteral("Write pictures of the window and of Teach Me (for the documentation).");
    c.needs = Command::Needs::Widgets;
    c.addOptions = [](QCommandLineParser& p) {
        p.addOption(outOption());
        p.addOption({QStringLiteral("language"), QStringLiteral("en, fr, nl, de, es, it or nb (default en)."),
                     QStringLiteral("code")});
        p.addOption(
            {QStringLiteral("screen"),
             QStringLiteral("The screen to picture, width x height in pixels (default 1366x768, the smallest "
                            "screen the window is made for)."),
             QStringLiteral("WxH")});
    };
    c.run = run;
    return c;
}

} // namespace ts::app
