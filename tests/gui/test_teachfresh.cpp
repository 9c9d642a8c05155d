// Issue 12, items 4 and 10: every teaching starts fresh (nothing of the last behaviour's timing,
// "remind again" or place is carried over); "Change it" shows the behaviour's own condition; a step or
// a condition is changed where it is (the time of a diary reminder without teaching it again); a
// cleared name is not silently replaced; "1 minute", not "1 minutes".

#include "gui/teach/reviewpage.h"
#include "guifixture.h"
#include "teachdriver.h"

#include <QComboBox>
#include <QLineEdit>
#include <QListView>
#include <QRadioButton>
#include <QSpinBox>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;
using gui::WhenPage;

namespace {

int teachDoorbell(GuiFixture& f, TeachDriver& d)
{
    d.openNew();
    d.goTo(QStringLiteral("Hall Entrance"));
    d.say(QStringLiteral("Someone is at the door"));
    EXPECT_TRUE(d.next()) << d.problem().toStdString();
    d.houseThing(QStringLiteral("Hall"), QStringLiteral("Doorbell"), QStringLiteral("Ringing"),
                 "timingHappens");
    d.learnCondition();
    EXPECT_TRUE(d.next()) << d.problem().toStdString();
    EXPECT_TRUE(d.finish()) << d.problem().toStdString();
    return f.session().behaviours().userBehaviours()->last().id;
}

int teachMedicine(GuiFixture& f, TeachDriver& d)
{
    d.openNew();
    d.goTo(QStringLiteral("Dining Room Table"));
    d.say(QStringLiteral("Take your pills"));
    EXPECT_TRUE(d.next()) << d.problem().toStdString();
    d.diaryAt(QStringLiteral("12pm"), {}, 1);
    d.learnCondition();
    EXPECT_TRUE(d.next()) << d.problem().toStdString();
    EXPECT_TRUE(d.finish()) << d.problem().toStdString();
    return f.session().behaviours().userBehaviours()->last().id;
}

template <typename T> T* onPage(TeachDriver& d, const char* name)
{
    T* w = d.wizard().currentPage()->findChild<T*>(QString::fromLatin1(name));
    EXPECT_NE(w, nullptr) << name;
    return w;
}

} // namespace

TEST(TeachFreshTest, EveryTeachingStartsFresh)
{
    GuiFixture f(at("2026-12-14 10:00"));
    TeachDriver d(f.window());
    teachDoorbell(f, d);
    teachMedicine(f, d);

    d.openNew();
    // WHAT: no place carried over from the last behaviour.
    EXPECT_TRUE(d.wizard().draft().draft().steps.isEmpty());
    EXPECT_EQ(onPage<QComboBox>(d, "placeCombo")->currentIndex(), 0);
    d.say(QStringLiteral("The TV is on"));
    ASSERT_TRUE(d.next());
    // WHEN: the first category, "while it is so", no "remind again", no time typed.
    EXPECT_EQ(d.wizard().whenPage()->category(), WhenPage::House);
    EXPECT_TRUE(onPage<QRadioButton>(d, "timingWhile")->isChecked());
    EXPECT_FALSE(onPage<QRadioButton>(d, "timingHappens")->isChecked());
    EXPECT_EQ(onPage<QSpinBox>(d, "repeatMinutes")->value(), 0);
    EXPECT_TRUE(onPage<QLineEdit>(d, "timeEdit")->text().isEmpty());
    EXPECT_EQ(onPage<QListView>(d, "conditionList")->model()->rowCount(), 0);
}

TEST(TeachFreshTest, TheDoorbellsMomentIsNotCarriedOverToTheTv)
{
    GuiFixture f(at("2026-12-14 10:00"));
    TeachDriver d(f.window());
    d.openNew();
    d.say(QStringLiteral("Hello"));
    ASSERT_TRUE(d.next());
    d.choose("roomCombo", QStringLiteral("Hall"));
    d.choose("sensorCombo", QStringLiteral("Doorbell"));
    EXPECT_TRUE(onPage<QRadioButton>(d, "timingHappens")->isChecked()) << "a doorbell rings for a moment";
    d.choose("roomCombo", QStringLiteral("Living Room"));
    d.choose("sensorCombo", QStringLiteral("TV"));
    EXPECT_TRUE(onPage<QRadioButton>(d, "timingWhile")->isChecked())
        << "the doorbell's timing stuck to the TV";
}

