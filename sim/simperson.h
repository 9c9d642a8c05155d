#pragma once
// SimPerson: the resident. Walks along a planned path to a point or a place (around furniture, but
// onto a seat or the bed when that is where they are going), sits or lies down there, stands up,
// and can be dragged by the user. The body is a heavy Box2D disc: walls stop it, the robot cannot
// push it aside, and seat and bed pressure fixtures feel it.

#include "core/util/result.h"
#include "sim/housephysics.h"
#include "sim/pathplanner.h"

#include <QList>
#include <QPointF>

namespace ts::sim {

class SimPerson
{
public:
    enum class Posture { Standing, Walking, Sitting, Lying };

    SimPerson(HousePhysics& physics, PathPlanner& planner, const HouseModel& house, quint64 seed);

    /// Walks to `to`, then takes the posture `then` (Standing, Sitting or Lying). Fails, changing
    /// nothing, when there is no way there.
    Status walkTo(const QPointF& to, Posture then = Posture::Standing, const QString& what = {});
    /// Stands up where they are (also stops walking).
    void stand();
    /// Sits or lies down where they are, without walking.
    void settle(Posture posture);
    /// Moves the person to p at once (the user drags them); refused (false) inside a wall.
    bool dragTo(const QPointF& p);

    /// One fixed step: sets the body's velocity from the walk.
    void update(double dt);

    QPointF position() const;
    double heading() const { return m_heading; }
    double radius() const { return m_radius; }
    Posture posture() const { return m_posture; }
    bool walking() const { return m_posture == Posture::Walking; }
    /// What is left of the current walk, from the next point on.
    QList<QPointF> remainingPath() const { return m_path.mid(m_next); }
    b2Body* body() const { return m_body; }

private:
    double nextSpeed();

    HousePhysics& m_physics;
    PathPlanner& m_planner;
    b2Body* m_body = nullptr;
    double m_radius = 0.25;
    double m_heading = -M_PI / 2;
    Posture m_posture = Posture::Standing;
    Posture m_then = Posture::Standing;
    QList<QPointF> m_path;
    qsizetype m_next = 0;
    double m_speed = 0.8;
    double m_stuckFor = 0;
    quint64 m_rng;
};

QString postureName(SimPerson::Posture p);

} // namespace ts::sim
