// The robot's arm and tray for objects through the scripted robot (the simulated one shares the same
// Manipulator; tests/sim checks it there): plausible times, plain reasons, the person's hand-overs.
#include "core/house/houseobjects.h"
#include "core/scenario/scriptedworld.h"
#include "support/testdb.h"

#include <gtest/gtest.h>

namespace ts {
namespace {

constexpr int kCup = 120, kPlate = 121, kGlass = 122, kPills = 123, kMeal = 126;
constexpr int kWorktop = 46, kTable = 15, kInKitchen = 40;

struct ManipulationTest : testing::Test
{
    void advance(Millis dt)
    {
        for (Millis t = 0; t < dt; t += ScriptedWorld::kStep) {
            fx.clock.advance(ScriptedWorld::kStep);
            world.step(ScriptedWorld::kStep);
        }
    }
    /// Drives to the place and waits until there.
    void driveTo(int place)
    {
        const quint64 id = world.robot().start(RobotCommand::moveTo(place));
        for (int i = 0; i < 2000 && !world.robot().status(id).finished(); ++i)
            advance(ScriptedWorld::kStep);
        ASSERT_EQ(world.robot().status(id).state, CommandStatus::State::Succeeded);
    }
    CommandStatus runToEnd(quint64 id, Millis limit = 10 * kMinute)
    {
        for (Millis t = 0; t < limit && !world.robot().status(id).finished(); t += ScriptedWorld::kStep)
            advance(ScriptedWorld::kStep);
        return world.robot().status(id);
    }
    quint64 start(RobotCommand::Kind k, int object)
    {
        return world.robot().start(RobotCommand::handle(k, object));
    }
    double value(int id) const { return fx.store->value(id).value_or(-99); }
    ScriptEvent walk(int place)
    {
        ScriptEvent e;
        e.action = ScriptEvent::Action::Walk;
        e.placeId = place;
        e.source = QStringLiteral("test");
        return e;
    }

    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    ScriptedWorld world{*fx.store, fx.house, fx.clock};
};

TEST_F(ManipulationTest, GraspTakesSixSecondsAndPutsTheObjectOnTheTray)
{
    driveTo(kWorktop);
    const Millis t0 = fx.clock.now();
    const quint64 id = start(RobotCommand::Kind::Grasp, kCup);
    advance(Manipulator::kGraspTime - 200);
    EXPECT_EQ(world.robot().status(id).state, CommandStatus::State::Running);
    EXPECT_EQ(runToEnd(id).state, CommandStatus::State::Succeeded);
    EXPECT_LE(fx.clock.now() - t0, Manipulator::kGraspTime + ScriptedWorld::kStep);
    EXPECT_EQ(value(kCup), houseobjects::kOnTray);
    EXPECT_EQ(value(sensorid::kTrayFull), 1.0);
}

TEST_F(ManipulationTest, GraspFailsAtOnceWithAPlainReason)
{
    CommandStatus s = runToEnd(start(RobotCommand::Kind::Grasp, kCup));
    EXPECT_EQ(s.state, CommandStatus::State::Failed);
    EXPECT_EQ(s.reason, QStringLiteral("the cup is not here: it is at the Kitchen worktop"));
    driveTo(kInKitchen);
    s = runToEnd(start(RobotCommand::Kind::Grasp, kMeal));
    EXPECT_EQ(s.reason, QStringLiteral("my arm cannot pick up the meal"));
    driveTo(kWorktop);
    ASSERT_EQ(runToEnd(start(RobotCommand::Kind::Grasp, kCup)).state, CommandStatus::State::Succeeded);
    ASSERT_EQ(runToEnd(start(RobotCommand::Kind::Grasp, kGlass)).state, CommandStatus::State::Succeeded);
    ASSERT_TRUE(world.scriptedRobot().arm().putDown(kPlate, kWorktop)); // a third thing beside them
    s = runToEnd(start(RobotCommand::Kind::Grasp, kPlate));
    EXPECT_EQ(s.reason, QStringLiteral("my tray is full"));
    EXPECT_EQ(runToEnd(world.robot().start(RobotCommand::handle(RobotCommand::Kind::Grasp, 999))).reason,
              QStringLiteral("there is no such object in the house"));
}

TEST_F(ManipulationTest, TheObjectTakenAwayMeanwhileFailsTheGrasp)
{
    driveTo(kWorktop);
    const quint64 id = start(RobotCommand::Kind::Grasp, kCup);
    advance(2000);
    ASSERT_TRUE(world.scriptedRobot().arm().pickUp(kCup));
    const CommandStatus s = runToEnd(id);
    EXPECT_EQ(s.state, CommandStatus::State::Failed);
    EXPECT_EQ(s.reason, QStringLiteral("the cup is not here: you have it"));
}

TEST_F(ManipulationTest, PutLeavesTheObjectAtTheRobotsPlace)
{
    driveTo(kWorktop);
    ASSERT_EQ(runToEnd(start(RobotCommand::Kind::Grasp, kCup)).state, CommandStatus::State::Succeeded);
    EXPECT_EQ(runToEnd(start(RobotCommand::Kind::Put, kGlass)).reason,
              QStringLiteral("the glass of water is not on my tray"));
    driveTo(kTable);
    const Millis t0 = fx.clock.now();
    EXPECT_EQ(runToEnd(start(RobotCommand::Kind::Put, kCup)).state, CommandStatus::State::Succeeded);
    EXPECT_GE(fx.clock.now() - t0, Manipulator::kPutTime);
    EXPECT_EQ(value(kCup), double(kTable));
    EXPECT_EQ(value(sensorid::kTrayFull), 0.0);
}

TEST_F(ManipulationTest, OfferWaitsUntilThePersonTakesIt)
{
    driveTo(kWorktop);
    ASSERT_EQ(runToEnd(start(RobotCommand::Kind::Grasp, kCup)).state, CommandStatus::State::Succeeded);
    ASSERT_TRUE(world.apply(walk(kTable))); // the person is far away, in the dining room
    const quint64 id = start(RobotCommand::Kind::HandOver, kCup);
    advance(kSecond);
    EXPECT_EQ(value(sensorid::kTrayRaised), 1.0);
    EXPECT_EQ(fx.store->find(sensorid::kRobotSpeaking)->text, QStringLiteral("Here is the cup."));
    advance(20 * kSecond);
    EXPECT_EQ(world.robot().status(id).state, CommandStatus::State::Running);
    ASSERT_TRUE(world.apply(walk(kWorktop))); // she comes over
    EXPECT_EQ(runToEnd(id).state, CommandStatus::State::Succeeded);
    EXPECT_EQ(value(kCup), houseobjects::kWithPerson);
    EXPECT_EQ(value(sensorid::kTrayRaised), 0.0);
}

TEST_F(ManipulationTest, OfferTimesOutWhenNobodyComes)
{
    driveTo(kWorktop);
    ASSERT_EQ(runToEnd(start(RobotCommand::Kind::Grasp, kCup)).state, CommandStatus::State::Succeeded);
    ASSERT_TRUE(world.apply(walk(kTable)));
    RobotCommand offer = RobotCommand::handle(RobotCommand::Kind::HandOver, kCup);
    offer.timeout = 30 * kSecond;
    const CommandStatus s = runToEnd(world.robot().start(offer));
    EXPECT_EQ(s.state, CommandStatus::State::Failed);
    EXPECT_EQ(s.reason, QStringLiteral("you did not take the cup"));
    EXPECT_EQ(value(kCup), houseobjects::kOnTray);
}

TEST_F(ManipulationTest, ReceiveWaitsForThePersonToPutTheMealOnTheTray)
{
    ASSERT_TRUE(world.apply(walk(kInKitchen)));
    driveTo(kInKitchen);
    const quint64 id = start(RobotCommand::Kind::Receive, kMeal);
    EXPECT_EQ(runToEnd(id).state, CommandStatus::State::Succeeded);
    EXPECT_EQ(value(kMeal), houseobjects::kOnTray);
    // Nobody near: nobody puts the pills box on the tray.
    RobotCommand receive = RobotCommand::handle(RobotCommand::Kind::Receive, kPills);
    receive.timeout = 20 * kSecond;
    ASSERT_TRUE(world.apply(walk(kTable)));
    EXPECT_EQ(runToEnd(world.robot().start(receive)).reason,
              QStringLiteral("nobody put the pills box on my tray"));
}

TEST_F(ManipulationTest, ScriptsPickUpAndPutDownObjects)
{
    auto script = script::parse(QByteArray(R"({"format":"teachshow-script","version":1,"events":[
        {"at":"08:00:01","do":"pick_up","object":"cup"},
        {"at":"08:00:02","do":"put_down","object":"cup","place":"Dining Room Table"}]})"),
                                QStringLiteral("s.json"), fx.house);
    ASSERT_TRUE(script) << script.error().toStdString();
    const QList<ScriptEvent> events = script->expand(fx.clock.now(), fx.clock.now() + kMinute);
    ASSERT_EQ(events.size(), 2);
    ASSERT_TRUE(world.apply(events[0]));
    EXPECT_EQ(value(kCup), houseobjects::kWithPerson);
    ASSERT_TRUE(world.apply(events[1]));
    EXPECT_EQ(value(kCup), double(kTable));
    auto bad = script::parse(QByteArray(R"({"format":"teachshow-script","version":1,"events":[
        {"at":"08:00","do":"pick_up","object":"teapot"}]})"),
                             QStringLiteral("s.json"), fx.house);
    ASSERT_FALSE(bad);
    EXPECT_TRUE(bad.error().contains(QStringLiteral("events[0].object: there is no object \"teapot\"")))
        << bad.error().toStdString();
}

} // namespace
} // namespace ts
