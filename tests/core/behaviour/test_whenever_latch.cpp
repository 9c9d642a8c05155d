// "Whenever X happens" finishes what it started even when X was over in a moment: the event is
// latched (X-noticed), so a two-second doorbell ring or a microwave door opened and shut at once
// still brings the robot all the way (found by the Teach Me wizard's doorbell behaviour).
#include "scenariohelper.h"

#include <gtest/gtest.h>

using namespace ts;

TEST(WheneverLatch, AMomentaryEventStillRunsToTheEnd)
{
    test::ScenarioRun run(test::at("2026-12-14 14:00"));
    run.importBehaviours(R"({"format": "teachshow-behaviours", "version": 1, "user_behaviours": [
        {"template": "whenever", "name": "Door",
         "trigger": {"kind": "sensor", "sensor": "Doorbell", "value": "Ringing"},
         "actions": [{"do": "move_to", "place": "In the Hall"}, {"do": "say", "text": "I will see who it is"}]}]})");
    ScriptEvent ring;
    ring.action = ScriptEvent::Action::Press;
    ring.sensorId = 59; // rings for 2 seconds
    ring.at = test::at("2026-12-14 14:10");
    run.runFor(30 * kMinute, {ring});
    // The robot drove for much longer than the ring lasted, and still arrived and spoke, once.
    const auto said = run.entries(HistoryEntry::Event::Action, QStringLiteral("I will see who it is"));
    ASSERT_EQ(said.size(), 1);
    EXPECT_GT(said.first().at, test::at("2026-12-14 14:10:05"));
    EXPECT_EQ(run.entries(HistoryEntry::Event::Stopped, {}, QStringLiteral("Door")).size(), 0);
    EXPECT_EQ(run.entries(HistoryEntry::Event::Completed, {}, QStringLiteral("Door")).size(), 1);
    EXPECT_EQ(run.fx.store->value(sensorid::kRobotPlace), 41.0); // In the Hall
}
