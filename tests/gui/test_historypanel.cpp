// "What I did": the history panel filters by day and by behaviour, hides the robot's helper steps
// unless asked, shows the picture of the moment, exports what it lists, and explains "why not".
#include "core/behaviour/actionfactory.h"
#include "gui/history/historypanel.h"
#include "gui/history/whydialog.h"
#include "gui/models/historymodel.h"
#include "guifixture.h"

#include <QAbstractItemModelTester>
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QPushButton>
#include <QSet>
#include <QTabWidget>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;

namespace {

TemplateSpec diary(const QString& name, Millis time, const QString& text)
{
    TemplateSpec s;
    s.kind = TemplateSpec::Kind::Diary;
    s.name = name;
    s.time = time;
    s.text = text;
    return s;
}

} // namespace

struct HistoryPanelTest : testing::Test
{
    HistoryPanelTest()
    {
        auto a = f.session().behaviours().create(
            diary(QStringLiteral("Medicine"), 12 * kHour, QStringLiteral("Pills")));
        auto b = f.session().behaviours().create(
            diary(QStringLiteral("Call Mary"), 14 * kHour, QStringLiteral("Call her")));
        EXPECT_TRUE(a.ok() && b.ok());
        medicine = a.ok() ? *a : 0;
        mary = b.ok() ? *b : 0;
        f.house.clock.jumpTo(at("2026-12-14 15:00")); // taught in the morning; the house does not run
        panel = f.window().historyPanel();
        f.window().panels()->setCurrentWidget(panel);
    }
    void record(const char* when, int ub, const QString& name, HistoryEntry::Event ev, const QString& detail,
                const QString& reason = {})
    {
        HistoryEntry e;
        e.at = at(when);
        e.userBehaviourId = ub;
        e.behaviourName = name;
        e.event = ev;
        e.detail = detail;
        e.reason = reason;
        ASSERT_TRUE(f.session().history().record(e).ok());
    }
    QStringList whats() const
    {
        QStringList out;
        for (int r = 0; r < panel->model()->rowCount(); ++r)
            out << panel->model()->whatText(r);
        return out;
    }

    GuiFixture f{at("2026-12-14 08:00")};
    int medicine = 0, mary = 0;
    gui::HistoryPanel* panel = nullptr;
};

TEST_F(HistoryPanelTest, FiltersByDayAndBehaviour)
{
    QAbstractItemModelTester tester(panel->model(), QAbstractItemModelTester::FailureReportingMode::Fatal);
    using E = HistoryEntry::Event;
    record("2026-12-13 12:00:00", medicine, QStringLiteral("Medicine"), E::Action,
           QStringLiteral("say “Pills”"));
    record("2026-12-14 12:00:00", medicine, QStringLiteral("Medicine"), E::Started, {},
           QStringLiteral("it is after 12:00; “Medicine: Cond-Reminder” is Yes"));
    record("2026-12-14 12:00:01", medicine, QStringLiteral("Medicine"), E::Action,
           QStringLiteral("say “Pills”"));
    record("2026-12-14 12:00:02", medicine, QStringLiteral("Medicine"), E::Action,
           QStringLiteral("remember that “Medicine: Cond-Reminder” is No"));
    record("2026-12-14 14:00:00", mary, QStringLiteral("Call Mary"), E::Action,
           QStringLiteral("say “Call her”"));
    record("2026-12-15 00:00:10", medicine, QStringLiteral("Medicine-reset"), E::Started, {},
           QStringLiteral("it is before 12:00"));

    // Today (house time) by default; the helper steps are left out.
    auto* date = f.window().findChild<QDateEdit*>(QStringLiteral("historyDay"));
    ASSERT_NE(date, nullptr);
    EXPECT_EQ(date->date(), QDate(2026, 12, 14));
    EXPECT_EQ(whats(), QStringList({QStringLiteral("say “Call her”"), QStringLiteral("say “Pills”"),
                                    QStringLiteral("Started “Medicine”")}));
    // The reason says what the person taught, not the template's memory sensor.
    const int started = int(whats().indexOf(QStringLiteral("Started “Medicine”")));
    EXPECT_EQ(panel->model()->whyText(started), QStringLiteral("because it is after 12:00"));
    EXPECT_FALSE(panel->model()->fullReason(started).contains(QStringLiteral("Cond-Reminder")));

    // One behaviour only.
    auto* which = f.window().findChild<QComboBox*>(QStringLiteral("historyBehaviour"));
    ASSERT_NE(which, nullptr);
    EXPECT_EQ(which->itemText(0), QStringLiteral("All behaviours"));
    which->setCurrentIndex(which->findText(QStringLiteral("Call Mary")));
    EXPECT_EQ(whats(), QStringList({QStringLiteral("say “Call her”")}));

    // The day before, with the same filter, then all behaviours.
    QTest::mouseClick(f.window().findChild<QPushButton*>(QStringLiteral("dayBefore")), Qt::LeftButton);
    EXPECT_EQ(date->date(), QDate(2026, 12, 13));
    EXPECT_EQ(panel->model()->rowCount(), 0);
    which->setCurrentIndex(0);
    EXPECT_EQ(whats(), QStringList({QStringLiteral("say “Pills”")}));

    // The next day holds only a helper step: shown when asked for.
    QTest::mouseClick(f.window().findChild<QPushButton*>(QStringLiteral("dayAfter")), Qt::LeftButton);
    QTest::mouseClick(f.window().findChild<QPushButton*>(QStringLiteral("dayAfter")), Qt::LeftButton);
    EXPECT_EQ(date->date(), QDate(2026, 12, 15));
    EXPECT_EQ(panel->model()->rowCount(), 0);
    f.window().findChild<QCheckBox*>(QStringLiteral("historyHelpers"))->setChecked(true);
    EXPECT_EQ(whats(), QStringList({QStringLiteral("Started “Medicine-reset”")}));
    QTest::mouseClick(f.window().findChild<QPushButton*>(QStringLiteral("dayToday")), Qt::LeftButton);
    EXPECT_EQ(date->date(), QDate(2026, 12, 14));
    EXPECT_EQ(panel->model()->rowCount(), 4); // with the note to itself
}

