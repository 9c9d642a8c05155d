// The robot's screen beyond questions: a face (the original Care-O-bot 3.6's `expression`) and standing
// choices (its tablet's "action possibilities", `APoss`): offered and taken away by behaviours, chosen
// by the person (a script's `answer`), each choice setting its sensor; a question hides them while it
// is asked. And the files' words for both, with plain refusals.
#include "core/robot/scriptedrobot.h"
#include "scenariohelper.h"

#include <gtest/gtest.h>

namespace ts::test {
namespace {

// The doorbell offers "Answer the door" (the TV's sensor stands for its predicate) and "Not now"
// (the lamp's), with a surprised face; choosing "Answer the door" takes both away and smiles.
const char* kDoor = R"({"format": "teachshow-behaviours", "version": 1, "behaviours": [
    {"name": "Doorbell", "priority": 30,
     "conditions": [{"kind": "within", "within": "10s", "condition": {"kind": "sensor", "sensor": "Doorbell", "value": 1}}],
     "actions": [{"do": "face", "face": "surprised"},
                 {"do": "offer", "text": "Answer the door", "sensor": "TV"},
                 {"do": "offer", "text": "Not now", "sensor": "Living room lamp"},
                 {"do": "wait", "for": "30s"}]},
    {"name": "Answered", "priority": 40,
     "conditions": [{"kind": "sensor", "sensor": "TV", "value": 1}],
     "actions": [{"do": "set", "sensor": "TV", "value": 0},
                 {"do": "offer", "text": "Answer the door", "sensor": "TV", "show": false},
                 {"do": "offer", "text": "Not now", "sensor": "Living room lamp", "show": false},
                 {"do": "face", "face": "happy"}]}]})";

ScriptEvent event(ScriptEvent::Action a, Millis t, int sensor = 0, double value = 0)
{
    ScriptEvent e;
    e.action = a;
    e.at = t;
    e.sensorId = sensor;
    e.value = value;
    e.source = QStringLiteral("test");
    return e;
}

TEST(RobotScreen, StandingChoicesAreOfferedChosenAndTakenAway)
{
    ScenarioRun run(at("2026-12-14 10:00"));
    run.importBehaviours(kDoor);
    auto* robot = dynamic_cast<ScriptedRobot*>(&run.world->robot());
    ASSERT_NE(robot, nullptr);
    const Millis t0 = run.start;
    run.runFor(5 * kSecond, {event(ScriptEvent::Action::Press, t0 + 2 * kSecond, 59)});
    ASSERT_TRUE(robot->question().has_value()) << run.problems.join(QLatin1Char('\n')).toStdString();
    const RobotQuestion q = *robot->question();
    EXPECT_TRUE(q.text.isEmpty()); // no question: the choices themselves
    ASSERT_EQ(q.answers.size(), 2);
    EXPECT_EQ(q.answers.at(0).text, QStringLiteral("Answer the door"));
    EXPECT_EQ(q.answers.at(1).text, QStringLiteral("Not now"));
    EXPECT_EQ(robot->signalParts().face(), QStringLiteral("surprised"));
    EXPECT_EQ(
        run.entries(HistoryEntry::Event::Action, QStringLiteral("offer “Answer the door” on the screen"))
            .size(),
        1);

    // After the doorbell's 10 s, the person chooses the first: its sensor is set, and the answering
    // behaviour (higher) takes both away while the doorbell's still waits.
    run.runFor(15 * kSecond, {event(ScriptEvent::Action::Answer, t0 + 15 * kSecond, 0, 1)});
    EXPECT_FALSE(robot->question().has_value());
    EXPECT_EQ(robot->signalParts().face(), QStringLiteral("happy"));
    EXPECT_EQ(run.fx.store->value(49).value_or(-1), 0); // set back by "Answered"
    EXPECT_EQ(
        run.entries(HistoryEntry::Event::Action, QStringLiteral("take “Not now” off the screen")).size(), 1);
    EXPECT_TRUE(run.problems.isEmpty()) << run.problems.join(QLatin1Char('\n')).toStdString();
}

TEST(RobotScreen, AQuestionHidesTheChoicesUntilItIsAnswered)
{
    HouseFixture fx(at("2026-12-14 10:00"));
    ScriptedRobot robot(*fx.store, fx.house, fx.clock);
    robot.start(RobotCommand::offer({QStringLiteral("Shall we get a drink?"), 49}, true));
    RobotQuestion ask{QStringLiteral("Tea or coffee?"), {{QStringLiteral("Tea"), 64}}, 0};
    const quint64 id = robot.start(RobotCommand::ask(ask));
    ASSERT_TRUE(robot.question().has_value());
    EXPECT_EQ(robot.question()->text, QStringLiteral("Tea or coffee?"));
    ASSERT_TRUE(robot.answer(1).ok());
    EXPECT_EQ(robot.status(id).state, CommandStatus::State::Succeeded);
    EXPECT_EQ(fx.store->value(64).value_or(-1), 1);
    ASSERT_TRUE(robot.question().has_value());
    EXPECT_EQ(robot.question()->answers.first().text, QStringLiteral("Shall we get a drink?"));
    // Choosing a standing choice twice sets it twice; it stays until taken away. Too far: refused.
    ASSERT_TRUE(robot.answer(1).ok());
    EXPECT_EQ(fx.store->value(49).value_or(-1), 1);
    EXPECT_FALSE(robot.answer(2).ok());
    robot.start(RobotCommand::offer({QStringLiteral("Shall we get a drink?"), 49}, false));
    EXPECT_FALSE(robot.question().has_value());
}

TEST(RobotScreen, FacesAndChoicesInFilesAreCheckedInPlainWords)
{
    ScenarioRun run(at("2026-12-14 10:00"));
    auto bad = [&](const char* actions) {
        const QByteArray json = QByteArray(R"({"format": "teachshow-behaviours", "version": 1, "behaviours": [
            {"name": "B", "conditions": [{"kind": "sensor", "sensor": "TV", "value": 1}], "actions": [)") +
                                actions + "]}]}";
        auto n = run.index ? run.runtime->behaviours().importJson(json, QStringLiteral("b.json"))
                           : fail(QString());
        return n.ok() ? QString() : n.error();
    };
    EXPECT_TRUE(
        bad(R"({"do": "face", "face": "angry"})")
            .contains(QStringLiteral(".face: the screen can show basic, happy, sad, surprised, not “angry”")))
        << bad(R"({"do": "face", "face": "angry"})").toStdString();
    EXPECT_TRUE(
        bad(R"({"do": "offer", "sensor": "TV"})").contains(QStringLiteral(".text: the choice has no words")));
    EXPECT_TRUE(bad(R"({"do": "offer", "text": "Go", "sensor": "TV", "show": "no"})")
                    .contains(QStringLiteral(".show: true")));
    EXPECT_TRUE(bad(R"({"do": "offer", "text": "Go", "sensor": "No such thing"})")
                    .contains(QStringLiteral("No such thing")));
    EXPECT_TRUE(
        bad(R"({"do": "face", "face": "happy"}, {"do": "offer", "text": "Go", "sensor": "TV", "show": false})")
            .isEmpty());
}

} // namespace
} // namespace ts::test
