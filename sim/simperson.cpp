#include "sim/simperson.h"

#include "core/util/words.h"

#include <cmath>

namespace ts::sim {

namespace {

constexpr double kWalkingSpeed = 0.8; // m/s: an older person at home
constexpr double kPlanShrink = 0.8;   // people squeeze past furniture closer than their shoulders
constexpr double kWallMargin = 0.12;  // a dragged person may not be dropped closer than this to a wall
constexpr double kGiveUpAfter = 10.0; // s without progress: stop and stand

QPointF point(const b2Vec2& v)
{
    return {v.x, v.y};
}

} // namespace

QString postureName(SimPerson::Posture p)
{
    switch (p) {
    case SimPerson::Posture::Standing:
        return ts::words::Simulation::tr("standing");
    case SimPerson::Posture::Walking:
        return ts::words::Simulation::tr("walking");
    case SimPerson::Posture::Sitting:
        return ts::words::Simulation::tr("sitting");
    case SimPerson::Posture::Lying:
        return ts::words::Simulation::tr("lying down");
    }
    return {};
}

SimPerson::SimPerson(HousePhysics& physics, PathPlanner& planner, const HouseModel& house, quint64 seed)
    : m_physics(physics), m_planner(planner), m_radius(house.person.radius > 0 ? house.person.radius : 0.25),
      m_rng(seed * 0x9E3779B97F4A7C15ull + 1)
{
    QPointF start = house.person.startPoint.value_or(QPointF());
    if (!house.person.startPoint && !house.rooms.isEmpty() && !house.rooms.first().polygon.isEmpty()) {
        QPointF c;
        for (const QPointF& p : house.rooms.first().polygon)
            c += p;
        start = c / house.rooms.first().polygon.size();
    }
    m_body = m_physics.createPerson(start, m_radius);
}

double SimPerson::nextSpeed()
{
    // splitmix64: the same seed gives the same walking speeds on every machine.
    quint64 z = (m_rng += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    const double u = static_cast<double>(z >> 11) / static_cast<double>(1ull << 53);
    return kWalkingSpeed * (0.9 + 0.2 * u);
}

QPointF SimPerson::position() const
{
    return point(m_body->GetPosition());
}

Status SimPerson::walkTo(const QPointF& to, Posture then, const QString& what)
{
    PlanOptions o;
    o.radius = m_radius * kPlanShrink;
    o.goalSnap = 1.2;
    o.startSnap = 1.2;
    o.reusable = !what.isEmpty(); // a named place: the person will go there again
    o.finishAtGoal = true;
    const Plan plan = m_planner.plan(position(), to, o);
    const QString target =
        what.isEmpty() ? QStringLiteral("(%1, %2)").arg(to.x(), 0, 'f', 2).arg(to.y(), 0, 'f', 2) : what;
    if (!plan.ok()) {
        if (plan.failure == Plan::Failure::GoalBlocked)
            return fail(
                ts::words::Simulation::tr("The person cannot get to %1: it is inside a wall or furniture.")
                    .arg(target));
        return fail(
            ts::words::Simulation::tr("The person cannot get to %1 from where they are.").arg(target));
    }
    m_path = plan.points;
    m_next = m_path.size() > 1 ? 1 : 0;
    m_then = then;
    m_posture = Posture::Walking;
    m_speed = nextSpeed();
    m_stuckFor = 0;
    return {};
}

void SimPerson::stand()
{
    m_path.clear();
    m_next = 0;
    m_posture = Posture::Standing;
    m_body->SetLinearVelocity(b2Vec2(0, 0));
}

void SimPerson::settle(Posture posture)
{
    stand();
    m_posture = posture;
}

bool SimPerson::dragTo(const QPointF& p)
{
    if (!m_planner.map().bounds().contains(p) || m_planner.map().wallDistance(p) < kWallMargin)
        return false;
    stand();
    m_body->SetTransform(b2Vec2(static_cast<float>(p.x()), static_cast<float>(p.y())), 0.f);
    m_body->SetAwake(true);
    return true;
}

void SimPerson::update(double dt)
{
    if (m_posture != Posture::Walking || m_next >= m_path.size()) {
        m_body->SetLinearVelocity(b2Vec2(0, 0));
        return;
    }
    const QPointF here = position();
    QPointF to = m_path[m_next];
    QPointF d = to - here;
    double dist = std::hypot(d.x(), d.y());
    const double step = m_speed * dt;
    while (dist <= step && m_next + 1 < m_path.size()) {
        to = m_path[++m_next];
        d = to - here;
        dist = std::hypot(d.x(), d.y());
    }
    if (dist <= step) {
        // Arrived: put the body exactly on the spot (a seat is a seat), then sit, lie or stand.
        m_body->SetTransform(b2Vec2(static_cast<float>(to.x()), static_cast<float>(to.y())), 0.f);
        m_body->SetLinearVelocity(b2Vec2(0, 0));
        m_path.clear();
        m_next = 0;
        m_posture = m_then;
        return;
    }
    const b2Vec2 v = m_body->GetLinearVelocity();
    m_stuckFor = v.Length() < 0.2 * m_speed ? m_stuckFor + dt : 0;
    if (m_stuckFor > kGiveUpAfter) {
        stand();
        return;
    }
    m_heading = std::atan2(d.y(), d.x());
    m_body->SetLinearVelocity(
        b2Vec2(static_cast<float>(d.x() / dist * m_speed), static_cast<float>(d.y() / dist * m_speed)));
}

} // namespace ts::sim
