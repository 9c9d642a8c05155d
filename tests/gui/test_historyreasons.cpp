// Issue 12, item 8: each line of "What I did" gives the deciding behaviour's own reason. The 12:01
// repeat of a reminder is not explained "because it is between 00:00 and 12:00" (the reset's
// condition); after a behaviour is changed its runs still have a reason; "I did nothing on this day"
// goes as soon as the list grows.

#include "gui/history/historypanel.h"
#include "gui/models/historymodel.h"
#include "guifixture.h"
#include "teachdriver.h"

#include <QLabel>
#include <QListView>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;

namespace {

/// The "why" of every "Started" line of "What I did", newest first.
QStringList startedWhy(gui::MainWindow& w)
{
    gui::HistoryModel* m = w.historyPanel()->model();
    QStringList out;
    for (int r = 0; r < m->rowCount(); ++r)
        if (m->entryAt(r).event == HistoryEntry::Event::Started)
            out << m->whatText(r) + QStringLiteral(" | ") + m->whyText(r);
    return out;
}

} // namespace

TEST(HistoryReasonsTest, TheRepeatOfAReminderHasItsOwnReason)
{
    GuiFixture f(at("2026-12-14 11:58"));
    TeachDriver d(f.window());
    d.openNew();
    d.say(QStringLiteral("Take your pills"));
    ASSERT_TRUE(d.next());
    d.diaryAt(QStringLiteral("12pm"), {}, 1);
    d.learnCondition();
    ASSERT_TRUE(d.next());
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    f.session().runFor(5 * kMinute); // said at 12:00, not answered, said again at 12:01

    ASSERT_EQ(f.timesSaid(QStringLiteral("Take your pills")), 2);
    const QStringList lines = startedWhy(f.window());
    ASSERT_GE(lines.size(), 2) << lines.join('\n').toStdString();
    for (const QString& l : lines) {
        EXPECT_FALSE(l.contains(QStringLiteral("between 00:00"))) << "a reset's reason: " << l.toStdString();
        EXPECT_FALSE(l.endsWith(QStringLiteral("| "))) << "a blank reason: " << l.toStdString();
    }
    EXPECT_FALSE(lines.filter(QStringLiteral("again | because you had not answered")).isEmpty())
        << lines.join('\n').toStdString();
    EXPECT_FALSE(lines.filter(QStringLiteral("because it is after 12:00")).isEmpty())
        << lines.join('\n').toStdString();
}

TEST(HistoryReasonsTest, AChangedBehavioursRunsHaveAReason)
{
    GuiFixture f(at("2026-12-14 10:00"));
    TeachDriver d(f.window());
    d.openNew();
    d.say(QStringLiteral("Someone is at the door"));
    ASSERT_TRUE(d.next());
    d.houseThing(QStringLiteral("Hall"), QStringLiteral("Doorbell"), QStringLiteral("Ringing"),
                 "timingHappens");
    d.learnCondition();
    ASSERT_TRUE(d.next());
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    const int id = f.session().behaviours().userBehaviours()->last().id;
    const int bell = sensorId(f.house.house, QStringLiteral("Doorbell"));
    f.apply(ScriptEvent::Action::Press, bell);
    f.session().runFor(kMinute);

    // Changed: other words, same condition.
    d.openEdit(id);
    auto* steps = d.find<QListView>("stepList");
    steps->setCurrentIndex(steps->model()->index(0, 0));
    d.type("wordsEdit", QStringLiteral("The door, please"));
    d.clickNamed("stepChange");
    ASSERT_TRUE(d.next());
    ASSERT_TRUE(d.next());
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    f.session().runFor(2 * kMinute);
    f.apply(ScriptEvent::Action::Press, bell);
    f.session().runFor(kMinute);
    ASSERT_EQ(f.timesSaid(QStringLiteral("The door, please")), 1);

    const QStringList lines = startedWhy(f.window());
    ASSERT_GE(lines.size(), 2) << lines.join('\n').toStdString();
    for (const QString& l : lines)
        EXPECT_FALSE(l.endsWith(QStringLiteral("| "))) << "a blank reason: " << l.toStdString();
}

TEST(HistoryReasonsTest, NothingOnThisDayGoesWhenTheListGrows)
{
    GuiFixture f(at("2026-12-14 11:58"));
    QLabel* reason = f.window().historyPanel()->reasonLabel();
    EXPECT_TRUE(reason->text().startsWith(QStringLiteral("I did nothing on this day")));
    TeachDriver d(f.window());
    d.openNew();
    d.say(QStringLiteral("Lunch is coming"));
    ASSERT_TRUE(d.next());
    d.diaryAt(QStringLiteral("12pm"));
    d.learnCondition();
    ASSERT_TRUE(d.next());
    ASSERT_TRUE(d.finish());
    f.session().runFor(3 * kMinute);
    ASSERT_GT(f.window().historyPanel()->model()->rowCount(), 0);
    EXPECT_FALSE(reason->text().startsWith(QStringLiteral("I did nothing on this day")))
        << "“I did nothing” beside a list of what I did";
}
