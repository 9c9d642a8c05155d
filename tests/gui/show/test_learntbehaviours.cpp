// DESIGN.md section 7, behaviours 11-13, end to end: the person shows the robot an activity in the
// Box2D house (Show Me records it), the robot learns it, a behaviour is taught on the learnt activity
// through BehaviourService, and when the person does the activity again the activity sensor turns
// true and the robot does what it was taught; when the person does something else it does not.
#include "showfixture.h"

#include <gtest/gtest.h>

using namespace ts;
using test::ShowFixture;

namespace {

/// "What I am NOT doing": sitting on the sofa, at the dining table, standing in the hall.
void recordOtherThings(ShowFixture& f, bool withTv)
{
    f.sit("Sofa Seat 1");
    if (withTv)
        f.set("TV", true);
    ASSERT_TRUE(f.showMe().startNegative().ok());
    f.run(2 * kMinute);
    if (withTv)
        f.set("TV", false);
    f.stand();
    f.sit("Dining Chair 0");
    f.run(2 * kMinute);
    f.stand();
    f.walkTo("In the Hall");
    f.run(kMinute);
    ASSERT_TRUE(f.showMe().finishLevel().ok());
}

/// "Preparing food" in the kitchen: microwave and toaster, with "Making a hot drink" (the kettle) inside.
void showPreparingFood(ShowFixture& f)
{
    f.walkTo("Kitchen Worktop");
    ASSERT_TRUE(f.showMe().start(QStringLiteral("Preparing food")).ok());
    f.set("Microwave", true);
    f.run(2 * kMinute);
    ASSERT_TRUE(f.showMe().nest(QStringLiteral("Making a hot drink")).ok());
    f.set("Kettle", true);
    f.run(2 * kMinute);
    f.set("Kettle", false);
    ASSERT_TRUE(f.showMe().finishLevel().ok()); // the hot drink is done; still preparing food
    f.set("Toaster", true);
    f.run(2 * kMinute);
    f.set("Microwave", false);
    f.set("Toaster", false);
    ASSERT_TRUE(f.showMe().finishLevel().ok());
}

} // namespace

// 13. If there are 'Kitchen activities' (learnt), come to the kitchen and offer to carry the meal.
TEST(LearntBehaviours, PreparingFoodBringsTheRobotToTheKitchenToOfferToCarryTheMeal)
{
    ShowFixture f(test::at("2026-12-14 08:00"));
    recordOtherThings(f, true);
    showPreparingFood(f);
    ASSERT_TRUE(f.showMe().learnAll().ok());
    ASSERT_EQ(f.showMe().recogniser().modelCount(), 2); // food, and the hot drink inside it

    ASSERT_NE(f.teach(R"({"template": "state", "name": "Carry the meal",
        "conditions": [{"kind": "activity", "activity": "Preparing food"}],
        "actions": [{"do": "move_to", "place": "Kitchen Entrance"},
                    {"do": "say", "text": "Shall I carry your meal to the table?"}]})"),
              0);
    const QString words = QStringLiteral("carry your meal");

    // Something else: watching TV on the sofa. Neither the activity nor the robot moves.
    f.sit("Sofa Seat 0");
    f.set("TV", true);
    f.run(5 * kMinute);
    EXPECT_FALSE(f.activityOn(QStringLiteral("Preparing food")));
    EXPECT_EQ(f.saidAt(words), 0);
    f.set("TV", false);
    f.stand();

    // Preparing food again.
    f.walkTo("Kitchen Worktop");
    const Millis from = f.now();
    f.set("Microwave", true);
    EXPECT_TRUE(f.activityOn(QStringLiteral("Preparing food")));
    EXPECT_GT(f.showMe().recogniser().confidence(
                  f.showMe().activities().findByName(QStringLiteral("Preparing food"))->id),
              0.5);
    ASSERT_TRUE(f.session().runUntil([&] { return f.saidAt(words, from) != 0; }, 5 * kMinute))
        << "the robot did not offer to carry the meal";
    EXPECT_TRUE(f.robotAt(QStringLiteral("Kitchen Entrance")));
    EXPECT_TRUE(f.activityOn(QStringLiteral("Preparing food")));
    // No kettle: the hot drink inside it is not recognised.
    EXPECT_FALSE(f.activityOn(QStringLiteral("Making a hot drink")));
}

// A recognised sub-activity makes its parent true too (paper III-C2), in the running house.
TEST(LearntBehaviours, AHotDrinkIsPartOfPreparingFood)
{
    ShowFixture f(test::at("2026-12-14 08:00"));
    recordOtherThings(f, true);
    showPreparingFood(f);
    ASSERT_TRUE(f.showMe().learnAll().ok());
    // Done again as shown: the microwave and the kettle. Both are recognised, the drink inside the food.
    f.walkTo("Kitchen Worktop");
    f.set("Microwave", true);
    f.set("Kettle", true);
    f.run(2 * kSecond);
    EXPECT_TRUE(f.activityOn(QStringLiteral("Making a hot drink")));
    EXPECT_TRUE(f.activityOn(QStringLiteral("Preparing food")));
    // The kettle off: the drink is over, the food goes on.
    f.set("Kettle", false);
    f.run(2 * kSecond);
    EXPECT_FALSE(f.activityOn(QStringLiteral("Making a hot drink")));
    EXPECT_TRUE(f.activityOn(QStringLiteral("Preparing food")));
}

