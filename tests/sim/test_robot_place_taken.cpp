// The person stands on the place the robot is sent to: the robot stops beside them and faces them,
// instead of pushing against them until its time runs out (found by the engine's "turn off the TV"
// behaviour, sent to the Hall Entrance where the person had walked).
#include "simfixture.h"

#include <gtest/gtest.h>

using namespace ts;
using namespace ts::sim;

namespace {

struct PlaceTakenTest : test::SimFixture, testing::Test
{
};

} // namespace

TEST_F(PlaceTakenTest, RobotWaitsBesideThePersonStandingOnItsPlace)
{
    const QPointF hallEntrance = placePoint(6);
    ASSERT_TRUE(world->person().dragTo(hallEntrance));
    const quint64 id = world->robot().start(RobotCommand::moveTo(6));
    const CommandStatus st = runCommand(id);
    ASSERT_EQ(st.state, CommandStatus::State::Succeeded) << st.reason.toStdString();
    const QPointF at = world->simRobot().position();
    const double apart = test::distance(at, world->person().position());
    EXPECT_GT(apart, 0.5); // not on top of them
    EXPECT_LT(apart, 1.6); // but beside them
    const double towards =
        std::atan2(world->person().position().y() - at.y(), world->person().position().x() - at.x());
    EXPECT_NEAR(std::remainder(world->simRobot().heading() - towards, 2 * M_PI), 0.0, 0.2);
}

TEST_F(PlaceTakenTest, WhenThePlaceIsFreeTheRobotGoesRightThere)
{
    ASSERT_TRUE(world->person().dragTo(placePoint(14))); // the person is elsewhere
    const quint64 id = world->robot().start(RobotCommand::moveTo(6));
    const CommandStatus st = runCommand(id);
    ASSERT_EQ(st.state, CommandStatus::State::Succeeded) << st.reason.toStdString();
    EXPECT_LT(test::distance(world->simRobot().position(), placePoint(6)), 0.15);
}
