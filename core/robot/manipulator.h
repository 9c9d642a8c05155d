#pragma once
// Manipulator: the robot's arm and tray for objects (issue 15), shared by the scripted and the simulated
// robot as RobotSignals is, so the two behave alike. It carries out the commands Grasp (an object at the
// robot's place onto the tray), Put (from the tray onto the surface at its place), Offer (raise the tray,
// say so, wait until the person takes it) and Receive (raise the tray, ask, wait until the person puts it
// on), and the person's own moves (pick up, put down). Where each object is lives in its sensor
// (house/houseobjects.h); the tray's load in sensorid::kTrayFull.
//
// Guarantees: a command that cannot be done fails at once with the reason in plain words (not there, not
// graspable, tray full); one that can takes a plausible time (kGraspTime, kPutTime) and checks again at the
// end (the person may have taken the object meanwhile). Offer and Receive end when the person, near the
// robot for kHandTime, takes or gives the object (or a script or click does), and fail after the time-out.
// All time comes from the Clock.

#include "core/house/housemodel.h"
#include "core/robot/robot.h"

#include <QHash>
#include <QPointF>
#include <functional>
#include <optional>

namespace ts {

class Clock;
class SensorStore;

class Manipulator
{
public:
    static constexpr Millis kGraspTime = 6 * kSecond;
    static constexpr Millis kPutTime = 5 * kSecond;
    static constexpr Millis kHandTime = 3 * kSecond;     ///< the person takes or gives an object
    static constexpr Millis kOfferTimeout = 2 * kMinute; ///< Offer and Receive without their own time-out
    static constexpr double kReach = 1.5;                ///< m between the person and the robot to hand over

    /// What the robot tells the arm about itself.
    struct Body
    {
        std::function<int()> place; ///< the named place it stands at (0: none)
        std::function<QPointF()> position;
        std::function<std::optional<QPointF>()> person; ///< where the person is (nothing: not known)
        std::function<void(bool up)> tray;              ///< raise or lower the tray
        std::function<void(const QString&)> say;
    };

    Manipulator(SensorStore& sensors, const HouseModel& house, const Clock& clock);
    void setBody(Body body) { m_body = std::move(body); }

    static bool handles(RobotCommand::Kind kind);
    void start(quint64 id, const RobotCommand& command);
    bool knows(quint64 id) const { return m_status.contains(id); }
    CommandStatus status(quint64 id) const;
    void cancel(quint64 id);
    void cancelAll();
    /// Finishes what is due and hands over when the person is near.
    void update();
    /// When update() could next change something if nothing else moves (fast headless time): a grasp's
    /// or a put's end; while it waits for the person, every step (std::numeric_limits<Millis>::min()).
    Millis nextChange() const;

    /// Where the object is: a place id, houseobjects::kOnTray or kWithPerson (0: unknown object).
    double where(int object) const;
    /// The objects on the tray, by id.
    QList<int> onTray() const;
    /// The person picks the object up (from where it lies, or from the tray).
    Status pickUp(int object);
    /// The person puts the object they hold down at `place` (houseobjects::kOnTray: on the robot's tray).
    Status putDown(int object, int place);

private:
    struct Running
    {
        RobotCommand command;
        Millis endsAt = 0;     ///< Grasp, Put: when done; Offer, Receive: the time-out
        Millis nearSince = -1; ///< Offer, Receive: since when the person is near enough
    };
    QString objectName(int object) const;
    QString whereWords(int object) const;
    /// Why the command cannot start now, empty when it can.
    QString problem(const RobotCommand& c) const;
    void finish(quint64 id, CommandStatus::State state, const QString& reason = {});
    Status move(int object, double where);
    bool personNear() const;

    SensorStore& m_sensors;
    const HouseModel& m_house;
    const Clock& m_clock;
    Body m_body;
    QHash<quint64, CommandStatus> m_status;
    QHash<quint64, Running> m_running;
};

} // namespace ts
