// The behaviours of DESIGN.md section 7 that need no learnt activity, taught through the wizard as a
// person would (TeachDriver), checked as stored by BehaviourService, then run in the simulated house
// on the stepped clock to see the robot act at the right time. Each records its clicks and keys;
// with TEACHSHOW_CLICKS=<file> the table is written there (docs/teaching-clicks.md is made from it).

#include "gui/teach/reviewpage.h"
#include "guifixture.h"
#include "teachdriver.h"

#include <QFile>
#include <QTextStream>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;
using Kind = TemplateSpec::Kind;
using gui::WhenPage;

namespace {

struct ClickRow
{
    QString behaviour;
    int clicks = 0;
    int keys = 0;
};

QList<ClickRow>& clickRows()
{
    static QList<ClickRow> rows;
    return rows;
}

void recordClicks(const QString& behaviour, const TeachDriver& d)
{
    clickRows().append({behaviour, d.clicks, d.keys});
    std::printf("CLICKS | %s | %d | %d\n", behaviour.toUtf8().constData(), d.clicks, d.keys);
}

class ClickTable : public testing::Environment
{
public:
    void TearDown() override
    {
        const QString path = qEnvironmentVariable("TEACHSHOW_CLICKS");
        if (path.isEmpty() || clickRows().isEmpty())
            return;
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
            return;
        QTextStream out(&f);
        out << "| Behaviour | Clicks | Keys | Total |\n|---|---:|---:|---:|\n";
        for (const ClickRow& r : clickRows())
            out << "| " << r.behaviour << " | " << r.clicks << " | " << r.keys << " | " << r.clicks + r.keys
                << " |\n";
    }
};
[[maybe_unused]] const auto* g_table = testing::AddGlobalTestEnvironment(new ClickTable);

/// The one user behaviour stored (the newest when there are several).
UserBehaviour newest(gui::Session& s)
{
    auto list = s.behaviours().userBehaviours();
    EXPECT_TRUE(list.ok());
    EXPECT_FALSE(list->isEmpty());
    return list->isEmpty() ? UserBehaviour{} : list->last();
}

} // namespace

struct TeachBehaviourTest : testing::Test
{
};

