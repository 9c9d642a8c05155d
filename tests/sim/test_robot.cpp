#include "core/store/sensor.h"
#include "simfixture.h"

#include <gtest/gtest.h>

using namespace ts;
using namespace ts::sim;

namespace {

struct RobotTest : test::SimFixture, testing::Test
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
    EXPECT_EQ(store->value(sensorid::kRobotPlace), 0.0); // on its way, at no place
    EXPECT_LE(world->simRobot().speed(), 0.5 + 1e-3);
    const CommandStatus st = runCommand(id);
    ASSERT_EQ(st.state, CommandStatus::State::Succeeded) << st.reason.toStdString();
    const double seconds = (clock.now() - t0) / 1000.0;
    EXPECT_GT(seconds, 8.0 / 0.5); // more than 8 m of path at no more than 0.5 m/s
    EXPECT_LT(seconds, 60.0);
    EXPECT_EQ(store->value(sensorid::kRobotPlace), 44.0);
    EXPECT_EQ(store->value(sensorid::kRobotRoom), 12.0);
    EXPECT_EQ(store->value(sensorid::kRobotMoving), 0.0);
    EXPECT_NEAR(std::remainder(world->simRobot().heading() - 0.0, 2 * M_PI), 0.0,
                0.05); // the place's orientation
}

TEST_F(RobotTest, GoesAroundThePersonStandingInTheWay)
{
    // The person stands in the wide opening between the dining and the living room, right on the
    // straight line from the dining table to the sofa area.
    ASSERT_TRUE(world->person().dragTo({3.0, 1.1}));
    world->simRobot().teleport(placePoint(15), 0);
    const quint64 id = world->robot().start(RobotCommand::moveTo(14));
    double closest = 1e9;
    runner->runWhile(
        [&] {
            closest =
                std::min(closest, test::distance(world->simRobot().position(), world->person().position()));
            return !world->robot().status(id).finished();
        },
        120 * kSecond);
    const CommandStatus st = world->robot().status(id);
    ASSERT_EQ(st.state, CommandStatus::State::Succeeded) << st.reason.toStdString();
    EXPECT_GE(closest, world->simRobot().radius() + world->person().radius()); // never touched them
    EXPECT_LT(test::distance(world->simRobot().position(), placePoint(14)), 0.15);
}

TEST_F(RobotTest, WaitsForThePersonInTheOnlyDoorwayThenGoesOn)
{
    world->simRobot().teleport(placePoint(7), M_PI);    // kitchen entrance, outside the kitchen door
    ASSERT_TRUE(world->person().dragTo({-1.6, -1.95})); // in the kitchen doorway
    const quint64 id = world->robot().start(RobotCommand::moveTo(40));
    runFor(10 * kSecond);
    EXPECT_EQ(world->robot().status(id).state, CommandStatus::State::Running);
    EXPECT_TRUE(world->simRobot().activity().contains(QStringLiteral("blocked")))
        << world->simRobot().activity().toStdString();
    EXPECT_GT(world->simRobot().position().x(), -1.6); // still outside the kitchen
    // The person steps into the dining room, out of the way.
    ASSERT_TRUE(world->person().dragTo({0.5, 0.5}));
    const CommandStatus st = runCommand(id);
    EXPECT_EQ(st.state, CommandStatus::State::Succeeded) << st.reason.toStdString();
}

TEST_F(RobotTest, FailsWithAReasonWhenThePersonNeverMoves)
{
    world->simRobot().teleport(placePoint(7), M_PI);
    ASSERT_TRUE(world->person().dragTo({-1.6, -1.95}));
    RobotCommand c = RobotCommand::moveTo(40);
    c.timeout = 20 * kSecond;
    const CommandStatus st = runCommand(world->robot().start(c));
    EXPECT_EQ(st.state, CommandStatus::State::Failed);
    EXPECT_TRUE(st.reason.contains(QStringLiteral("Kitchen, middle"))) << st.reason.toStdString();
    EXPECT_TRUE(st.reason.contains(QStringLiteral("blocked"))) << st.reason.toStdString();
}

