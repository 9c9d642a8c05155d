#pragma once
// SimRobot: the Care-O-bot in the simulated house, implementing core's Robot interface.
//
// Movement: plans a path (PathPlanner, inflated by the robot's radius) to a named place or to a
// spot a comfortable distance from the person, and follows it with the Box2D body under speed,
// acceleration and turn-rate limits. When the person stands on the way ahead, or the robot stops
// making progress, it re-plans around them; when there is no way round it waits and tries again,
// and fails with a reason when the time-out passes. A place that cannot be reached at all fails at
// once, saying why. Tray and speech run alongside movement. All timing comes from the Clock.

#include "core/robot/manipulator.h"
#include "core/robot/robot.h"
#include "core/robot/robotsignals.h"
#include "sim/housephysics.h"
#include "sim/pathplanner.h"

#include <QHash>
#include <QList>
#include <QPointF>

namespace ts {
class Clock;
}

namespace ts::sim {

class SimPerson;

struct RobotConfig
{
    double radius = 0.3;
    double maxSpeed = 0.5;         ///< m/s
    double maxAcceleration = 0.5;  ///< m/s^2
    double maxTurnRate = 1.6;      ///< rad/s
    double comfortDistance = 0.8;  ///< "come to me" stops this far from the person's centre
    double arriveTolerance = 0.05; ///< m
    Millis trayTime = 3500;        ///< to raise or lower the tray fully
    Millis defaultTimeout = 120 * kSecond;
    Millis perWord = 400; ///< speaking takes this per word, plus the pause
    Millis speechPause = 1000;
};

class SimRobot : public Robot
{
public:
    SimRobot(HousePhysics& physics, PathPlanner& planner, const HouseModel& house, const Clock& clock,
             RobotConfig config = {});

    quint64 start(const RobotCommand& command) override;
    CommandStatus status(quint64 id) const override;
    void cancel(quint64 id) override;
    void cancelAll() override;
    std::optional<RobotQuestion> question() const override { return m_signals.question(); }
    Status answer(int choice) override { return m_signals.answer(choice); }
    /// The light, the torso's gesture and the question on the screen (drawn by the renderer).
    const RobotSignals& signalParts() const { return m_signals; }
    RobotSignals& signalParts() { return m_signals; }

    /// One fixed step of dt seconds: drives the base and runs the tray and speech timers.
    void update(double dt, const SimPerson& person);
    /// When update() would next change something by itself: the end of its speech or gesture, kNever
    /// when idle, and no later than now (kept minimal) while it drives or the tray moves.
    Millis nextChange() const;

    QPointF position() const;
    double heading() const;
    double speed() const;
    double radius() const { return m_config.radius; }
    const RobotConfig& config() const { return m_config; }
    /// A movement command is running (also while it waits for the way to clear).
    bool moving() const { return m_move.id != 0; }
    /// 0 = lowered ... 1 = raised.
    double trayLevel() const { return m_trayLevel; }
    bool trayRaised() const { return m_trayLevel >= 1.0; }
    /// Something is on the tray: an object the arm keeps track of, or what a script said.
    bool trayFull() const;
    void setTrayFull(bool full) { m_trayFull = full; }
    bool speaking() const { return m_speech.id != 0; }
    QString speech() const { return m_speech.text; }
    /// What it is doing, in plain words ("Going to Kitchen Entrance", "Waiting: the way is blocked").
    QString activity() const;
    /// The rest of the planned path, from the robot on.
    QList<QPointF> remainingPath() const;
    /// The place the last movement reached (0 when it has not arrived anywhere since).
    int arrivedAt() const { return m_arrivedAt; }
    b2Body* body() const { return m_body; }
    /// The arm and tray for objects (the world owns it; none: objects cannot be handled).
    void setArm(Manipulator* arm) { m_arm = arm; }
    /// Raises or lowers the tray without a command of its own (the arm's offer does).
    void moveTray(bool up) { m_trayUp = up; }
    /// Puts the robot somewhere at once (tests; dragging it in the window), stopping any movement.
    void teleport(const QPointF& at, double headingRad);

private:
    enum class Phase { Drive, Wait, Turn };
    struct Move
    {
        quint64 id = 0;
        RobotCommand::Kind kind = RobotCommand::Kind::MoveToPlace;
        int placeId = 0;
        QString name;
        QPointF goal;
        QPointF placeAt; ///< the named place itself (goal may move beside the person)
        double goalHeading = 0;
        bool besidePerson = false; ///< the person stands on the place: stop beside them instead
        QPointF personAt;          ///< where the person was when the goal was chosen
        Millis deadline = 0;
        Phase phase = Phase::Drive;
        QList<QPointF> path;
        qsizetype next = 0;
        Millis retryAt = 0;
        Millis lastPlan = 0;
        QPointF progressFrom;
        Millis progressAt = 0;
        bool blockedOnce = false;
    };
    struct Timed
    {
        quint64 id = 0;
        Millis endsAt = 0;
        QString text;
    };

    void finish(quint64 id, CommandStatus::State state, const QString& reason = {});
    void startMove(const RobotCommand& c, quint64 id);
    /// Plans to the move's goal; with `aroundPerson` the person is an obstacle. False: no plan.
    bool replan(const SimPerson& person, bool aroundPerson, Plan::Failure* failure = nullptr);
    bool chooseGoalNearPerson(const SimPerson& person);
    /// Is the person standing where the robot is going (a place it cannot share with them)?
    bool personOnPlace(const SimPerson& person) const;
    /// One step of a move, in its phases: late, the person on the place, the first plan, then waiting
    /// for a way, driving along the path, or turning to face the place or the person.
    void updateMove(double dt, const SimPerson& person);
    /// Fails the move when its time is up; true when it did.
    bool finishedLate(double dt);
    void followPersonOnPlace(const SimPerson& person);
    /// Plans the path (or the goal beside the person); false when the move failed for want of a way.
    bool planFirst(const SimPerson& person, bool toPerson);
    void updateWait(double dt, const SimPerson& person, bool toPerson);
    void updateTurn(double dt, const SimPerson& person, bool toPerson);
    void updateDrive(double dt, const SimPerson& person, bool toPerson);
    bool personOnPathAhead(const SimPerson& person) const;
    bool pathPassesPerson(const QList<QPointF>& path, const SimPerson& person) const;
    void drive(double dt, const QPointF& target, double remaining);
    void turnTowards(double dt, double heading);
    void brake(double dt);

    HousePhysics& m_physics;
    PathPlanner& m_planner;
    const HouseModel& m_house;
    const Clock& m_clock;
    RobotConfig m_config;
    b2Body* m_body = nullptr;
    quint64 m_nextId = 1;
    QHash<quint64, CommandStatus> m_status;
    Move m_move;
    Timed m_speech;
    quint64 m_trayId = 0;
    bool m_trayUp = false;
    double m_trayLevel = 0;
    bool m_trayFull = false;
    int m_arrivedAt = 0;
    RobotSignals m_signals;
    Manipulator* m_arm = nullptr;
};

} // namespace ts::sim
