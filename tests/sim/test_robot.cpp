#include "simfixture.h"

#include "store/sensor.h"

#include <gtest/gtest.h>

using namespace ts;
using namespace ts::sim;

namespace {

struct RobotTest : test::SimFixture
    , testing::Test
{
};

} // namespace

TEST_F(RobotTest, ReachesEveryRobotPlaceFromEveryOther)
{
    QList<const HousePlace*> places;
    for (const HousePlace& p : house.places)
        if (p.robot)
            places.append(&p);
    ASSERT_GE(places.size(), 15);
    SimRobot& robot = world->simRobot();
    QStringList failures;
    for (const HousePlace* from : places) {
        for (const HousePlace* to : places) {
            if (from == to)
                continue;
            robot.teleport({from->x, from->y}, from->orientation * M_PI / 180);
            const quint64 id = robot.start(RobotCommand::moveTo(to->id));
            const CommandStatus st = runCommand(id);
            if (st.state != CommandStatus::State::Succeeded) {
                failures.append(QStringLiteral("%1 -> %2: %3").arg(from->name, to->name, st.reason));
                continue;
            }
            EXPECT_LT(test::distance(robot.position(), {to->x, to->y}), 0.15) << to->name.toStdString();
        }
    }
    EXPECT_TRUE(failures.isEmpty()) << failures.join(QLatin1Char('\n')).toStdString();
}

TEST_F(RobotTest, DrivesAtWalkingPaceAndReportsItsPlace)
{
    const Millis t0 = clock.now();
    const quint64 id = world->robot().start(RobotCommand::moveTo(44)); // charging station -> bedroom
    EXPECT_EQ(store->value(sensorid::kRobotMoving), 0.0);
    runFor(kSecond);
    EXPECT_EQ(store->value(sensorid::kRobotMoving), 1.0);
    EXPECT_LE(world->simRobot().speed(), 0.5 + 1e-3);
    const CommandStatus st = runCommand(id);
    ASSERT_EQ(st.state, CommandStatus::State::Succeeded) << st.reason.toStdString();
    const double seconds = (clock.now() - t0) / 1000.0;
    EXPECT_GT(seconds, 8.0 / 0.5); // more than 8 m of path at no more than 0.5 m/s
    EXPECT_LT(seconds, 60.0);
    EXPECT_EQ(store->value(sensorid::kRobotPlace), 44.0);
    EXPECT_EQ(store->value(sensorid::kRobotRoom), 12.0);
    EXPECT_EQ(store->value(sensorid::kRobotMoving), 0.0);
    EXPECT_NEAR(std::remainder(world->simRobot().heading() - 0.0, 2 * M_PI), 0.0, 0.05); // the place's orientation
}
