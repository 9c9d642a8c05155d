// Issue 12, item 3: a reminder the person can answer. The medicine reminder with "if I have not
// answered, say it again after 1 minute" is taught through the wizard; when the robot speaks it, the
// answers ("OK, I've done it" / "Not now") are in "The robot said" bar and on the robot's screen in the
// house. Answering within the minute stops the repeat, and "What I did" says so.

#include "gui/history/historypanel.h"
#include "gui/house/housewidget.h"
#include "gui/models/historymodel.h"
#include "guifixture.h"
#include "teachdriver.h"

#include <QPushButton>
#include <QTest>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;

namespace {

const QString kPills = QStringLiteral("Take your yellow pills");

void teachMedicine(TeachDriver& d)
{
    d.openNew();
    d.goTo(QStringLiteral("Dining Room Table"));
    d.say(kPills);
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.diaryAt(QStringLiteral("12pm"), {}, 1);
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
}

QPushButton* answerButton(gui::MainWindow& w, int n)
{
    auto* bar = w.findChild<QWidget*>(QStringLiteral("saidBar"));
    EXPECT_NE(bar, nullptr) << "no “The robot said” bar";
    return bar ? bar->findChild<QPushButton*>(QStringLiteral("answer%1").arg(n)) : nullptr;
}

/// The lines of "What I did" as "what | why".
QStringList historyLines(gui::MainWindow& w)
{
    gui::HistoryModel* m = w.historyPanel()->model();
    QStringList out;
    for (int r = 0; r < m->rowCount(); ++r)
        out << m->whatText(r) + QStringLiteral(" | ") + m->whyText(r);
    return out;
}

} // namespace

TEST(ReminderAnswerTest, AnsweringWithinTheMinuteStopsTheRepeat)
{
    GuiFixture f(at("2026-12-14 11:50"));
    TeachDriver d(f.window());
    teachMedicine(d);

    ASSERT_TRUE(f.session().runUntil([&] { return f.timesSaid(kPills) == 1; }, 15 * kMinute));
    f.session().runFor(5 * kSecond); // the words are on the screen
    QPushButton* done = answerButton(f.window(), 1);
    ASSERT_NE(done, nullptr) << "no answer buttons while the robot reminds";
    EXPECT_TRUE(done->isVisible());
    EXPECT_TRUE(done->text().contains(QStringLiteral("OK, I've done it"))) << done->text().toStdString();
    QPushButton* later = answerButton(f.window(), 2);
    ASSERT_NE(later, nullptr);
    EXPECT_TRUE(later->text().contains(QStringLiteral("Not now")));

    // Keyboard: the button takes the focus (Tab reaches it) and Space presses it.
    EXPECT_EQ(done->focusPolicy() & Qt::TabFocus, Qt::TabFocus);
    done->setFocus();
    QTest::keyClick(done, Qt::Key_Space);
    f.session().runFor(3 * kMinute);
    EXPECT_EQ(f.timesSaid(kPills), 1) << "answered within the minute, yet said again";
    EXPECT_FALSE(f.world().simRobot().question().has_value()) << "the question stays after the answer";

    const QStringList lines = historyLines(f.window());
    EXPECT_TRUE(lines.filter(QStringLiteral("Stopped repeating")).size() == 1)
        << lines.join('\n').toStdString();
    EXPECT_FALSE(lines.filter(QStringLiteral("you answered “OK, I've done it”")).isEmpty())
        << lines.join('\n').toStdString();
}

TEST(ReminderAnswerTest, NotNowOrNoAnswerRepeatsAfterTheMinute)
{
    GuiFixture f(at("2026-12-14 11:50"));
    TeachDriver d(f.window());
    teachMedicine(d);
    ASSERT_TRUE(f.session().runUntil([&] { return f.timesSaid(kPills) == 1; }, 15 * kMinute));
    const Millis first = f.saidAt(kPills);
    f.session().runFor(5 * kSecond);
    QPushButton* later = answerButton(f.window(), 2);
    ASSERT_NE(later, nullptr);
    QTest::mouseClick(later, Qt::LeftButton);
    f.session().runFor(3 * kMinute);
    ASSERT_EQ(f.timesSaid(kPills), 2) << "“Not now” must not stop the reminder";
    const Millis again = f.saidAt(kPills, first + 1);
    EXPECT_GE(again - first, kMinute);
    EXPECT_LT(again - first, 2 * kMinute);
    EXPECT_FALSE(historyLines(f.window()).filter(QStringLiteral("you answered “Not now”")).isEmpty());
}

TEST(ReminderAnswerTest, TheAnswerOnTheRobotsScreenInTheHouseIsAButton)
{
    GuiFixture f(at("2026-12-14 11:50"));
    TeachDriver d(f.window());
    teachMedicine(d);
    ASSERT_TRUE(f.session().runUntil([&] { return f.timesSaid(kPills) == 1; }, 15 * kMinute));
    f.session().runFor(5 * kSecond);
    ASSERT_TRUE(f.world().simRobot().question().has_value()) << "the reminder is not on the robot's screen";

    // Find the first answer drawn on the house, as a person's eye would, and click it.
    gui::HouseWidget* house = f.window().house();
    QPointF hit(-1, -1);
    for (int y = 0; y < house->height() && hit.x() < 0; y += 4)
        for (int x = 0; x < house->width() && hit.x() < 0; x += 4)
            if (sim::agents::answerAt(f.world(), house->view(), QPointF(x, y)) == 1)
                hit = QPointF(x, y);
    ASSERT_GE(hit.x(), 0) << "no answer drawn in the house";
    house->clickAt(hit);
    f.session().runFor(3 * kMinute);
    EXPECT_EQ(f.timesSaid(kPills), 1) << "answered on the robot's screen, yet said again";
}

TEST(ReminderAnswerTest, AnsweringWhileTheRobotStillSpeaksDoesNotBreakItOff)
{
    GuiFixture f(at("2026-12-14 11:50"));
    TeachDriver d(f.window());
    teachMedicine(d);
    ASSERT_TRUE(f.session().runUntil([&] { return f.timesSaid(kPills) == 1; }, 15 * kMinute));
    ASSERT_TRUE(f.world().simRobot().speaking()) << "the test needs the robot still speaking";
    QPushButton* done = answerButton(f.window(), 1);
    ASSERT_NE(done, nullptr) << "the answers are not there while the robot speaks";
    QTest::mouseClick(done, Qt::LeftButton);
    f.session().runFor(3 * kMinute);
    EXPECT_EQ(f.timesSaid(kPills), 1) << "the answer broke the reminder off, or did not stop the repeat";
}
