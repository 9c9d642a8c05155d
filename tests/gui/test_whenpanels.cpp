// The When page's panels read what a choice means from its item data, never from where it is in the
// list: with the diary's choices in another order, learning and "Change it" still mean the same.
#include "core/behaviour/conditionjson.h"
#include "guifixture.h"
#include "teachdriver.h"

#include <QComboBox>
#include <QLineEdit>
#include <QListView>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;
using gui::WhenPage;

namespace {

// Moves the item meaning `mode` to the top of the list.
void moveToTop(QComboBox* c, WhenPage::DiaryMode mode)
{
    const int i = c->findData(QVariant::fromValue(mode));
    ASSERT_GT(i, 0);
    const QString text = c->itemText(i);
    c->removeItem(i);
    c->insertItem(0, text, QVariant::fromValue(mode));
}

} // namespace

TEST(WhenPanelsTest, ADiaryChoiceMeansTheSameWhereverItIsInTheList)
{
    GuiFixture f(at("2026-12-14 10:00"));
    TeachDriver d(f.window());
    d.openNew();
    d.say(QStringLiteral("Time for a rest"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.category(WhenPage::Diary);
    auto* mode = d.find<QComboBox>("diaryMode");
    ASSERT_NE(mode, nullptr);
    moveToTop(mode, WhenPage::DiaryAfternoon);
    moveToTop(mode, WhenPage::DiaryBetween);
    ASSERT_EQ(mode->itemText(0), QStringLiteral("Between two times"));

    d.diary(WhenPage::DiaryAfternoon);
    EXPECT_EQ(mode->currentIndex(), 1);
    EXPECT_FALSE(d.find<QLineEdit>("timeEdit")->isEnabled()) << "a part of the day needs no time";
    d.learnCondition();
    ASSERT_TRUE(d.problem().isEmpty()) << d.problem().toStdString();
    const auto& conditions = d.wizard().draft().draft().conditions;
    ASSERT_EQ(conditions.size(), 1);
    EXPECT_EQ(conditions[0].json, conditionjson::timePeriod(QStringLiteral("afternoon")));

    // "Change it" shows the afternoon, wherever it is, not what is at the afternoon's old place.
    d.diary(WhenPage::DiaryDays);
    auto* list = d.find<QListView>("conditionList");
    ASSERT_NE(list, nullptr);
    list->setCurrentIndex({});
    list->setCurrentIndex(list->model()->index(0, 0)); // chosen in the list: shown in the details
    EXPECT_EQ(mode->currentData().value<WhenPage::DiaryMode>(), WhenPage::DiaryAfternoon);
    EXPECT_EQ(mode->currentText(), QStringLiteral("In the afternoon"));

    // At the top now, "between" still asks for its two times.
    d.diary(WhenPage::DiaryBetween, QStringLiteral("14:00"));
    EXPECT_EQ(mode->currentIndex(), 0);
    EXPECT_TRUE(d.find<QLineEdit>("time2Edit")->isVisibleTo(mode->parentWidget()));
    d.type("time2Edit", QStringLiteral("15:00"));
    ASSERT_TRUE(d.wizard().whenPage()->changeIt()) << d.problem().toStdString();
    ASSERT_EQ(conditions.size(), 1);
    EXPECT_EQ(conditions[0].json, conditionjson::timeBetween(14 * kHour, 15 * kHour));
}
