#pragma once
// Robot: how core drives a robot (DESIGN.md section 1). The simulator implements it (sim/), a real
// Care-O-bot bridge could too; tests use a scripted robot. Commands are asynchronous: start()
// returns at once with an id, and the engine polls status() every tick, so nothing blocks and a
// headless run stays deterministic. The robot reports its own place, tray and speech through the
// sensor store (sensorid::kRobotPlace, kTrayRaised, kRobotSpeaking ...).

#include "util/timeutil.h"

#include <QString>

namespace ts {

struct RobotCommand
{
    enum class Kind {
        MoveToPlace,  ///< drive to a named place (locations.id), ending with the place's orientation
        MoveToPerson, ///< drive to the person, stopping at a comfortable distance, facing them
        Tray,         ///< raise (raise = true) or lower the tray
        Say,          ///< speak `text`; done when it would have been said
    };
    Kind kind = Kind::Say;
    int placeId = 0;
    bool raise = false;
    QString text;
    Millis timeout = 0; ///< give up after this long; 0 = the robot's own default

    static RobotCommand moveTo(int place) { return {Kind::MoveToPlace, place, false, {}, 0}; }
    static RobotCommand moveToPerson() { return {Kind::MoveToPerson, 0, false, {}, 0}; }
    static RobotCommand tray(bool up) { return {Kind::Tray, 0, up, {}, 0}; }
    static RobotCommand say(const QString& words) { return {Kind::Say, 0, false, words, 0}; }
};

struct CommandStatus
{
    enum class State { Running, Succeeded, Failed, Cancelled, Unknown };
    State state = State::Unknown;
    QString reason; ///< why it failed, in plain words ("the kitchen cannot be reached: the way is blocked")

    bool finished() const { return state != State::Running; }
};

class Robot
{
public:
    virtual ~Robot() = default;

    /// Starts a command and returns its id (> 0). A new movement replaces a running one, which then
    /// reports Cancelled; speech and tray run alongside movement.
    virtual quint64 start(const RobotCommand& command) = 0;
    virtual CommandStatus status(quint64 id) const = 0;
    /// Stops the command if it is still running (it then reports Cancelled).
    virtual void cancel(quint64 id) = 0;
    virtual void cancelAll() = 0;
};

} // namespace ts
