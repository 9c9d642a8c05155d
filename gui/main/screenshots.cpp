#include "gui/main/screenshots.h"

#include "core/behaviour/actionfactory.h"
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/houseindex.h"
#include "core/util/faults.h"
#include "gui/history/historypanel.h"
#include "gui/history/whydialog.h"
#include "gui/main/mainwindow.h"
#include "gui/main/windowhost.h"
#include "gui/models/historymodel.h"
#include "gui/session/session.h"
#include "gui/show/showme.h"
#include "gui/style/style.h"
#include "gui/teach/teachwizard.h"
#include "gui/teach/whatpage.h"
#include "gui/teach/whenpage.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QJsonObject>
#include <QLineEdit>
#include <QListView>
#include <QPixmap>
#include <QRadioButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableView>

namespace ts::gui {

namespace {

template <typename T> T* child(QWidget* root, const char* name)
{
    return root->findChild<T*>(QString::fromLatin1(name));
}

void settle()
{
    for (int i = 0; i < 5; ++i)
        QApplication::processEvents();
}

} // namespace

Result<QSize> parseScreenSize(const QString& text)
{
    const QStringList parts = text.trimmed().toLower().split(QLatin1Char('x'));
    bool okW = false, okH = false;
    const int w = parts.size() == 2 ? parts[0].toInt(&okW) : 0;
    const int h = parts.size() == 2 ? parts[1].toInt(&okH) : 0;
    if (!okW || !okH)
        return fail(
            QStringLiteral("--screen: \"%1\" is not a screen size; give width x height in pixels, such as "
                           "1366x768")
                .arg(text.left(40)));
    if (w < 640 || h < 480 || w > 7680 || h > 4320)
        return fail(
            QStringLiteral("--screen: %1x%2 is not a screen this program runs on; give 640x480 to 7680x4320")
                .arg(w)
                .arg(h));
    return QSize(w, h);
}

Result<QStringList> writeScreenshots(Session& session, Language& language, const QString& dir, QSize screen)
{
    if (!QDir().mkpath(dir))
        return fail(QStringLiteral("The folder %1 could not be made.").arg(dir));
    QStringList written;
    auto shoot = [&](QWidget* w, const QString& name) -> Status {
        settle();
        const QString path = QDir(dir).filePath(name);
        if (!w->grab().save(path))
            return fail(QStringLiteral("%1 could not be written.").arg(path));
        written << name;
        return {};
    };

    // The windows size themselves as on that screen, until the pictures are made.
    struct ScreenRoom
    {
        explicit ScreenRoom(QSize s) { style::setScreenRoom(s); }
        ~ScreenRoom() { style::setScreenRoom({}); }
    } screenRoom(screen);
    // The window as the program opens it, with every panel (Show Me's too).
    ShowMe showMe(session);
    WindowHost host(session, showMe, language, QStringLiteral("none"));
    host.show();
    MainWindow& window = *host.window();
    window.resize(screen);
    settle();
    // Something taught already, so the list is not empty: the doorbell behaviour.
    {
        TemplateSpec bell;
        bell.kind = TemplateSpec::Kind::Whenever;
        bell.name = QCoreApplication::translate("ts::gui::Screenshots", "Someone at the door");
        const HouseIndex& house = session.houseIndex();
        const int doorbell = session.sensors().idByName(QStringLiteral("Doorbell"));
        const int tv = session.sensors().idByName(QStringLiteral("TV"));
        auto trigger = ConditionFactory::instance().create(
            conditionjson::within(kMinute, conditionjson::sensor(doorbell, 1)), house,
            QStringLiteral("trigger"));
        auto tvOn =
            ConditionFactory::instance().create(conditionjson::sensor(tv, 1), house, QStringLiteral("also"));
        if (trigger && tvOn) {
            bell.trigger = *trigger;
            bell.also = {*tvOn};
            bell.actions = {makeSay(QStringLiteral("There's someone at the door"))};
            for (const Location& l : house.places())
                if (l.name == QLatin1String("Hall Entrance"))
                    bell.actions << makeMoveTo(l.id);
            faults::check(QStringLiteral("teaching the pictures' example behaviour"),
                          session.behaviours().create(bell));
        }
    }

    // Teach Me, as in the paper's Figs. 3 and 4.
    TeachWizard* wizard = window.openTeachMe();
    settle();
    QWidget* what = wizard->currentPage();
    auto* skills = child<QListView>(what, "skillList");
    skills->setCurrentIndex(skills->model()->index(1, 0)); // come to where you are
    child<QAbstractButton>(what, "learnStep")->click();
    skills->setCurrentIndex(skills->model()->index(2, 0)); // say something
    child<QLineEdit>(what, "wordsEdit")->setText(QStringLiteral("It's time for your medicine"));
    if (Status s = shoot(wizard, QStringLiteral("teach-1-what.png")); !s)
        return fail(s.error());
    wizard->whatPage()->learnIt();
    if (Status s = shoot(wizard, QStringLiteral("teach-2-what-learnt.png")); !s)
        return fail(s.error());

    wizard->next();
    QWidget* when = wizard->currentPage();
    auto* room = child<QComboBox>(when, "roomCombo");
    room->setCurrentIndex(
        std::max(0, room->findData(session.house().roomAt(QPointF(4.5, 1.5))))); // the living room
    if (Status s = shoot(wizard, QStringLiteral("teach-3-when.png")); !s)
        return fail(s.error());
    child<QAbstractButton>(when, "category3")->click();
    child<QLineEdit>(when, "timeEdit")->setText(QStringLiteral("25:61"));
    wizard->whenPage()->learnIt();
    if (Status s = shoot(wizard, QStringLiteral("teach-4-when-refused.png")); !s)
        return fail(s.error());
    child<QLineEdit>(when, "timeEdit")->setText(QStringLiteral("17:00"));
    child<QSpinBox>(when, "repeatMinutes")->setValue(1);
    wizard->whenPage()->learnIt();
    if (Status s = shoot(wizard, QStringLiteral("teach-5-when-diary.png")); !s)
        return fail(s.error());

    wizard->next();
    if (Status s = shoot(wizard, QStringLiteral("teach-6-review.png")); !s)
        return fail(s.error());
    child<QCheckBox>(wizard->currentPage(), "technicalSwitch")->setChecked(true);
    if (Status s = shoot(wizard, QStringLiteral("teach-7-review-technical.png")); !s)
        return fail(s.error());
    child<QCheckBox>(wizard->currentPage(), "technicalSwitch")->setChecked(false);
    wizard->next(); // no next page: stays
    wizard->button(QWizard::FinishButton)->click();
    settle();

    // The house at 17:00: the robot comes and says it.
    session.jumpToTimeOfDay(17 * kHour - 30 * kSecond);
    session.runFor(75 * kSecond);
    if (Status s = shoot(&window, QStringLiteral("main-window.png")); !s)
        return fail(s.error());
    window.panels()->setCurrentIndex(1);
    // The history with a moment chosen: the robot saying it, with its picture.
    HistoryPanel* history = window.historyPanel();
    for (int r = 0; r < history->model()->rowCount(); ++r)
        if (history->model()->entryAt(r).hasPicture &&
            history->model()->entryAt(r).event == HistoryEntry::Event::Action) {
            history->view()->setCurrentIndex(history->model()->index(r, 0));
            break;
        }
    if (Status s = shoot(&window, QStringLiteral("main-history.png")); !s)
        return fail(s.error());
    // "Why didn't it do it?": the doorbell behaviour at that moment (the TV was off, nobody rang).
    WhyDialog* why = history->openWhy();
    if (auto list = session.behaviours().userBehaviours(); list && !list->isEmpty())
        why->ask(list->first().id, session.clock().now() - 10 * kSecond);
    if (Status s = shoot(why, QStringLiteral("main-history-why.png")); !s)
        return fail(s.error());
    why->close();
    if (auto* technical = window.findChild<QAction*>(QStringLiteral("technicalAction")))
        technical->setChecked(true);
    if (window.technicalView()) {
        if (Status s = shoot(window.technicalView(), QStringLiteral("main-technical.png")); !s)
            return fail(s.error());
    }
    return written;
}

} // namespace ts::gui
