// Issue 12, item 6: what is taught "Only when I tell you" stays in "What I was taught", where the
// wizard says it can be tried: it is listed there with a "Do it now" button, which makes the robot do it.

#include "gui/main/behaviourpanel.h"
#include "guifixture.h"
#include "teachdriver.h"

#include <QListWidget>
#include <QPushButton>
#include <QTest>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;

TEST(SkillsNowTest, OnlyWhenIToldYouIsListedAndDoneNow)
{
    GuiFixture f(at("2026-12-14 10:00"));
    TeachDriver d(f.window());
    gui::BehaviourPanel* panel = f.window().behaviourPanel();
    QListWidget* list = panel->findChild<QListWidget*>(QStringLiteral("skillsTaught"));
    ASSERT_NE(list, nullptr);
    EXPECT_EQ(list->count(), 0) << "the robot's own built-in skills are not what the person taught";

    d.openNew();
    d.say(QStringLiteral("Time for a little dance"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.category(gui::WhenPage::Asked);
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.type("nameEdit", QStringLiteral("Dance"));
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();

    ASSERT_EQ(list->count(), 1) << "“Only when I tell you” is not in “What I was taught”";
    EXPECT_TRUE(list->isVisible());
    EXPECT_TRUE(list->item(0)->text().startsWith(QStringLiteral("Dance")))
        << list->item(0)->text().toStdString();
    auto* doNow = panel->findChild<QPushButton*>(QStringLiteral("doSkillNow"));
    ASSERT_NE(doNow, nullptr);
    EXPECT_FALSE(doNow->isEnabled()) << "nothing chosen yet";
    list->setCurrentRow(0);
    ASSERT_TRUE(doNow->isEnabled());
    QTest::mouseClick(doNow, Qt::LeftButton);
    ASSERT_TRUE(f.session().runUntil(
        [&] { return f.timesSaid(QStringLiteral("Time for a little dance")) == 1; }, kMinute))
        << "“Do it now” did not make the robot do it";
}
