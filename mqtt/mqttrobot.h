#pragma once
// The robot over MQTT (docs/mqtt.md). MqttRobot is a Robot whose commands are published on
// <prefix>/robot/command as {id, do, ...the action's fields} and finish when <prefix>/robot/status
// answers {id, state: done|failed, reason}; a command with no answer within its time-out fails with
// that reason. Like the scripted robot it keeps the robot's sensors (place, room, moving, speaking,
// tray, a question's asking and answer sensors, and an object it grasped, put, handed over or received)
// up to date from what it was told; a question is
// answered with {id, state: done, answer: N} (1 = the first answer). CommandMirror wraps another robot (the
// simulated one) and publishes its commands too, so a home can watch what the simulated robot is asked to do.

#include "core/house/housemodel.h"
#include "core/robot/robot.h"
#include "mqtt/mqttclient.h"

#include <QHash>

namespace ts {
class SensorStore;
}

namespace ts::mqtt {

class MqttRobot : public Robot
{
public:
    static constexpr Millis kMoveTimeout = 5 * kMinute;
    static constexpr Millis kOtherTimeout = kMinute;

    MqttRobot(MqttClient& client, SensorStore& store, const HouseModel& house);

    quint64 start(const RobotCommand& command) override;
    CommandStatus status(quint64 id) const override;
    void cancel(quint64 id) override;
    void cancelAll() override;

    /// An answer on <prefix>/robot/status; a reason in plain words when it cannot be used.
    Status handleStatus(const QByteArray& payload);
    /// Fails the commands whose time-out has passed (call as time passes).
    void update();
    qsizetype running() const;

private:
    struct Command
    {
        RobotCommand command;
        Millis startedAt = 0;
        Millis deadline = 0;
        CommandStatus status;
        int answer = 0; ///< Ask: the person's choice (1 = the first) the robot reported
    };
    void finish(quint64 id, Command& c, CommandStatus::State state, const QString& reason);
    void setSensor(int id, double value, const QString* text = nullptr);
    /// An object the robot moved (grasp, put, hand over, receive): its sensor, and the tray's load.
    void moveObject(int object, double to);
    Millis timeoutOf(const RobotCommand& c) const;

    MqttClient& m_client;
    SensorStore& m_store;
    const HouseModel& m_house;
    QHash<quint64, Command> m_commands;
    quint64 m_next = 1;
};

/// Publishes each command of `inner` (with inner's id) and lets inner do the work.
class CommandMirror : public Robot
{
public:
    CommandMirror(Robot& inner, MqttClient& client, const HouseModel& house);

    quint64 start(const RobotCommand& command) override;
    CommandStatus status(quint64 id) const override { return m_inner.status(id); }
    void cancel(quint64 id) override;
    void cancelAll() override { m_inner.cancelAll(); }
    std::optional<RobotQuestion> question() const override { return m_inner.question(); }
    Status answer(int choice) override { return m_inner.answer(choice); }

private:
    Robot& m_inner;
    MqttClient& m_client;
    const HouseModel& m_house;
};

} // namespace ts::mqtt
