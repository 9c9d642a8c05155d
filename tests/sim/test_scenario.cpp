#include "core/scenario/script.h"
#include "core/store/sensor.h"
#include "simfixture.h"

#include <gtest/gtest.h>

using namespace ts;
using namespace ts::sim;

namespace {

struct ScenarioTest : test::SimFixture, testing::Test
{
};

const char* kMorning = R"({"format": "teachshow-script", "version": 1, "events": [
    {"at": "08:01", "do": "walk", "place": "Kitchen Worktop"},
    {"at": "08:02", "do": "set", "sensor": "Kettle", "value": "On"},
    {"at": "08:03", "do": "press", "sensor": "Doorbell"},
    {"at": "08:04", "do": "sit", "place": "Sofa Seat 2"},
    {"at": "08:05", "do": "tray", "value": "full"},
    {"at": "08:06", "do": "stand"},
    {"at": "08:06:30", "do": "walk", "to": [1.0, 0.5]}
]})";

} // namespace

TEST_F(ScenarioTest, AScriptDrivesThePersonAndTheHouse)
{
    auto script = script::parse(QByteArray(kMorning), QStringLiteral("morning.json"), house);
    ASSERT_TRUE(script) << script.error().toStdString();
    const Millis t0 = clock.now();
    runner->addEvents(script->expand(t0, t0 + kHour));

    runner->runUntil(t0 + 2 * kMinute - kSecond);
    EXPECT_EQ(store->value(sensorid::kPersonPlace), 46.0); // at the kitchen worktop
    EXPECT_EQ(store->value(sensorid::kPersonRoom), 10.0);
    runner->runUntil(t0 + 3 * kMinute + kSecond);
    EXPECT_EQ(store->value(51), 1.0);
    EXPECT_EQ(store->value(59), 1.0); // ringing
    runner->runUntil(t0 + 5 * kMinute - kSecond);
    EXPECT_EQ(store->value(59), 0.0); // and it stopped by itself
    EXPECT_EQ(store->value(17), 1.0); // sitting on sofa seat 2
    runner->runUntil(t0 + 5 * kMinute + kSecond);
    EXPECT_EQ(store->value(sensorid::kTrayFull), 1.0);
    runner->runUntil(t0 + 8 * kMinute);
    EXPECT_EQ(store->value(17), 0.0);
    EXPECT_LT(test::distance(world->person().position(), {1.0, 0.5}), 0.05);
    EXPECT_EQ(store->value(sensorid::kPersonRoom), 25.0);
    EXPECT_TRUE(runner->problems().isEmpty()) << runner->problems().join('\n').toStdString();
    // The changes are in the log at the script's times.
    EXPECT_EQ(store->valueAt(51, t0 + 2 * kMinute - 1), 0.0);
    EXPECT_EQ(store->valueAt(51, t0 + 2 * kMinute + 40), 1.0);
}

TEST_F(ScenarioTest, StepKeepsExactTimeWhateverTheCallerSteps)
{
    // The scenario runner steps by stepSize() (33 ms); the simulation still makes 30 steps a second.
    for (int i = 0; i < 3000; ++i) {
        clock.advance(world->stepSize());
        world->step(world->stepSize());
    }
    EXPECT_EQ(world->ticks(), 3000u * 33u * 30u / 1000u);
    world->step(1000);
    EXPECT_EQ(world->ticks(), 3000u * 33u * 30u / 1000u + 30u);
}

TEST_F(ScenarioTest, AnEventThatCannotBeDoneSaysWhy)
{
    ScriptEvent e = event(ScriptEvent::Action::Walk, 0);
    e.point = QPointF(-1.6, 1.5); // inside a wall
    const Status s = world->apply(e);
    EXPECT_FALSE(s);
    EXPECT_FALSE(s.error().isEmpty());
    EXPECT_EQ(world->person().posture(), SimPerson::Posture::Standing);
}