TEST_F(HistoryPanelTest, ExportWritesTheListedRows)
{
    using E = HistoryEntry::Event;
    record("2026-12-14 12:00:00", medicine, QStringLiteral("Medicine"), E::Started, {},
           QStringLiteral("it is after 12:00; “Medicine: Cond-Reminder” is Yes"));
    record("2026-12-14 12:00:01", medicine, QStringLiteral("Medicine"), E::Action,
           QStringLiteral("say “Pills, two”"));
    record("2026-12-14 14:00:00", mary, QStringLiteral("Call Mary"), E::Action,
           QStringLiteral("say “Call her”"));
    auto* which = f.window().findChild<QComboBox*>(QStringLiteral("historyBehaviour"));
    which->setCurrentIndex(which->findText(QStringLiteral("Medicine")));

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("history.csv"));
    Status s = panel->exportTo(path);
    ASSERT_TRUE(s.ok()) << s.error().toStdString();
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    EXPECT_EQ(QString::fromUtf8(file.readAll()),
              QStringLiteral(
                  "date,time,behaviour,event,what,why\r\n"
                  "2026-12-14,12:00:00,Medicine,started,Started “Medicine”,because it is after 12:00\r\n"
                  "2026-12-14,12:00:01,Medicine,step,\"say “Pills, two”\",because it is after 12:00\r\n"));

    Status missing = panel->exportTo(dir.filePath(QStringLiteral("no/such/folder/history.csv")));
    EXPECT_FALSE(missing.ok());
    EXPECT_FALSE(missing.error().isEmpty());
}

TEST_F(HistoryPanelTest, TheMomentShowsItsPictureOrSaysThereIsNone)
{
    record("2026-12-14 12:00:01", medicine, QStringLiteral("Medicine"), HistoryEntry::Event::Action,
           QStringLiteral("say “Pills”"));
    record("2026-12-14 12:05:00", medicine, QStringLiteral("Medicine"), HistoryEntry::Event::Completed, {});
    ASSERT_EQ(panel->model()->rowCount(), 2);
    ASSERT_TRUE(panel->model()->entryAt(1).hasPicture); // the session draws the Box2D house
    panel->view()->setCurrentIndex(panel->model()->index(1, 0));
    EXPECT_FALSE(panel->pictureLabel()->pixmap().isNull());
    EXPECT_TRUE(panel->reasonLabel()->text().contains(QStringLiteral("which you taught me")));
    panel->view()->setCurrentIndex(panel->model()->index(0, 0));
    EXPECT_TRUE(panel->pictureLabel()->pixmap().isNull());
    EXPECT_EQ(panel->pictureLabel()->text(), QStringLiteral("No picture was taken for this moment."));
}

TEST_F(HistoryPanelTest, WhyDidntItDoItListsTheConditionsThen)
{
    // Medicine at 12:00; at 11:00 it was not yet time.
    gui::WhyDialog* why = panel->openWhy();
    ASSERT_NE(why, nullptr);
    why->ask(medicine, at("2026-12-14 11:00"));
    ASSERT_GT(why->checks()->count(), 0);
    EXPECT_FALSE(why->checks()->item(0)->data(Qt::UserRole).toBool());
    EXPECT_TRUE(why->checks()->item(0)->text().contains(QStringLiteral("it is after 12:00")));
    EXPECT_EQ(why->verdict()->text(),
              QStringLiteral("At 11:00 it did not run because: it was not after 12:00."));
    why->ask(medicine, at("2026-12-14 12:30"));
    EXPECT_TRUE(why->checks()->item(0)->data(Qt::UserRole).toBool());
    why->ask(medicine, at("2026-12-14 18:00"));
    EXPECT_TRUE(why->verdict()->text().contains(QStringLiteral("has not come yet")));
    why->close();
}

TEST_F(HistoryPanelTest, EveryControlHasItsOwnKey)
{
    // The panel's Alt keys differ from each other and from the window's menus, tabs and big button.
    QStringList texts;
    for (QAction* a : f.window().menuBar()->actions())
        texts << a->text();
    for (int i = 0; i < f.window().panels()->count(); ++i)
        texts << f.window().panels()->tabText(i);
    texts << f.window().findChild<QPushButton*>(QStringLiteral("teachMe"))->text();
    for (QAbstractButton* b : panel->findChildren<QAbstractButton*>())
        texts << b->text();
    for (QLabel* l : panel->findChildren<QLabel*>())
        if (l->buddy()) {
            texts << l->text();
            EXPECT_TRUE(l->text().contains(QLatin1Char('&'))) << l->text().toStdString();
        }
    QSet<QChar> keys;
    for (const QString& t : texts) {
        const qsizetype amp = t.indexOf(QLatin1Char('&'));
        if (amp < 0 || amp + 1 >= t.size())
            continue;
        const QChar key = t.at(amp + 1).toLower();
        EXPECT_FALSE(keys.contains(key))
            << "Alt+" << QString(key).toStdString() << " twice, at " << t.toStdString();
        keys.insert(key);
    }
    EXPECT_GE(keys.size(), 8);
}
