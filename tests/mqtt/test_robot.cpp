// The robot over MQTT: commands out as JSON, answers back, time-outs, the simulated robot's commands
// mirrored, and messages to carers at QoS 1.
#include "core/behaviour/outbox.h"
#include "core/house/houseobjects.h"
#include "core/robot/scriptedrobot.h"
#include "core/util/faults.h"
#include "mqtt/carerchannel.h"
#include "mqtt/mqttworld.h"
#include "mqtttestpeer.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace ts::mqtt::test {
namespace {

using ts::test::TestBroker;

struct MqttRobotTest : testing::Test
{
    void SetUp() override
    {
        ASSERT_TRUE(broker.start()) << broker.why().toStdString();
        home = std::make_unique<Home>(broker);
        world = std::make_unique<MqttWorld>(*home->bridge, *home->f.store, home->f.house);
        ASSERT_TRUE(home->start());
        robot = std::make_unique<Peer>(broker, QStringLiteral("robot"),
                                       QStringList{QStringLiteral("teachshow/robot/command")});
    }
    /// The next command the robot receives.
    QJsonObject nextCommand()
    {
        EXPECT_TRUE(waitUntil([&] {
            robot->collect();
            return robot->all.size() > consumed;
        }));
        return robot->all.size() > consumed
                   ? QJsonDocument::fromJson(robot->all.at(consumed++).payload).object()
                   : QJsonObject{};
    }
    bool stepUntil(const std::function<bool()>& done)
    {
        return waitUntil([&] {
            world->step(50);
            return done();
        });
    }
    TestBroker broker;
    std::unique_ptr<Home> home;
    std::unique_ptr<MqttWorld> world;
    std::unique_ptr<Peer> robot;
    qsizetype consumed = 0;
};

TEST_F(MqttRobotTest, ACommandGoesOutAsJsonAndEndsWhenTheRobotSaysDone)
{
    const HousePlace* kitchen = home->f.house.place(7);
    ASSERT_NE(kitchen, nullptr);
    const quint64 id = world->robot().start(RobotCommand::moveTo(7));
    const QJsonObject command = nextCommand();
    EXPECT_EQ(command.value(QStringLiteral("id")).toInteger(), qint64(id));
    EXPECT_EQ(command.value(QStringLiteral("do")).toString(), QStringLiteral("move_to"));
    EXPECT_EQ(command.value(QStringLiteral("place")).toString(), kitchen->name);
    EXPECT_EQ(world->robot().status(id).state, CommandStatus::State::Running);
    EXPECT_EQ(home->value(sensorid::kRobotMoving), 1);

    robot->publish(QStringLiteral("teachshow/robot/status"),
                   QStringLiteral(R"({"id": %1, "state": "done"})").arg(id).toUtf8());
    ASSERT_TRUE(stepUntil([&] { return world->robot().status(id).finished(); }));
    EXPECT_EQ(world->robot().status(id).state, CommandStatus::State::Succeeded);
    EXPECT_EQ(home->value(sensorid::kRobotPlace), 7);
    EXPECT_EQ(home->value(sensorid::kRobotRoom), kitchen->roomId);
    EXPECT_EQ(home->value(sensorid::kRobotMoving), 0);
}

TEST_F(MqttRobotTest, AFailureCarriesTheRobotsReason)
{
    const quint64 id = world->robot().start(RobotCommand::say(QStringLiteral("Time for your pills")));
    EXPECT_EQ(nextCommand().value(QStringLiteral("text")).toString(), QStringLiteral("Time for your pills"));
    EXPECT_EQ(home->f.store->find(sensorid::kRobotSpeaking)->text, QStringLiteral("Time for your pills"));
    robot->publish(QStringLiteral("teachshow/robot/status"),
                   QStringLiteral(R"({"id": %1, "state": "failed", "reason": "the speaker is unplugged"})")
                       .arg(id)
                       .toUtf8());
    ASSERT_TRUE(stepUntil([&] { return world->robot().status(id).finished(); }));
    EXPECT_EQ(world->robot().status(id).state, CommandStatus::State::Failed);
    EXPECT_EQ(world->robot().status(id).reason, QStringLiteral("the speaker is unplugged"));
}

TEST_F(MqttRobotTest, NoAnswerWithinTheTimeOutFailsWithThatReason)
{
    RobotCommand tray = RobotCommand::tray(true);
    tray.timeout = 20 * kSecond;
    const quint64 id = world->robot().start(tray);
    EXPECT_EQ(nextCommand().value(QStringLiteral("position")).toString(), QStringLiteral("up"));
    home->f.clock.advance(19 * kSecond);
    world->step(50);
    EXPECT_EQ(world->robot().status(id).state, CommandStatus::State::Running);
    home->f.clock.advance(kSecond);
    world->step(50);
    ASSERT_EQ(world->robot().status(id).state, CommandStatus::State::Failed);
    EXPECT_EQ(
        world->robot().status(id).reason,
        QStringLiteral("the robot did not answer within 20 seconds (nothing on teachshow/robot/status for "
                       "command %1)")
            .arg(id));
    // A late answer changes nothing.
    robot->publish(QStringLiteral("teachshow/robot/status"),
                   QStringLiteral(R"({"id": %1, "state": "done"})").arg(id).toUtf8());
    ASSERT_TRUE(stepUntil([&] { return home->bridge->counts().received >= 1; }));
    EXPECT_EQ(world->robot().status(id).state, CommandStatus::State::Failed);
    EXPECT_EQ(home->value(sensorid::kTrayRaised), 0);
}

TEST_F(MqttRobotTest, ANewMoveCancelsTheRunningOneAndSaysSo)
{
    const quint64 first = world->robot().start(RobotCommand::moveTo(7));
    nextCommand();
    const quint64 second = world->robot().start(RobotCommand::moveToPerson());
    const QJsonObject cancel = nextCommand();
    EXPECT_EQ(cancel.value(QStringLiteral("do")).toString(), QStringLiteral("cancel"));
    EXPECT_EQ(cancel.value(QStringLiteral("id")).toInteger(), qint64(first));
    EXPECT_EQ(nextCommand().value(QStringLiteral("do")).toString(), QStringLiteral("go_to_person"));
    EXPECT_EQ(world->robot().status(first).state, CommandStatus::State::Cancelled);
    EXPECT_EQ(world->robot().status(second).state, CommandStatus::State::Running);
}

TEST_F(MqttRobotTest, AStopThatCannotBeSentIsReportedNotDropped)
{
    const quint64 id = world->robot().start(RobotCommand::moveTo(7));
    nextCommand();
    faults::reset();
    broker.stop();
    ASSERT_TRUE(waitUntil([&] { return home->client->state() != MqttClient::State::Connected; }));
    world->robot().cancel(id);
    world->robot().cancel(id); // already cancelled: nothing more to send
    EXPECT_EQ(world->robot().status(id).state, CommandStatus::State::Cancelled);
    ASSERT_EQ(faults::reported().size(), 1) << faults::reported().join('\n').toStdString();
    EXPECT_TRUE(faults::reported().first().contains(QStringLiteral("telling the robot to stop")))
        << faults::reported().first().toStdString();
    // A command that cannot go out fails at once with the client's reason (it is not a fault to report).
    const quint64 next = world->robot().start(RobotCommand::say(QStringLiteral("Hello")));
    EXPECT_EQ(world->robot().status(next).state, CommandStatus::State::Failed);
    EXPECT_FALSE(world->robot().status(next).reason.isEmpty());
    faults::reset();
}

TEST_F(MqttRobotTest, LightGestureAndQuestionGoOutWithTheirFieldsAndTheChosenAnswerSetsItsSensor)
{
    const quint64 light = world->robot().start(RobotCommand::light(QStringLiteral("yellow")));
    QJsonObject c = nextCommand();
    EXPECT_EQ(c.value(QStringLiteral("do")).toString(), QStringLiteral("light"));
    EXPECT_EQ(c.value(QStringLiteral("colour")).toString(), QStringLiteral("yellow"));
    const quint64 nod = world->robot().start(RobotCommand::torso(Gesture::Nod));
    c = nextCommand();
    EXPECT_EQ(c.value(QStringLiteral("do")).toString(), QStringLiteral("gesture"));
    EXPECT_EQ(c.value(QStringLiteral("gesture")).toString(), gestureName(Gesture::Nod));
    EXPECT_GT(light, 0u);
    EXPECT_GT(nod, 0u);

    // Three of the house's sensors that are off stand for the asking sensor and the two answers.
    QList<int> spare;
    for (const HouseSensor& s : home->f.house.sensors)
        if (!s.momentary && home->value(s.id) == 0 && s.id < 100 && spare.size() < 3)
            spare.append(s.id);
    ASSERT_EQ(spare.size(), 3);
    RobotQuestion q;
    q.text = QStringLiteral("Shall we get a drink together?");
    q.answers = {{QStringLiteral("Yes"), spare[1]}, {QStringLiteral("No"), spare[2]}};
    q.askingSensor = spare[0];
    const quint64 ask = world->robot().start(RobotCommand::ask(q));
    c = nextCommand();
    EXPECT_EQ(c.value(QStringLiteral("do")).toString(), QStringLiteral("ask"));
    EXPECT_EQ(c.value(QStringLiteral("text")).toString(), q.text);
    EXPECT_EQ(c.value(QStringLiteral("answers")).toArray().size(), 2);
    EXPECT_EQ(home->value(spare[0]), 1); // on the screen

    // "done" without the person's choice cannot be used; with it, that answer's sensor is set.
    Status bad =
        world->mqttRobot()->handleStatus(QStringLiteral(R"({"id": %1, "state": "done"})").arg(ask).toUtf8());
    EXPECT_FALSE(bad.ok());
    EXPECT_TRUE(bad.error().contains(QStringLiteral("answer"))) << bad.error().toStdString();
    EXPECT_EQ(world->robot().status(ask).state, CommandStatus::State::Running);
    robot->publish(QStringLiteral("teachshow/robot/status"),
                   QStringLiteral(R"({"id": %1, "state": "done", "answer": 2})").arg(ask).toUtf8());
    ASSERT_TRUE(stepUntil([&] { return world->robot().status(ask).finished(); }));
    EXPECT_EQ(world->robot().status(ask).state, CommandStatus::State::Succeeded);
    EXPECT_EQ(home->value(spare[2]), 1);
    EXPECT_EQ(home->value(spare[1]), 0);
    EXPECT_EQ(home->value(spare[0]), 0); // no longer on the screen
}

// Fetch and carry on a real robot (issue 15): what the robot says it did moves the object as the
// simulated robot would, so the planner and the conditions see the cup where it is; a failure moves nothing.
TEST_F(MqttRobotTest, TheObjectsTheRobotHandlesAreWhereItSaysTheyAre)
{
    ASSERT_FALSE(home->f.house.objects.isEmpty());
    const int cup = home->f.house.objects.first().id;
    const double startedAt = home->value(cup);
    auto done = [&](quint64 id, const char* state) {
        robot->publish(
            QStringLiteral("teachshow/robot/status"),
            QStringLiteral(R"({"id": %1, "state": "%2"})").arg(id).arg(QLatin1String(state)).toUtf8());
        EXPECT_TRUE(stepUntil([&] { return world->robot().status(id).finished(); }));
    };
    const quint64 failedGrasp = world->robot().start(RobotCommand::handle(RobotCommand::Kind::Grasp, cup));
    EXPECT_EQ(nextCommand().value(QStringLiteral("do")).toString(), QStringLiteral("grasp"));
    done(failedGrasp, "failed");
    EXPECT_EQ(home->value(cup), startedAt);
    EXPECT_EQ(home->value(sensorid::kTrayFull), 0);

    const quint64 grasp = world->robot().start(RobotCommand::handle(RobotCommand::Kind::Grasp, cup));
    nextCommand();
    done(grasp, "done");
    EXPECT_EQ(home->value(cup), houseobjects::kOnTray);
    EXPECT_EQ(home->value(sensorid::kTrayFull), 1);

    const quint64 move = world->robot().start(RobotCommand::moveTo(7));
    nextCommand();
    done(move, "done");
    const quint64 put = world->robot().start(RobotCommand::handle(RobotCommand::Kind::Put, cup));
    EXPECT_EQ(nextCommand().value(QStringLiteral("do")).toString(), QStringLiteral("put"));
    done(put, "done");
    EXPECT_EQ(home->value(cup), 7);
    EXPECT_EQ(home->value(sensorid::kTrayFull), 0);

    const quint64 receive = world->robot().start(RobotCommand::handle(RobotCommand::Kind::Receive, cup));
    nextCommand();
    done(receive, "done");
    EXPECT_EQ(home->value(cup), houseobjects::kOnTray);
    const quint64 give = world->robot().start(RobotCommand::handle(RobotCommand::Kind::HandOver, cup));
    EXPECT_EQ(nextCommand().value(QStringLiteral("do")).toString(), QStringLiteral("hand_over"));
    done(give, "done");
    EXPECT_EQ(home->value(cup), houseobjects::kWithPerson);
    EXPECT_EQ(home->value(sensorid::kTrayFull), 0);
}

TEST_F(MqttRobotTest, AnswersThatCannotBeUsedAreToldAndIgnored)
{
    const quint64 id = world->robot().start(RobotCommand::tray(false));
    nextCommand();
    robot->publish(QStringLiteral("teachshow/robot/status"), "done!");
    robot->publish(QStringLiteral("teachshow/robot/status"),
                   QStringLiteral(R"({"id": %1, "state": "maybe"})").arg(id).toUtf8());
    robot->publish(QStringLiteral("teachshow/robot/status"), R"({"id": 999, "state": "done"})");
    ASSERT_TRUE(stepUntil([&] { return home->bridge->counts().received >= 3; }));
    EXPECT_EQ(world->robot().status(id).state, CommandStatus::State::Running);
    EXPECT_EQ(home->logged(QStringLiteral("is not a JSON object")), 1) << home->log.join('\n').toStdString();
    EXPECT_EQ(home->logged(QStringLiteral("the state \"maybe\" should be done or failed")), 1);
    EXPECT_EQ(home->logged(QStringLiteral("there is no command 999")), 1);
}

TEST_F(MqttRobotTest, TheSimulatedRobotActsAndItsCommandsArePublished)
{
    ScriptedRobot sim(*home->f.store, home->f.house, home->f.clock);
    MqttWorld mirrored(*home->bridge, sim, home->f.house, [&](Millis) { sim.update(); });
    const quint64 id = mirrored.robot().start(RobotCommand::say(QStringLiteral("Hello")));
    const QJsonObject command = nextCommand();
    EXPECT_EQ(command.value(QStringLiteral("id")).toInteger(), qint64(id));
    EXPECT_EQ(command.value(QStringLiteral("do")).toString(), QStringLiteral("say"));
    home->f.clock.advance(ScriptedRobot::speechTime(QStringLiteral("Hello")));
    mirrored.step(50);
    EXPECT_EQ(mirrored.robot().status(id).state, CommandStatus::State::Succeeded); // nobody had to answer
}

TEST_F(MqttRobotTest, MessagesToCarersGoToTheirTopicAtQos1)
{
    Peer carer(broker, QStringLiteral("carer-phone"), {QStringLiteral("teachshow/carer/#")});
    CarerChannel channel(*home->client);
    Outbox outbox(*home->f.db);
    outbox.setChannel(&channel);
    auto sent = outbox.send(home->f.clock.now(), QStringLiteral("Anna"), QStringLiteral("Still in bed"),
                            QStringLiteral("Morning"));
    ASSERT_TRUE(sent.ok()) << sent.error().toStdString();
    ASSERT_TRUE(carer.waitFor(QStringLiteral("teachshow/carer/Anna"), "Still in bed"));
    const QJsonObject m =
        QJsonDocument::fromJson(carer.last.value(QStringLiteral("teachshow/carer/Anna"))).object();
    EXPECT_EQ(m.value(QStringLiteral("behaviour")).toString(), QStringLiteral("Morning"));
    EXPECT_EQ(outbox.messages()->constLast().status, QStringLiteral("delivered"));
}

} // namespace
} // namespace ts::mqtt::test