// 11. If it is 7.30 and you are 'Watching TV' (learnt), remind you that your favourite programme starts.
TEST(LearntBehaviours, WatchingTvAtHalfPastSevenGetsTheProgrammeReminder)
{
    ShowFixture f(test::at("2026-12-14 06:30"));
    // Other things: the kitchen, the dining table, the sofa without the TV.
    f.walkTo("Kitchen Worktop");
    ASSERT_TRUE(f.showMe().startNegative().ok());
    f.set("Kettle", true);
    f.run(2 * kMinute);
    f.set("Kettle", false);
    f.sit("Dining Chair 1");
    f.run(2 * kMinute);
    f.stand();
    f.sit("Sofa Seat 2");
    f.run(2 * kMinute);
    ASSERT_TRUE(f.showMe().finishLevel().ok());
    // Watching TV: the TV on, sitting on the sofa.
    ASSERT_TRUE(f.showMe().start(QStringLiteral("Watching TV")).ok());
    f.set("TV", true);
    f.run(3 * kMinute);
    f.set("TV", false);
    ASSERT_TRUE(f.showMe().finishLevel().ok());
    f.stand();
    ASSERT_TRUE(f.showMe().learnAll().ok());

    ASSERT_NE(f.teach(R"({"template": "state", "name": "Favourite programme",
        "conditions": [{"kind": "time", "at": "07:30"}, {"kind": "activity", "activity": "Watching TV"}],
        "actions": [{"do": "move_to", "place": "Living Room Sofa Area"},
                    {"do": "say", "text": "Your favourite programme starts in a minute"}]})"),
              0);
    const QString words = QStringLiteral("favourite programme");

    // Today at 7.30 the person is in the kitchen: no reminder.
    f.walkTo("Kitchen Worktop");
    f.session().runUntil([&] { return f.now() >= test::at("2026-12-14 07:35"); }, kHour);
    EXPECT_FALSE(f.activityOn(QStringLiteral("Watching TV")));
    EXPECT_EQ(f.saidAt(words), 0);
    // Watching TV at 07:10 the next day: nothing yet; at 07:30 the reminder.
    // (On the seat it was shown on: the learner tells the sofa's seats apart.)
    ASSERT_TRUE(f.session().jumpTo(test::at("2026-12-15 07:05")));
    f.sit("Sofa Seat 2");
    f.set("TV", true);
    f.run(5 * kMinute);
    EXPECT_TRUE(f.activityOn(QStringLiteral("Watching TV")));
    EXPECT_EQ(f.saidAt(words), 0);
    ASSERT_TRUE(f.session().runUntil([&] { return f.saidAt(words) != 0; }, 30 * kMinute));
    const Millis at = f.saidAt(words);
    EXPECT_GE(at, test::at("2026-12-15 07:30"));
    EXPECT_LT(at, test::at("2026-12-15 07:31:30"));
}

// 12. If you have been 'Relaxing on the sofa' (learnt) for more than 30 minutes, come to the sofa and
// say "move about a bit".
TEST(LearntBehaviours, RelaxingOnTheSofaForHalfAnHourGetsMoveAboutABit)
{
    ShowFixture f(test::at("2026-12-14 14:00"));
    f.walkTo("Kitchen Worktop");
    ASSERT_TRUE(f.showMe().startNegative().ok());
    f.set("Microwave", true);
    f.run(2 * kMinute);
    f.set("Microwave", false);
    f.sit("Dining Chair 0");
    f.run(2 * kMinute);
    f.stand();
    f.walkTo("In the Hall");
    f.run(kMinute);
    ASSERT_TRUE(f.showMe().finishLevel().ok());
    f.sit("Sofa Seat 3");
    ASSERT_TRUE(f.showMe().start(QStringLiteral("Relaxing on the sofa")).ok());
    f.run(3 * kMinute);
    ASSERT_TRUE(f.showMe().finishLevel().ok());
    f.stand();
    ASSERT_TRUE(f.showMe().learnAll().ok());

    ASSERT_NE(f.teach(R"({"template": "duration", "name": "Move about",
        "conditions": [{"kind": "activity", "activity": "Relaxing on the sofa"}], "for": "30m",
        "actions": [{"do": "move_to", "place": "Living Room Sofa Area"}, {"do": "say", "text": "Move about a bit"}]})"),
              0);
    const QString words = QStringLiteral("move about a bit");

    // Twenty minutes on the sofa, then up: nothing.
    f.sit("Sofa Seat 3");
    f.run(20 * kMinute);
    EXPECT_TRUE(f.activityOn(QStringLiteral("Relaxing on the sofa")));
    f.stand();
    f.walkTo("Kitchen Worktop");
    f.run(5 * kMinute);
    EXPECT_FALSE(f.activityOn(QStringLiteral("Relaxing on the sofa")));
    EXPECT_EQ(f.saidAt(words), 0);

    // Back on the sofa for longer: the robot comes after 30 minutes, not before.
    f.sit("Sofa Seat 3");
    const Millis sat = f.now();
    f.run(25 * kMinute);
    EXPECT_EQ(f.saidAt(words), 0);
    ASSERT_TRUE(f.session().runUntil([&] { return f.saidAt(words) != 0; }, 15 * kMinute));
    EXPECT_GE(f.saidAt(words), sat + 30 * kMinute - 10 * kSecond);
    EXPECT_TRUE(f.robotAt(QStringLiteral("Living Room Sofa Area")));
}
