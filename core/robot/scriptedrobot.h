#pragma once
// ScriptedRobot: a robot without physics for headless runs and tests. Commands take plausible times
// (driving 0.5 m/s in a straight line between place coordinates, the tray 4 s, speech 0.4 s per
// word + 1 s, a gesture 2 s, the light at once, a question until it is answered; objects as the Manipulator
// says) and report the robot's sensors (place 100, room 101, tray 102, speaking 104, moving 105) through the
// SensorStore when they start and end. update() must be called as time passes (the scripted world does, every
// step); everything follows the Clock, so runs are reproducible.

#include "core/house/housemodel.h"
#include "core/robot/manipulator.h"
#include "core/robot/robot.h"
#include "core/robot/robotsignals.h"

#include <QHash>
#include <QPointF>
#include <functional>
#include <optional>

namespace ts {

class Clock;
class SensorStore;

class ScriptedRobot : public Robot
{
public:
    static constexpr double kSpeed = 0.5; ///< metres per second
    static constexpr Millis kTrayTime = 4 * kSecond;
    static constexpr Millis kMoveTimeout = 5 * kMinute;

    ScriptedRobot(SensorStore& sensors, const HouseModel& house, const Clock& clock);

    quint64 start(const RobotCommand& command) override;
    CommandStatus status(quint64 id) const override;
    void cancel(quint64 id) override;
    void cancelAll() override;
    std::optional<RobotQuestion> question() const override { return m_signals.question(); }
    Status answer(int choice) override { return m_signals.answer(choice); }
    const RobotSignals& signalParts() const { return m_signals; }
    /// The arm and tray for objects (grasp, put, offer, receive; the person's pick-up and put-down).
    Manipulator& arm() { return m_arm; }

    /// Finishes the commands whose time has come.
    void update();
    /// When update() will next finish a command or gesture (kNever: none runs by time).
    Millis nextChange() const;
    /// Where the person is, for MoveToPerson (nothing: unknown).
    void setPersonLocator(std::function<std::optional<QPointF>()> locator) { m_person = std::move(locator); }
    /// Test hook: the way to this place is blocked.
    void setUnreachable(int placeId, bool blocked);
    QPointF position() const;
    /// How long speaking these words takes.
    static Millis speechTime(const QString& text);

private:
    struct Running
    {
        RobotCommand command;
        Millis startedAt = 0;
        Millis endsAt = 0;
        CommandStatus status;
        QPointF from, to;
        int place = 0;
        bool failsAtEnd = false;
    };
    enum class Channel { Base, Speech, Tray };
    static Channel channelOf(RobotCommand::Kind k);
    void finish(quint64 id, Running& r, CommandStatus::State state, const QString& reason = {});
    void setSensor(int id, double value, const QString* text = nullptr);
    int nearestRobotPlace(const QPointF& p) const;

    SensorStore& m_sensors;
    const HouseModel& m_house;
    const Clock& m_clock;
    QHash<quint64, Running> m_commands;
    QHash<int, quint64> m_active; ///< channel -> running command
    QSet<int> m_blocked;
    std::function<std::optional<QPointF>()> m_person;
    QPointF m_position;
    RobotSignals m_signals;
    Manipulator m_arm;
    quint64 m_next = 1;
};

} // namespace ts
