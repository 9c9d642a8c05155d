#pragma once
// Robot: how core drives a robot (DESIGN.md section 1). The simulator implements it (sim/), a real
// Care-O-bot bridge could too; tests use a scripted robot. Commands are asynchronous: start()
// returns at once with an id, and the engine polls status() every tick, so nothing blocks and a
// headless run stays deterministic. The robot reports its own place, tray and speech through the
// sensor store (sensorid::kRobotPlace, kTrayRaised, kRobotSpeaking ...).

#include "core/util/result.h"
#include "core/util/timeutil.h"

#include <QList>
#include <QString>
#include <optional>

namespace ts {

/// A movement of the robot's torso (the original Care-O-bot's `torso,0,front|back|home|shake`).
enum class Gesture { Home, LookDown, LeanBack, Nod, Shake };

/// A question on the robot's screen: the person's choice becomes a sensor.
struct RobotQuestion
{
    struct Answer
    {
        QString text;
        int sensor = 0; ///< set to 1 when this answer is chosen
    };
    QString text;
    QList<Answer> answers;
    int askingSensor = 0; ///< 1 while the question is on the screen, 0 after (0: none)
};

struct RobotCommand
{
    enum class Kind {
        MoveToPlace,  ///< drive to a named place (locations.id), ending with the place's orientation
        MoveToPerson, ///< drive to the person, stopping at a comfortable distance, facing them
        Tray,         ///< raise (raise = true) or lower the tray
        Say,          ///< speak `text`; done when it would have been said
        Light,        ///< show the light in `text`'s colour ("yellow"); done at once
        Gesture,      ///< move the torso (`gesture`); done when the movement is over
        Ask,          ///< show `question` on the screen; done when the person answers
        Grasp,        ///< pick `object` up at the robot's place onto the tray (Manipulator)
        Put,          ///< put `object` from the tray onto the surface at the robot's place
        HandOver,     ///< raise the tray with `object`, say so, wait until the person takes it
        Receive,      ///< raise the tray, ask for `object`, wait until the person puts it on
        Face,         ///< show the face `text` (faceNames()) on the screen; done at once
        Offer, ///< show (raise) or take away (!raise) the standing choice question.answers[0]; done at once
    };
    Kind kind = Kind::Say;
    int placeId = 0;
    bool raise = false;
    QString text;
    Millis timeout = 0; ///< give up after this long; 0 = the robot's own default
    Gesture gesture = Gesture::Home;
    RobotQuestion question;
    int object = 0; ///< Grasp, Put, Offer, Receive: the object's sensor id (house/houseobjects.h)

    static RobotCommand moveTo(int place)
    {
        return {Kind::MoveToPlace, place, false, {}, 0, Gesture::Home, {}};
    }
    static RobotCommand moveToPerson() { return {Kind::MoveToPerson, 0, false, {}, 0, Gesture::Home, {}}; }
    static RobotCommand tray(bool up) { return {Kind::Tray, 0, up, {}, 0, Gesture::Home, {}}; }
    static RobotCommand say(const QString& words)
    {
        return {Kind::Say, 0, false, words, 0, Gesture::Home, {}};
    }
    static RobotCommand light(const QString& colour)
    {
        return {Kind::Light, 0, false, colour, 0, Gesture::Home, {}};
    }
    static RobotCommand torso(Gesture g) { return {Kind::Gesture, 0, false, {}, 0, g, {}}; }
    static RobotCommand ask(const RobotQuestion& q)
    {
        return {Kind::Ask, 0, false, q.text, 0, Gesture::Home, q};
    }
    static RobotCommand handle(Kind k, int object) { return {k, 0, false, {}, 0, Gesture::Home, {}, object}; }
    static RobotCommand face(const QString& name)
    {
        return {Kind::Face, 0, false, name, 0, Gesture::Home, {}};
    }
    static RobotCommand offer(const RobotQuestion::Answer& choice, bool show)
    {
        return {Kind::Offer, 0, show, choice.text, 0, Gesture::Home, RobotQuestion{choice.text, {choice}, 0}};
    }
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

    /// The question on the robot's screen waiting for an answer, if any; without one, the standing
    /// choices it offers (Kind::Offer) as a question with no words.
    virtual std::optional<RobotQuestion> question() const { return std::nullopt; }
    /// The person chose answer `choice` (1 = the first) of the question on the screen (or, without
    /// one, of the standing choices: its sensor is set to 1 and the choice stays until taken away).
    virtual Status answer(int choice);
};

/// "nod", "look_down" ... (the JSON names) and back.
QString gestureName(Gesture g);
std::optional<Gesture> gestureFromName(const QString& name);
/// The light colours a robot shows (the original's white, yellow, red, green and blue, and off).
const QStringList& lightColours();
/// The faces a robot's screen shows (the original Care-O-bot 3.6's basic, joy, sad and surprised).
const QStringList& faceNames();

} // namespace ts
