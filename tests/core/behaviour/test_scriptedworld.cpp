// The scripted robot's plausible durations and sensors, and the scripted world's person and seats
// (the runtime that steps them is tested in tests/core/runtime).
#include "core/scenario/scriptedworld.h"
#include "support/testdb.h"

#include <gtest/gtest.h>

namespace ts {
namespace {

struct ScriptedWorldTest : testing::Test
{
    void advance(Millis dt)
    {
        for (Millis t = 0; t < dt; t += ScriptedWorld::kStep) {
            fx.clock.advance(ScriptedWorld::kStep);
            world.step(ScriptedWorld::kStep);
        }
    }
    double value(int id) const { return fx.store->value(id).value_or(-1); }
    ScriptEvent event(ScriptEvent::Action a, int place = 0, int sensor = 0, double v = 0)
    {
        ScriptEvent e;
        e.action = a;
        e.placeId = place;
        e.sensorId = sensor;
        e.value = v;
        e.at = fx.clock.now();
        e.source = QStringLiteral("test");
        return e;
    }

    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    ScriptedWorld world{*fx.store, fx.house, fx.clock};
};

TEST_F(ScriptedWorldTest, RobotDrivesAtHalfAMetrePerSecondAndReportsItsPlace)
{
    EXPECT_EQ(value(sensorid::kRobotPlace), 5.0) << "starts at the charging station";
    // Charging station (-0.5, 1.8) to Hall Entrance (-0.53, -0.01): 1.81 m, 3.62 s.
    const quint64 id = world.robot().start(RobotCommand::moveTo(6));
    EXPECT_EQ(value(sensorid::kRobotMoving), 1.0);
    EXPECT_EQ(value(sensorid::kRobotPlace), 0.0);
    advance(3600);
    EXPECT_EQ(world.robot().status(id).state, CommandStatus::State::Running);
    advance(100);
    EXPECT_EQ(world.robot().status(id).state, CommandStatus::State::Succeeded);
    EXPECT_EQ(value(sensorid::kRobotPlace), 6.0);
    EXPECT_EQ(value(sensorid::kRobotRoom), 25.0);
    EXPECT_EQ(value(sensorid::kRobotMoving), 0.0);
}

TEST_F(ScriptedWorldTest, SpeechAndTrayTakeTheirTime)
{
    const quint64 say = world.robot().start(RobotCommand::say(QStringLiteral("one two three")));
    EXPECT_EQ(value(sensorid::kRobotSpeaking), 1.0);
    EXPECT_EQ(fx.store->find(sensorid::kRobotSpeaking)->text, QStringLiteral("one two three"));
    const quint64 tray = world.robot().start(RobotCommand::tray(true));
    advance(2100);
    EXPECT_FALSE(world.robot().status(say).finished());
    advance(100);
    EXPECT_EQ(world.robot().status(say).state, CommandStatus::State::Succeeded) << "3 words: 2.2 s";
    EXPECT_EQ(value(sensorid::kRobotSpeaking), 0.0);
    EXPECT_EQ(value(sensorid::kTrayRaised), 0.0);
    advance(1800);
    EXPECT_EQ(world.robot().status(tray).state, CommandStatus::State::Succeeded);
    EXPECT_EQ(value(sensorid::kTrayRaised), 1.0);
}

TEST_F(ScriptedWorldTest, UnreachableAndInvalidPlacesFailWithAReason)
{
    const quint64 seat = world.robot().start(RobotCommand::moveTo(50));
    EXPECT_EQ(world.robot().status(seat).state, CommandStatus::State::Failed);
    world.scriptedRobot().setUnreachable(42, true);
    const quint64 door = world.robot().start(RobotCommand::moveTo(42));
    EXPECT_EQ(world.robot().status(door).reason,
              QStringLiteral("the Front door cannot be reached: the way is blocked"));
    RobotCommand slow = RobotCommand::moveTo(44);
    slow.timeout = 2 * kSecond;
    const quint64 bedroom = world.robot().start(slow);
    advance(2100);
    EXPECT_EQ(world.robot().status(bedroom).state, CommandStatus::State::Failed);
    EXPECT_TRUE(world.robot().status(bedroom).reason.contains(QStringLiteral("gave up")));
}

TEST_F(ScriptedWorldTest, SittingPressesTheNearestSeatAndStandingReleasesIt)
{
    ASSERT_TRUE(world.apply(event(ScriptEvent::Action::Sit, 50)).ok());
    EXPECT_EQ(value(15), 1.0);
    EXPECT_EQ(value(sensorid::kPersonPlace), 50.0);
    EXPECT_EQ(value(sensorid::kPersonRoom), 2.0);
    ASSERT_TRUE(world.apply(event(ScriptEvent::Action::Walk, 7)).ok());
    EXPECT_EQ(value(15), 0.0) << "walking away stands up first";
    EXPECT_EQ(value(sensorid::kPersonRoom), 25.0);
    ASSERT_TRUE(world.apply(event(ScriptEvent::Action::Lie, 57)).ok());
    EXPECT_EQ(value(37), 1.0);
    ASSERT_TRUE(world.apply(event(ScriptEvent::Action::Stand)).ok());
    EXPECT_EQ(value(37), 0.0);
    ASSERT_TRUE(world.apply(event(ScriptEvent::Action::Press, 0, 59)).ok());
    EXPECT_EQ(value(59), 1.0);
    advance(2000);
    EXPECT_EQ(value(59), 0.0) << "the doorbell's pulse is 2 s";
    ASSERT_TRUE(world.apply(event(ScriptEvent::Action::Tray, 0, 0, 1)).ok());
    EXPECT_EQ(value(sensorid::kTrayFull), 1.0);
}

} // namespace
} // namespace ts
