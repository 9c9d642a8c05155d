#include "simfixture.h"

#include <gtest/gtest.h>

using namespace ts;
using namespace ts::sim;

namespace {

struct ApplianceTest : test::SimFixture, testing::Test
{
    QHash<int, double> values() const
    {
        QHash<int, double> v;
        for (const SensorState& s : store->all())
            v.insert(s.id, s.value);
        return v;
    }
};

} // namespace

TEST_F(ApplianceTest, AClickOnEachApplianceTogglesItsSensorAndNoOther)
{
    // Out of the way of every sensor, so the click finds the device and not them.
    ASSERT_TRUE(world->person().dragTo({1.0, -1.0}));
    world->simRobot().teleport({2.0, -1.0}, 0);
    runFor(kSecond);
    int checked = 0;
    for (const Device& d : world->appliances().devices()) {
        if (d.momentary)
            continue;
        const QHash<int, double> before = values();
        ASSERT_TRUE(world->click(d.at)) << d.name.toStdString();
        QHash<int, double> after = values();
        EXPECT_EQ(after.value(d.sensorId), 1.0 - before.value(d.sensorId)) << d.name.toStdString();
        after.insert(d.sensorId, before.value(d.sensorId));
        EXPECT_EQ(after, before) << "another sensor changed when clicking " << d.name.toStdString();
        ASSERT_TRUE(world->click(d.at));
        EXPECT_EQ(store->value(d.sensorId), before.value(d.sensorId)) << d.name.toStdString();
        ++checked;
    }
    EXPECT_GE(checked, 50);
}

TEST_F(ApplianceTest, TheDoorbellRingsForItsPulseThenFallsBack)
{
    const HouseSensor* bell = house.sensor(59);
    ASSERT_NE(bell, nullptr);
    const Millis t0 = clock.now();
    ASSERT_TRUE(world->click({bell->x, bell->y}));
    EXPECT_EQ(store->value(59), 1.0);
    runFor(1500);
    EXPECT_EQ(store->value(59), 1.0);
    runFor(1000);
    EXPECT_EQ(store->value(59), 0.0);
    EXPECT_NEAR(static_cast<double>(store->find(59)->changedAt - t0), 2000.0, 40.0);
    EXPECT_TRUE(store->hadValueWithin(59, 1, 10 * kSecond));
}

TEST_F(ApplianceTest, TheFlushRunsForEightSeconds)
{
    ASSERT_TRUE(world->apply(event(ScriptEvent::Action::Press, 14)));
    runFor(7 * kSecond);
    EXPECT_EQ(store->value(14), 1.0);
    runFor(2 * kSecond);
    EXPECT_EQ(store->value(14), 0.0);
}

TEST_F(ApplianceTest, AClickOnADoorwayOpensItsDoor)
{
    const HouseDoor* front = nullptr;
    for (const HouseDoor& d : house.doors)
        if (d.sensorId == 60)
            front = &d;
    ASSERT_NE(front, nullptr);
    const QPointF middle = (front->from + front->to) / 2 + QPointF(0.05, 0);
    ASSERT_TRUE(world->click(middle));
    EXPECT_EQ(store->value(60), 1.0);
    const Hit hit = world->hitTest(middle);
    EXPECT_EQ(hit.kind, Hit::Kind::Device);
    EXPECT_TRUE(hit.label.contains(QStringLiteral("Open"))) << hit.label.toStdString();
}

TEST_F(ApplianceTest, HitTestNamesWhatIsThere)
{
    EXPECT_EQ(world->hitTest(world->simRobot().position()).kind, Hit::Kind::Robot);
    EXPECT_EQ(world->hitTest(world->person().position()).kind, Hit::Kind::Person);
    const HousePlace* seat = house.place(52);
    const Hit s = world->hitTest({seat->x, seat->y});
    EXPECT_EQ(s.kind, Hit::Kind::Seat);
    EXPECT_EQ(s.sensorId, 17);
    EXPECT_EQ(s.placeId, 52);
    EXPECT_EQ(world->hitTest({1.0, -1.0}).kind, Hit::Kind::Nothing);
    EXPECT_FALSE(world->click({1.0, -1.0}));
}

TEST_F(ApplianceTest, ScriptSetsAppliancesButNotWhatTheSimulationDrives)
{
    ScriptEvent on = event(ScriptEvent::Action::Set, 54, 1); // microwave
    ASSERT_TRUE(world->apply(on));
    EXPECT_EQ(store->value(54), 1.0);
    EXPECT_EQ(world->appliances().device(54)->value, 1.0);
    const Status s = world->apply(event(ScriptEvent::Action::Set, 16, 1)); // a sofa seat
    EXPECT_FALSE(s);
    EXPECT_EQ(store->value(16), 0.0);
}