// 7. Come to the table and remind you to take your medicine at 12pm (yellow pills) and 4pm (pink pills).
TEST_F(TeachBehaviourTest, MedicineReminderAtNoonAndFour)
{
    GuiFixture f(at("2026-12-14 11:50")); // a Monday
    TeachDriver d(f.window());
    d.openNew();
    d.goTo(QStringLiteral("Dining table"));
    d.say(QStringLiteral("Take your yellow pills"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.diaryAt(QStringLiteral("12pm"), {},
              1); // the paper's "if I have not answered, say it again after 1 minute"
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    EXPECT_TRUE(d.wizard().reviewPage()->summary().contains(QStringLiteral("Take your yellow pills")));
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    recordClicks(QStringLiteral("7. Medicine at 12pm, again after 1 minute unless answered"), d);

    d.openNew();
    d.goTo(QStringLiteral("Dining table"));
    d.say(QStringLiteral("Take your pink pills"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.diaryAt(QStringLiteral("4pm"));
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();

    auto list = f.session().behaviours().userBehaviours();
    ASSERT_TRUE(list.ok());
    ASSERT_EQ(list->size(), 2);
    const UserBehaviour& noon = list->at(0);
    EXPECT_EQ(noon.spec.kind, Kind::Diary);
    EXPECT_EQ(noon.spec.time.value_or(-1), 12 * kHour);
    EXPECT_EQ(noon.spec.text, QStringLiteral("Take your yellow pills"));
    ASSERT_EQ(noon.spec.actions.size(), 1);
    EXPECT_EQ(noon.spec.actions[0]->kind(), QStringLiteral("move_to"));
    EXPECT_TRUE(noon.enabled);
    EXPECT_EQ(list->at(1).spec.time.value_or(-1), 16 * kHour);

    f.session().runFor(15 * kMinute); // to 12:05
    const Millis yellow = f.saidAt(QStringLiteral("Take your yellow pills"));
    ASSERT_GT(yellow, 0) << "the noon reminder was not said";
    EXPECT_GE(yellow, at("2026-12-14 12:00"));
    EXPECT_LT(yellow, at("2026-12-14 12:03"));
    EXPECT_TRUE(f.robotAt(placeId(f.house.house, QStringLiteral("Dining Room Table"))));
    EXPECT_EQ(f.timesSaid(QStringLiteral("Take your pink pills")), 0);
    // Not answered: said again a minute later (the person answers the repeat).
    const Millis again = f.saidAt(QStringLiteral("Take your yellow pills"), yellow + 1);
    ASSERT_GT(again, 0) << "the unanswered reminder was not said again";
    EXPECT_GE(again - yellow, kMinute);
    ASSERT_TRUE(f.world().simRobot().question().has_value());
    ASSERT_TRUE(f.world().simRobot().answer(1).ok());

    f.session().jumpTo(at("2026-12-14 15:58"));
    f.session().runFor(6 * kMinute);
    const Millis pink = f.saidAt(QStringLiteral("Take your pink pills"));
    ASSERT_GT(pink, 0);
    EXPECT_GE(pink, at("2026-12-14 16:00"));
    EXPECT_EQ(f.timesSaid(QStringLiteral("Take your yellow pills")), 2)
        << "said once per occasion, and its repeat";
}

// 3. If the doorbell rings and the TV is on, say "There's someone at the door" and go to the hall.
TEST_F(TeachBehaviourTest, DoorbellWhileTheTvIsOn)
{
    GuiFixture f(at("2026-12-14 10:00"));
    TeachDriver d(f.window());
    d.openNew();
    d.say(QStringLiteral("There's someone at the door"));
    d.goTo(QStringLiteral("Door to the hall"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.houseThing(QStringLiteral("Hall"), QStringLiteral("Doorbell"), QStringLiteral("Ringing"),
                 "timingHappens");
    d.learnCondition();
    d.houseThing(QStringLiteral("Living room"), QStringLiteral("TV"), QStringLiteral("On"));
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    recordClicks(QStringLiteral("3. Doorbell and TV on: say, go to the hall"), d);

    const UserBehaviour ub = newest(f.session());
    EXPECT_EQ(ub.spec.kind, Kind::Whenever);
    ASSERT_TRUE(ub.spec.trigger);
    EXPECT_EQ(ub.spec.trigger->sensorIds(), QList<int>{sensorId(f.house.house, QStringLiteral("Doorbell"))});
    ASSERT_EQ(ub.spec.also.size(), 1);

    const int bell = sensorId(f.house.house, QStringLiteral("Doorbell"));
    const int tv = sensorId(f.house.house, QStringLiteral("TV"));
    f.apply(ScriptEvent::Action::Press, bell); // TV off: nothing
    f.session().runFor(2 * kMinute);
    EXPECT_EQ(f.timesSaid(QStringLiteral("There's someone at the door")), 0);

    f.apply(ScriptEvent::Action::Set, tv, 1);
    f.session().runFor(10 * kSecond);
    const Millis rang = f.now();
    f.apply(ScriptEvent::Action::Press, bell);
    f.session().runFor(2 * kMinute);
    const Millis said = f.saidAt(QStringLiteral("There's someone at the door"));
    ASSERT_GT(said, 0);
    EXPECT_LT(said - rang, 5 * kSecond);
    EXPECT_TRUE(f.robotAt(placeId(f.house.house, QStringLiteral("Hall Entrance"))));
    EXPECT_EQ(f.timesSaid(QStringLiteral("There's someone at the door")), 1);
}

// 1. Whenever you open the microwave oven, come to the kitchen and wait outside.
TEST_F(TeachBehaviourTest, MicrowaveOpenedComeToTheKitchen)
{
    GuiFixture f(at("2026-12-14 09:00"));
    TeachDriver d(f.window());
    d.openNew();
    d.goTo(QStringLiteral("Kitchen door"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.houseThing(QStringLiteral("Kitchen"), QStringLiteral("Microwave door"), QStringLiteral("Open"),
                 "timingHappens");
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    recordClicks(QStringLiteral("1. Microwave opened: come to the kitchen"), d);

    const UserBehaviour ub = newest(f.session());
    EXPECT_EQ(ub.spec.kind, Kind::Whenever);
    const int kitchen = placeId(f.house.house, QStringLiteral("Kitchen Entrance"));
    f.session().runFor(kMinute);
    EXPECT_FALSE(f.robotAt(kitchen));
    f.apply(ScriptEvent::Action::Set, sensorId(f.house.house, QStringLiteral("Microwave door")), 1);
    EXPECT_TRUE(f.session().runUntil([&] { return f.robotAt(kitchen); }, 3 * kMinute));
}

// 2. If the TV is on and you are sitting on the sofa, join you at the sofa.
TEST_F(TeachBehaviourTest, TvOnAndSittingOnTheSofaJoinAtTheSofa)
{
    GuiFixture f(at("2026-12-14 19:00"));
    TeachDriver d(f.window());
    d.openNew();
    d.goTo(QStringLiteral("Sofa"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.houseThing(QStringLiteral("Living room"), QStringLiteral("TV"), QStringLiteral("On"));
    d.learnCondition();
    d.place(false, QStringLiteral("Sofa, seat 2"));
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    recordClicks(QStringLiteral("2. TV on and on the sofa: join me"), d);

    const UserBehaviour ub = newest(f.session());
    EXPECT_EQ(ub.spec.kind, Kind::State);
    EXPECT_EQ(ub.spec.conditions.size(), 2);
    const int sofa = placeId(f.house.house, QStringLiteral("Living Room Sofa Area"));
    f.apply(ScriptEvent::Action::Sit, placeId(f.house.house, QStringLiteral("Sofa Seat 1")));
    f.session().runFor(2 * kMinute);
    EXPECT_FALSE(f.robotAt(sofa)) << "the TV is off";
    f.apply(ScriptEvent::Action::Set, sensorId(f.house.house, QStringLiteral("TV")), 1);
    EXPECT_TRUE(f.session().runUntil([&] { return f.robotAt(sofa); }, 3 * kMinute));
}

// 4. Come to the table and remind you to call your friend "Mary" on Thursday at 2pm.
TEST_F(TeachBehaviourTest, CallMaryOnThursdayAtTwo)
{
    GuiFixture f(at("2026-12-16 13:58")); // a Wednesday
    TeachDriver d(f.window());
    d.openNew();
    d.goTo(QStringLiteral("Dining table"));
    d.say(QStringLiteral("Remember to call your friend Mary"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.diaryAt(QStringLiteral("2pm"), {4});
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    recordClicks(QStringLiteral("4. Call Mary on Thursday at 2pm"), d);

    const UserBehaviour ub = newest(f.session());
    EXPECT_EQ(ub.spec.kind, Kind::Diary);
    EXPECT_EQ(ub.spec.weekdays, QSet<int>{4});
    const QString words = QStringLiteral("Remember to call your friend Mary");
    f.session().runFor(5 * kMinute);
    EXPECT_EQ(f.timesSaid(words), 0) << "not on a Wednesday";
    f.session().jumpTo(at("2026-12-17 13:58"));
    f.session().runFor(5 * kMinute);
    const Millis said = f.saidAt(words);
    ASSERT_GT(said, 0);
    EXPECT_GE(said, at("2026-12-17 14:00"));
}

// 5. On Mondays, Wednesdays and Fridays stand in the hall and remind you that lunch is delivered at 12:30pm.
TEST_F(TeachBehaviourTest, LunchDeliveredMondayWednesdayFriday)
{
    GuiFixture f(at("2026-12-14 12:20")); // a Monday
    TeachDriver d(f.window());
    d.openNew();
    d.goTo(QStringLiteral("Door to the hall"));
    d.say(QStringLiteral("Your lunch is being delivered"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.diaryAt(QStringLiteral("12:30pm"), {1, 3, 5});
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    recordClicks(QStringLiteral("5. Lunch on Mon, Wed, Fri at 12:30pm"), d);

    const UserBehaviour ub = newest(f.session());
    EXPECT_EQ(ub.spec.weekdays, (QSet<int>{1, 3, 5}));
    EXPECT_EQ(ub.spec.time.value_or(0), 12 * kHour + 30 * kMinute);
    const QString words = QStringLiteral("Your lunch is being delivered");
    f.session().runFor(15 * kMinute);
    const Millis said = f.saidAt(words);
    ASSERT_GT(said, 0);
    EXPECT_GE(said, at("2026-12-14 12:30"));
    EXPECT_TRUE(f.robotAt(placeId(f.house.house, QStringLiteral("Hall Entrance"))));
    f.session().jumpTo(at("2026-12-15 12:25")); // Tuesday
    f.session().runFor(10 * kMinute);
    EXPECT_EQ(f.timesSaid(words), 1);
}

// 6. Sitting on the sofa for more than 30 minutes: come and tell you to take some exercise; again after
//    another 30 minutes if you are still sitting there.
TEST_F(TeachBehaviourTest, SofaThirtyMinutesExerciseAndAgain)
{
    GuiFixture f(at("2026-12-14 10:00"));
    TeachDriver d(f.window());
    d.openNew();
    d.goTo(QStringLiteral("Sofa"));
    d.say(QStringLiteral("Time to take some exercise"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.houseThing(QStringLiteral("Living room"), QStringLiteral("Sofa, seat 2"), QStringLiteral("Occupied"),
                 "timingFor", 30, QStringLiteral("minutes"), 30);
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    recordClicks(QStringLiteral("6. On the sofa over 30 min: exercise, again after 30"), d);

    const UserBehaviour ub = newest(f.session());
    EXPECT_EQ(ub.spec.kind, Kind::Duration);
    EXPECT_EQ(ub.spec.duration, 30 * kMinute);
    EXPECT_EQ(ub.spec.every, 30 * kMinute);
    const QString words = QStringLiteral("Time to take some exercise");
    f.apply(ScriptEvent::Action::Sit, placeId(f.house.house, QStringLiteral("Sofa Seat 1")));
    const Millis sat = f.now();
    f.session().runFor(25 * kMinute);
    EXPECT_EQ(f.timesSaid(words), 0);
    f.session().runFor(10 * kMinute);
    const Millis first = f.saidAt(words);
    ASSERT_GT(first, 0);
    EXPECT_GE(first - sat, 30 * kMinute);
    f.session().runFor(35 * kMinute);
    const Millis second = f.saidAt(words, first + kSecond * 10);
    ASSERT_GT(second, 0) << "said again while still sitting";
    EXPECT_GE(second - first, 29 * kMinute);
}

// 8. In the afternoon, sat on the sofa for longer than 1 hour: come to the sofa, say "move about a bit".
TEST_F(TeachBehaviourTest, AfternoonSofaForAnHour)
{
    GuiFixture f(at("2026-12-14 13:00"));
    TeachDriver d(f.window());
    d.openNew();
    d.goTo(QStringLiteral("Sofa"));
    d.say(QStringLiteral("Move about a bit"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.houseThing(QStringLiteral("Living room"), QStringLiteral("Sofa, seat 2"), QStringLiteral("Occupied"),
                 "timingFor", 1, QStringLiteral("hours"));
    d.learnCondition();
    d.diary(WhenPage::DiaryAfternoon);
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    recordClicks(QStringLiteral("8. Afternoon, on the sofa over 1 hour"), d);

    const UserBehaviour ub = newest(f.session());
    EXPECT_EQ(ub.spec.kind, Kind::Duration);
    EXPECT_EQ(ub.spec.duration, kHour);
    EXPECT_EQ(ub.spec.also.size(), 1);
    f.apply(ScriptEvent::Action::Sit, placeId(f.house.house, QStringLiteral("Sofa Seat 1")));
    const Millis sat = f.now();
    f.session().runFor(70 * kMinute);
    const Millis said = f.saidAt(QStringLiteral("Move about a bit"));
    ASSERT_GT(said, 0);
    EXPECT_GE(said - sat, kHour);
}

// 9. After 9pm, left the sofa for over 5 minutes and the TV is on: go to the hall entrance, say "turn off the
// TV".
TEST_F(TeachBehaviourTest, AfterNineSofaLeftTvOn)
{
    GuiFixture f(at("2026-12-14 20:50"));
    TeachDriver d(f.window());
    d.openNew();
    d.goTo(QStringLiteral("Door to the hall"));
    d.say(QStringLiteral("Please turn off the TV"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.diary(WhenPage::DiaryAfter, QStringLiteral("9pm"));
    d.learnCondition();
    d.houseThing(QStringLiteral("Living room"), QStringLiteral("Sofa, seat 2"), QStringLiteral("Free"),
                 "timingFor", 5, QStringLiteral("minutes"));
    d.learnCondition();
    d.houseThing(QStringLiteral("Living room"), QStringLiteral("TV"), QStringLiteral("On"), "timingWhile");
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    recordClicks(QStringLiteral("9. After 9pm, sofa left 5 min, TV on"), d);

    const UserBehaviour ub = newest(f.session());
    EXPECT_EQ(ub.spec.kind, Kind::Duration);
    EXPECT_EQ(ub.spec.duration, 5 * kMinute);
    EXPECT_EQ(ub.spec.also.size(), 2);
    const QString words = QStringLiteral("Please turn off the TV");
    f.apply(ScriptEvent::Action::Set, sensorId(f.house.house, QStringLiteral("TV")), 1);
    f.apply(ScriptEvent::Action::Sit, placeId(f.house.house, QStringLiteral("Sofa Seat 1")));
    f.session().runFor(20 * kMinute); // to 21:10, still sitting
    EXPECT_EQ(f.timesSaid(words), 0);
    f.apply(ScriptEvent::Action::Walk, placeId(f.house.house, QStringLiteral("Kitchen Entrance")));
    const Millis left = f.now();
    f.session().runFor(8 * kMinute);
    const Millis said = f.saidAt(words);
    ASSERT_GT(said, 0);
    EXPECT_GE(said - left, 5 * kMinute);
}

// 10. Microwave open or on for more than 1 minute: come to the table and say so; remind every minute
//     until the microwave is off and its door closed.
TEST_F(TeachBehaviourTest, MicrowaveOnOrOpenRemindEveryMinute)
{
    GuiFixture f(at("2026-12-14 18:00"));
    TeachDriver d(f.window());
    d.openNew();
    d.goTo(QStringLiteral("Dining table"));
    d.say(QStringLiteral("The microwave is still on or open"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.houseThing(QStringLiteral("Kitchen"), QStringLiteral("Microwave"), QStringLiteral("On"), "timingFor", 1,
                 QStringLiteral("minutes"), 1);
    d.learnCondition();
    d.houseThing(QStringLiteral("Kitchen"), QStringLiteral("Microwave door"), QStringLiteral("Open"),
                 "timingFor", 1, QStringLiteral("minutes"), 1);
    d.orWithAbove();
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    recordClicks(QStringLiteral("10. Microwave on or open over 1 min, every minute"), d);

    const UserBehaviour ub = newest(f.session());
    EXPECT_EQ(ub.spec.kind, Kind::Duration);
    ASSERT_EQ(ub.spec.conditions.size(), 1);
    EXPECT_EQ(ub.spec.conditions[0]->kind(), QStringLiteral("any"));
    EXPECT_EQ(ub.spec.every, kMinute);
    const QString words = QStringLiteral("The microwave is still on or open");
    const int microwave = sensorId(f.house.house, QStringLiteral("Microwave"));
    f.apply(ScriptEvent::Action::Set, microwave, 1);
    f.session().runFor(4 * kMinute + 30 * kSecond);
    EXPECT_GE(f.timesSaid(words), 3) << "at about 1, 2, 3 and 4 minutes";
    f.apply(ScriptEvent::Action::Set, microwave, 0);
    const int before = f.timesSaid(words);
    f.session().runFor(5 * kMinute);
    EXPECT_EQ(f.timesSaid(words), before) << "stops once the microwave is off and closed";
}

// "Tuesday or Thursday at 1pm: come to me and say 'Irene is coming to visit you today'".
TEST_F(TeachBehaviourTest, IreneTuesdayOrThursdayAtOne)
{
    GuiFixture f(at("2026-12-15 12:55")); // a Tuesday
    TeachDriver d(f.window());
    d.openNew();
    d.comeToMe();
    d.say(QStringLiteral("Irene is coming to visit you today"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.diaryAt(QStringLiteral("1pm"), {2, 4});
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    recordClicks(QStringLiteral("Irene: Tue or Thu at 1pm, come to me"), d);

    const UserBehaviour ub = newest(f.session());
    EXPECT_EQ(ub.spec.weekdays, (QSet<int>{2, 4}));
    ASSERT_EQ(ub.spec.actions.size(), 1);
    EXPECT_EQ(ub.spec.actions[0]->kind(), QStringLiteral("go_to_person"));
    const QString words = QStringLiteral("Irene is coming to visit you today");
    f.session().runFor(10 * kMinute);
    const Millis said = f.saidAt(words);
    ASSERT_GT(said, 0);
    EXPECT_GE(said, at("2026-12-15 13:00"));
}
