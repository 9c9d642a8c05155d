// The wizard's refusals, undo and redo, editing and forgetting.
#include "guifixture.h"
#include "teachdriver.h"
#include "teach/whenpage.h"
#include <QLineEdit>

#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;

struct WizardTest : testing::Test
{
};

TEST_F(WizardTest, Placeholder)
{
    GuiFixture f(at("2026-12-14 10:00"));
    TeachDriver d(f.window());
    d.openNew();
    EXPECT_FALSE(d.next());
    EXPECT_FALSE(d.problem().isEmpty());
}

TEST_F(WizardTest, DebugDiary)
{
    GuiFixture f(at("2026-12-14 10:00"));
    TeachDriver d(f.window());
    d.openNew();
    d.say(QStringLiteral("Hello"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.category(gui::WhenPage::Diary);
    std::printf("category %d\n", int(d.wizard().whenPage()->category()));
    d.type("timeEdit", QStringLiteral("12pm"));
    std::printf("time '%s'\n", qPrintable(d.find<QLineEdit>("timeEdit")->text()));
    d.learnCondition();
    std::printf("conditions %d problem %s\n", int(d.wizard().draft().draft().conditions.size()), qPrintable(d.problem()));
}