TEST_F(RobotTest, RefusesPlacesItCannotUse)
{
    CommandStatus st = runCommand(world->robot().start(RobotCommand::moveTo(50))); // a sofa seat
    EXPECT_EQ(st.state, CommandStatus::State::Failed);
    EXPECT_TRUE(st.reason.contains(QStringLiteral("Sofa, seat 1"))) << st.reason.toStdString();
    st = runCommand(world->robot().start(RobotCommand::moveTo(999)));
    EXPECT_EQ(st.state, CommandStatus::State::Failed);
    EXPECT_FALSE(st.reason.isEmpty());
}

TEST_F(RobotTest, ComesToThePersonAndFacesThem)
{
    ASSERT_TRUE(world->person().dragTo({4.0, -2.0})); // in the bedroom
    const CommandStatus st = runCommand(world->robot().start(RobotCommand::moveToPerson()));
    ASSERT_EQ(st.state, CommandStatus::State::Succeeded) << st.reason.toStdString();
    const QPointF r = world->simRobot().position(), p = world->person().position();
    EXPECT_NEAR(test::distance(r, p), world->simRobot().config().comfortDistance, 0.2);
    const double towards = std::atan2(p.y() - r.y(), p.x() - r.x());
    EXPECT_NEAR(std::remainder(world->simRobot().heading() - towards, 2 * M_PI), 0.0, 0.06);
    EXPECT_EQ(store->value(sensorid::kRobotRoom), 12.0);
}

TEST_F(RobotTest, ANewMovementCancelsTheRunningOne)
{
    const quint64 first = world->robot().start(RobotCommand::moveTo(44));
    runFor(2 * kSecond);
    const quint64 second = world->robot().start(RobotCommand::moveTo(15));
    EXPECT_EQ(world->robot().status(first).state, CommandStatus::State::Cancelled);
    EXPECT_EQ(runCommand(second).state, CommandStatus::State::Succeeded);
    EXPECT_EQ(world->robot().status(12345).state, CommandStatus::State::Unknown);
}

TEST_F(RobotTest, TrayTakesSecondsAndIsASensor)
{
    const quint64 up = world->robot().start(RobotCommand::tray(true));
    runFor(2 * kSecond);
    EXPECT_EQ(world->robot().status(up).state, CommandStatus::State::Running);
    EXPECT_EQ(store->value(sensorid::kTrayRaised), 0.0);
    runFor(2 * kSecond);
    EXPECT_EQ(world->robot().status(up).state, CommandStatus::State::Succeeded);
    EXPECT_EQ(store->value(sensorid::kTrayRaised), 1.0);
    ASSERT_TRUE(world->apply(event(ScriptEvent::Action::Tray, 0, 1)));
    EXPECT_EQ(store->value(sensorid::kTrayFull), 1.0);
    const quint64 down = world->robot().start(RobotCommand::tray(false));
    runFor(100);
    EXPECT_EQ(store->value(sensorid::kTrayRaised), 0.0); // no longer up as soon as it starts down
    EXPECT_EQ(runCommand(down).state, CommandStatus::State::Succeeded);
}

TEST_F(RobotTest, SpeechLastsAsLongAsSayingIt)
{
    const Millis t0 = clock.now();
    const quint64 id =
        world->robot().start(RobotCommand::say(QStringLiteral("There is someone at the door")));
    runFor(kSecond);
    EXPECT_EQ(store->value(sensorid::kRobotSpeaking), 1.0);
    EXPECT_EQ(store->find(sensorid::kRobotSpeaking)->text, QStringLiteral("There is someone at the door"));
    EXPECT_EQ(world->simRobot().speech(), QStringLiteral("There is someone at the door"));
    EXPECT_EQ(runCommand(id).state, CommandStatus::State::Succeeded);
    EXPECT_NEAR(clock.now() - t0, 6 * 400 + 1000, 50); // six words
    EXPECT_EQ(store->value(sensorid::kRobotSpeaking), 0.0);
    EXPECT_EQ(runCommand(world->robot().start(RobotCommand::say(QStringLiteral("  ")))).state,
              CommandStatus::State::Failed);
}
