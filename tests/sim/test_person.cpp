#include "core/store/sensor.h"
#include "simfixture.h"

#include <gtest/gtest.h>

using namespace ts;
using namespace ts::sim;

namespace {

struct PersonTest : test::SimFixture, testing::Test
{
    using Posture = SimPerson::Posture;
    bool runUntilPosture(Posture p, Millis limit = 60 * kSecond)
    {
        return runner->runWhile([&] { return world->person().posture() != p; }, limit);
    }
    QList<int> pressedSensors() const
    {
        QList<int> on;
        for (const HouseSensor& s : house.sensors)
            if (s.type == QLatin1String("pressure") && store->value(s.id).value_or(0) != 0)
                on.append(s.id);
        return on;
    }
};

} // namespace

TEST_F(PersonTest, SittingDownPressesTheSeatAndStandingUpReleasesIt)
{
    EXPECT_TRUE(pressedSensors().isEmpty());
    ASSERT_TRUE(world->apply(event(ScriptEvent::Action::Sit, 51))); // Sofa Seat 1
    EXPECT_EQ(world->person().posture(), Posture::Walking);
    ASSERT_TRUE(runUntilPosture(Posture::Sitting));
    runFor(kSecond);
    EXPECT_EQ(pressedSensors(), QList<int>{16}); // Sofa Seatplace 1, and no other
    EXPECT_EQ(store->value(sensorid::kPersonPlace), 51.0);
    EXPECT_EQ(store->value(sensorid::kPersonRoom), 2.0);

    ASSERT_TRUE(world->apply(event(ScriptEvent::Action::Stand)));
    runFor(kSecond);
    EXPECT_TRUE(pressedSensors().isEmpty());
    const auto sat = store->valueAt(16, clock.now() - 2 * kSecond);
    EXPECT_EQ(sat, 1.0); // the log has it too
}

TEST_F(PersonTest, LyingOnTheBedPressesTheBedContact)
{
    ASSERT_TRUE(world->apply(event(ScriptEvent::Action::Lie, 57)));
    ASSERT_TRUE(runUntilPosture(Posture::Lying));
    runFor(kSecond);
    EXPECT_EQ(pressedSensors(), QList<int>{37});
    EXPECT_EQ(store->value(sensorid::kPersonRoom), 12.0);
    ASSERT_TRUE(world->apply(event(ScriptEvent::Action::Walk, 7))); // gets up and goes
    runFor(kSecond);
    EXPECT_TRUE(pressedSensors().isEmpty());
}

TEST_F(PersonTest, WalkingPastTheSeatsPressesNothing)
{
    ASSERT_TRUE(world->person().dragTo({3.3, 2.0}));
    ASSERT_TRUE(world->person().walkTo({5.6, 0.8}));
    bool everPressed = false;
    runner->runWhile(
        [&] {
            everPressed = everPressed || !pressedSensors().isEmpty();
            return world->person().walking();
        },
        60 * kSecond);
    EXPECT_FALSE(everPressed);
    EXPECT_LT(test::distance(world->person().position(), {5.6, 0.8}), 0.05);
}

TEST_F(PersonTest, WalksAroundFurnitureAndThroughDoors)
{
    ASSERT_TRUE(world->apply(event(ScriptEvent::Action::Walk, 43))); // living room -> bathroom door
    QList<QPointF> visited;
    ASSERT_TRUE(runner->runWhile(
        [&] {
            visited.append(world->person().position());
            return world->person().walking();
        },
        120 * kSecond));
    EXPECT_LT(test::distance(world->person().position(), placePoint(43)), 0.05);
    EXPECT_EQ(store->value(sensorid::kPersonPlace), 43.0);
    EXPECT_EQ(store->value(sensorid::kPersonRoom), 27.0);
    for (const QPointF& p : visited)
        EXPECT_GT(world->map().wallDistance(p), 0.05) << p.x() << "," << p.y();
}

TEST_F(PersonTest, CanBeDraggedButNotIntoAWall)
{
    EXPECT_TRUE(world->person().dragTo({0.5, 0.5}));
    EXPECT_FALSE(world->person().dragTo({-1.6, 2.0})); // inside the hall wall
    EXPECT_LT(test::distance(world->person().position(), {0.5, 0.5}), 1e-3);
    runFor(kSecond);
    EXPECT_EQ(store->value(sensorid::kPersonRoom), 25.0);
}

TEST_F(PersonTest, AClickOnASeatSitsThePersonDown)
{
    const HousePlace* chair = house.place(55);
    ASSERT_TRUE(world->click({chair->x, chair->y}));
    ASSERT_TRUE(runUntilPosture(Posture::Sitting));
    runFor(kSecond);
    EXPECT_EQ(pressedSensors(), QList<int>{20});
}

TEST_F(PersonTest, AnUnreachableSpotIsRefusedAndNothingChanges)
{
    const QPointF before = world->person().position();
    const Status s = world->person().walkTo({20.0, 20.0});
    EXPECT_FALSE(s);
    EXPECT_FALSE(s.error().isEmpty());
    EXPECT_EQ(world->person().posture(), Posture::Standing);
    EXPECT_EQ(world->person().position(), before);
}

TEST_F(PersonTest, DroppedOnTheSofaTheySitDown)
{
    const HousePlace* seat = house.place(53);
    ASSERT_TRUE(world->dragPerson({seat->x - 0.1, seat->y + 0.1}));
    runFor(kSecond);
    EXPECT_TRUE(pressedSensors().isEmpty()); // held over it, not yet sitting
    world->dropPerson();
    EXPECT_EQ(world->person().posture(), Posture::Sitting);
    EXPECT_EQ(pressedSensors(), QList<int>{18});
    EXPECT_EQ(store->value(sensorid::kPersonPlace), 53.0);
    ASSERT_TRUE(world->dragPerson({1.0, 0.0}));
    world->dropPerson();
    EXPECT_EQ(world->person().posture(), Posture::Standing);
    EXPECT_TRUE(pressedSensors().isEmpty());
}

namespace {

// In a real home (docs/mqtt.md) the person is not simulated: the seats and the person's room are the
// house's own sensors, whatever the simulated body does, and the drawing lights the seats they press.
struct RealHomePersonTest : test::SimFixture, testing::Test
{
    static sim::SimOptions realHome()
    {
        sim::SimOptions o;
        o.simulatePerson = false;
        return o;
    }
    RealHomePersonTest() : SimFixture(realHome()) {}
};

} // namespace

TEST_F(RealHomePersonTest, TheSimulatedPersonPressesNothingAndSeatsFollowTheirSensors)
{
    ASSERT_TRUE(store->set(sensorid::kPersonRoom, 10).ok()); // the real house says: the kitchen
    ASSERT_TRUE(world->apply(event(ScriptEvent::Action::Sit, 51)));
    runFor(30 * kSecond);
    EXPECT_EQ(store->value(16), 0.0);
    EXPECT_EQ(store->value(sensorid::kPersonRoom), 10.0);
    EXPECT_FALSE(world->pressed(15));
    ASSERT_TRUE(store->set(15, 1).ok()); // the real Sofa Seatplace 0 is pressed
    EXPECT_TRUE(world->pressed(15));
}