TEST(TeachFreshTest, ChangeItShowsTheBehavioursOwnCondition)
{
    GuiFixture f(at("2026-12-14 10:00"));
    TeachDriver d(f.window());
    const int doorbell = teachDoorbell(f, d);
    teachMedicine(f, d);

    d.openEdit(doorbell);
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    EXPECT_EQ(d.wizard().whenPage()->category(), WhenPage::House);
    EXPECT_EQ(onPage<QComboBox>(d, "sensorCombo")->currentText(), QStringLiteral("Doorbell"));
    EXPECT_TRUE(onPage<QRadioButton>(d, "timingHappens")->isChecked());
    EXPECT_EQ(onPage<QSpinBox>(d, "repeatMinutes")->value(), 0) << "the medicine's “remind again” shows";
}

TEST(TeachFreshTest, TheTimeOfADiaryReminderIsChangedWhereItIs)
{
    GuiFixture f(at("2026-12-14 10:00"));
    TeachDriver d(f.window());
    const int medicine = teachMedicine(f, d);

    d.openEdit(medicine);
    // WHAT: the first step shown, changed in place to another place.
    auto* steps = onPage<QListView>(d, "stepList");
    steps->setCurrentIndex(steps->model()->index(0, 0));
    // (The list shows the place as a carer reads it: its label.)
    const HouseModel& house = f.session().house();
    EXPECT_EQ(onPage<QComboBox>(d, "placeCombo")->currentText(),
              house.placeLabel(placeId(house, QStringLiteral("Dining Room Table"))));
    d.choose("placeCombo", QStringLiteral("Kitchen Entrance"));
    d.clickNamed("stepChange");
    ASSERT_EQ(d.wizard().draft().draft().steps.size(), 2) << "changing a step added one";
    ASSERT_TRUE(d.next()) << d.problem().toStdString();

    // WHEN: the reminder's own time is shown; typed anew and changed without teaching it again.
    EXPECT_EQ(d.wizard().whenPage()->category(), WhenPage::Diary);
    EXPECT_EQ(onPage<QLineEdit>(d, "timeEdit")->text(), QStringLiteral("12:00"));
    EXPECT_EQ(onPage<QSpinBox>(d, "repeatMinutes")->value(), 1);
    d.type("timeEdit", QStringLiteral("1pm"));
    d.clickNamed("conditionChange");
    ASSERT_EQ(d.wizard().draft().draft().conditions.size(), 1);
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();

    auto ub = f.session().behaviours().userBehaviour(medicine);
    ASSERT_TRUE(ub.ok());
    EXPECT_EQ(ub->spec.time.value_or(-1), 13 * kHour);
    EXPECT_EQ(ub->spec.repeatAfter, kMinute);
    ASSERT_EQ(ub->spec.actions.size(), 1);
    EXPECT_TRUE(ub->spec.actions[0]
                    ->text(f.session().houseIndex())
                    .contains(QStringLiteral("Kitchen door"))); // its label
    EXPECT_EQ(f.session().behaviours().userBehaviours()->size(), 1);
}

TEST(TeachFreshTest, AClearedNameIsKeptWhenChangingAndAskedForWhenNew)
{
    GuiFixture f(at("2026-12-14 10:00"));
    TeachDriver d(f.window());
    const int medicine = teachMedicine(f, d);
    const QString name = f.session().behaviours().userBehaviour(medicine)->name;

    d.openEdit(medicine);
    ASSERT_TRUE(d.next());
    ASSERT_TRUE(d.next());
    onPage<QLineEdit>(d, "nameEdit")->clear();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    EXPECT_EQ(f.session().behaviours().userBehaviour(medicine)->name, name) << "the old name was replaced";

    d.openNew();
    d.say(QStringLiteral("Hello there"));
    ASSERT_TRUE(d.next());
    d.diaryAt(QStringLiteral("3pm"));
    d.learnCondition();
    ASSERT_TRUE(d.next());
    onPage<QLineEdit>(d, "nameEdit")->clear();
    EXPECT_FALSE(d.finish()) << "saved under a name nobody gave it";
    EXPECT_TRUE(d.problem().contains(QStringLiteral("name"))) << d.problem().toStdString();
    EXPECT_EQ(f.session().behaviours().userBehaviours()->size(), 1);
}

TEST(TeachFreshTest, OneMinuteIsSingular)
{
    GuiFixture f(at("2026-12-14 10:00"));
    TeachDriver d(f.window());
    d.openNew();
    d.say(QStringLiteral("Hello"));
    ASSERT_TRUE(d.next());
    d.category(WhenPage::Diary);
    auto* repeat = onPage<QSpinBox>(d, "repeatMinutes");
    repeat->setValue(1);
    EXPECT_EQ(repeat->text(), QStringLiteral("1 minute"));
    repeat->setValue(2);
    EXPECT_EQ(repeat->text(), QStringLiteral("2 minutes"));
}
