#include "sim/simrobot.h"

#include "core/clock/clock.h"
#include "core/util/words.h"
#include "sim/simperson.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ts::sim {

namespace {

constexpr Millis kRetryEvery = 1000;       // while blocked with no way round
constexpr Millis kReplanAtMost = 500;      // between two re-plans for the person in the way
constexpr Millis kProgressWindow = 3000;   // no progress in this long: re-plan
constexpr double kLookAhead = 1.5;         // m of path checked for the person in the way
constexpr double kFacingTolerance = 0.04;  // rad
constexpr double kStandingSpeed = 0.02;    // m/s: below this the robot counts as standing
constexpr double kPersonMoved = 0.5;       // m the person walks before a goal beside them is chosen again
constexpr double kProgressDistance = 0.1;  // m: less in kProgressWindow is no progress
constexpr double kPassAtLeast = 0.08;      // m: a waypoint counts as passed this close ...
constexpr double kPassPerSpeed = 0.3;      // ... or this many seconds of travel away at the current speed
constexpr double kCornerEase = 0.4;        // how gently corners slow the robot (0: a right angle stops it)
constexpr double kCornerSlowest = 0.15;    // of the top speed, at the sharpest corner
constexpr double kBrakeMargin = 0.95;      // of the speed that would just stop at the target
constexpr double kLeastHeadingSpeed = 0.3; // of the speed, while still turning towards the target

double dist(const QPointF& a, const QPointF& b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}
double wrap(double a)
{
    return std::remainder(a, 2 * M_PI);
}
QPointF point(const b2Vec2& v)
{
    return {v.x, v.y};
}

QString describePlace(const HouseModel& house, int id)
{
    const HousePlace* p = house.place(id);
    return p ? QStringLiteral("“%1”").arg(house.placeLabel(id)) : QStringLiteral("place %1").arg(id);
}

} // namespace

SimRobot::SimRobot(HousePhysics& physics, PathPlanner& planner, const HouseModel& house, const Clock& clock,
                   RobotConfig config)
    : m_physics(physics), m_planner(planner), m_house(house), m_clock(clock), m_config(config),
      m_signals(nullptr, clock)
{
    if (house.robot.radius > 0)
        m_config.radius = house.robot.radius;
    QPointF start;
    double heading = 0;
    if (const HousePlace* p = house.place(house.robot.startPlace)) {
        start = {p->x, p->y};
        heading = p->orientation * M_PI / 180;
        m_arrivedAt = p->id;
    }
    m_body = m_physics.createRobot(start, heading, m_config.radius);
}

void SimRobot::teleport(const QPointF& at, double headingRad)
{
    if (m_move.id)
        cancel(m_move.id);
    m_body->SetTransform(b2Vec2(static_cast<float>(at.x()), static_cast<float>(at.y())),
                         static_cast<float>(headingRad));
    m_body->SetLinearVelocity(b2Vec2(0, 0));
    m_body->SetAngularVelocity(0);
    m_arrivedAt = 0;
}

QPointF SimRobot::position() const
{
    return point(m_body->GetPosition());
}
double SimRobot::heading() const
{
    return m_body->GetAngle();
}
double SimRobot::speed() const
{
    return m_body->GetLinearVelocity().Length();
}

quint64 SimRobot::start(const RobotCommand& command)
{
    const quint64 id = m_nextId++;
    if (RobotSignals::handles(command.kind)) {
        m_signals.start(id, command);
        return id;
    }
    if (Manipulator::handles(command.kind)) {
        if (m_arm) {
            m_arm->start(id, command);
            return id;
        }
        m_status.insert(id, CommandStatus{CommandStatus::State::Failed,
                                          ts::words::Simulation::tr("This robot has no arm for objects.")});
        return id;
    }
    m_status.insert(id, CommandStatus{CommandStatus::State::Running, {}});
    switch (command.kind) {
    case RobotCommand::Kind::MoveToPlace:
    case RobotCommand::Kind::MoveToPerson:
        if (m_move.id)
            finish(m_move.id, CommandStatus::State::Cancelled,
                   ts::words::Simulation::tr("A new movement replaced it."));
        startMove(command, id);
        break;
    case RobotCommand::Kind::Tray:
        if (m_trayId)
            finish(m_trayId, CommandStatus::State::Cancelled,
                   ts::words::Simulation::tr("A new tray command replaced it."));
        m_trayId = id;
        m_trayUp = command.raise;
        break;
    case RobotCommand::Kind::Say: {
        if (m_speech.id)
            finish(m_speech.id, CommandStatus::State::Cancelled,
                   ts::words::Simulation::tr("The robot started saying something else."));
        const QString text = command.text.simplified();
        if (text.isEmpty()) {
            finish(id, CommandStatus::State::Failed, ts::words::Simulation::tr("There is nothing to say."));
            break;
        }
        const Millis words = text.count(QLatin1Char(' ')) + 1;
        m_speech = {id, m_clock.now() + m_config.speechPause + words * m_config.perWord, text};
        break;
    }
    default:
        break; // m_signals and the arm run the others (above)
    }
    return id;
}

CommandStatus SimRobot::status(quint64 id) const
{
    if (m_signals.knows(id))
        return m_signals.status(id);
    if (m_arm && m_arm->knows(id))
        return m_arm->status(id);
    return m_status.value(id, CommandStatus{CommandStatus::State::Unknown,
                                            ts::words::Simulation::tr("There is no such command.")});
}

void SimRobot::finish(quint64 id, CommandStatus::State state, const QString& reason)
{
    auto it = m_status.find(id);
    if (it == m_status.end() || it->state != CommandStatus::State::Running)
        return;
    *it = CommandStatus{state, reason};
    if (id == m_move.id) {
        m_move = Move{};
        m_body->SetAngularVelocity(0);
    }
    if (id == m_speech.id)
        m_speech = Timed{};
    if (id == m_trayId)
        m_trayId = 0;
}

void SimRobot::cancel(quint64 id)
{
    if (m_signals.knows(id))
        return m_signals.cancel(id);
    if (m_arm && m_arm->knows(id))
        return m_arm->cancel(id);
    finish(id, CommandStatus::State::Cancelled, ts::words::Simulation::tr("It was cancelled."));
}

void SimRobot::cancelAll()
{
    for (quint64 id : {m_move.id, m_speech.id, m_trayId})
        if (id)
            cancel(id);
    m_signals.cancelAll();
    if (m_arm)
        m_arm->cancelAll();
}

bool SimRobot::trayFull() const
{
    return m_trayFull || (m_arm && !m_arm->onTray().isEmpty());
}

void SimRobot::startMove(const RobotCommand& c, quint64 id)
{
    Move m;
    m.id = id;
    m.kind = c.kind;
    const Millis now = m_clock.now();
    m.deadline = now + (c.timeout > 0 ? c.timeout : m_config.defaultTimeout);
    m.progressFrom = position();
    m.progressAt = now;
    m.lastPlan = now - kReplanAtMost;
    if (c.kind == RobotCommand::Kind::MoveToPlace) {
        const HousePlace* p = m_house.place(c.placeId);
        if (!p) {
            m_move = Move{};
            finish(id, CommandStatus::State::Failed,
                   ts::words::Simulation::tr("There is no place %1 in this house.").arg(c.placeId));
            return;
        }
        if (!p->robot) {
            m_move = Move{};
            finish(
                id, CommandStatus::State::Failed,
                ts::words::Simulation::tr("The robot cannot go to “%1”: it is a place for the person only.")
                    .arg(m_house.placeLabel(p->id)));
            return;
        }
        m.placeId = p->id;
        m.name = describePlace(m_house, p->id);
        m.goal = {p->x, p->y};
        m.placeAt = m.goal;
        m.goalHeading = p->orientation * M_PI / 180;
    } else {
        m.name = ts::words::Simulation::tr("the person");
    }
    m_move = m;
    m_arrivedAt = 0;
}

bool SimRobot::replan(const SimPerson& person, bool aroundPerson, Plan::Failure* failure)
{
    PlanOptions o;
    o.radius = m_config.radius;
    const bool nearPerson = m_move.kind == RobotCommand::Kind::MoveToPerson || m_move.besidePerson;
    o.goalSnap = nearPerson ? 0.05 : 0.12;
    o.reusable = !nearPerson; // fields are kept for named places only
    Plan plan = m_planner.plan(position(), m_move.goal, o);
    if (aroundPerson && (!plan.ok() || pathPassesPerson(plan.points, person))) {
        // The usual way (often known already) goes through the person: find one around them.
        o.blockers.append(Disk{person.position(), person.radius()});
        plan = m_planner.plan(position(), m_move.goal, o);
    }
    m_move.lastPlan = m_clock.now();
    if (failure)
        *failure = plan.failure;
    if (!plan.ok())
        return false;
    m_move.path = plan.points;
    m_move.next = m_move.path.size() > 1 ? 1 : 0;
    m_move.goal = m_move.path.last();
    return true;
}

bool SimRobot::chooseGoalNearPerson(const SimPerson& person)
{
    const QPointF pp = person.position();
    const QPointF here = position();
    const QList<Disk> blockers{Disk{pp, person.radius()}};
    m_move.personAt = pp;
    auto seesPerson = [&](const QPointF& c) {
        // No wall between the robot's spot and the person: it should wait in the same room.
        const int n = std::max(2, static_cast<int>(dist(c, pp) / 0.05));
        for (int i = 0; i <= n; ++i)
            if (m_planner.map().wallDistance(c + (pp - c) * (static_cast<double>(i) / n)) < 0.01)
                return false;
        return true;
    };
    if (dist(here, pp) <= m_config.comfortDistance + 0.1 &&
        dist(here, pp) >= m_config.comfortDistance - 0.2 && seesPerson(here)) {
        m_move.goal = here;
        m_move.path = {here};
        m_move.next = 0;
        return true;
    }
    struct Candidate
    {
        QPointF at;
        double score;
    };
    QList<Candidate> candidates;
    for (double r : {m_config.comfortDistance, m_config.comfortDistance + 0.15,
                     m_config.comfortDistance + 0.35, m_config.comfortDistance + 0.6}) {
        for (int k = 0; k < 24; ++k) {
            const double a = 2 * M_PI * k / 24;
            const QPointF c = pp + r * QPointF(std::cos(a), std::sin(a));
            if (m_planner.fits(c, m_config.radius, blockers) && seesPerson(c))
                candidates.append({c, dist(c, here) + 3 * (r - m_config.comfortDistance)});
        }
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
    for (qsizetype i = 0; i < std::min<qsizetype>(8, candidates.size()); ++i) {
        m_move.goal = candidates[i].at;
        if (replan(person, true))
            return true;
    }
    return false;
}

bool SimRobot::personOnPlace(const SimPerson& person) const
{
    return m_move.kind == RobotCommand::Kind::MoveToPlace &&
           dist(person.position(), m_move.placeAt) < person.radius() + m_config.radius + 0.15;
}

bool SimRobot::pathPassesPerson(const QList<QPointF>& path, const SimPerson& person) const
{
    const QPointF pp = person.position();
    const double clearance = person.radius() + m_config.radius + 0.02;
    for (qsizetype i = 1; i < path.size(); ++i)
        if (segmentDistance(pp, path[i - 1], path[i]) < clearance)
            return true;
    return path.size() == 1 && dist(pp, path.first()) < clearance;
}

bool SimRobot::personOnPathAhead(const SimPerson& person) const
{
    const QPointF pp = person.position();
    const double clearance = person.radius() + m_config.radius + 0.02;
    QPointF from = position();
    double left = kLookAhead;
    for (qsizetype i = m_move.next; i < m_move.path.size() && left > 0; ++i) {
        const QPointF to = m_move.path[i];
        if (segmentDistance(pp, from, to) < clearance)
            return true;
        left -= dist(from, to);
        from = to;
    }
    return false;
}

void SimRobot::update(double dt, const SimPerson& person)
{
    const Millis now = m_clock.now();
    m_signals.update();
    if (m_speech.id && now >= m_speech.endsAt)
        finish(m_speech.id, CommandStatus::State::Succeeded);
    const double trayStep = dt * 1000.0 / static_cast<double>(std::max<Millis>(1, m_config.trayTime));
    m_trayLevel = std::clamp(m_trayLevel + (m_trayUp ? trayStep : -trayStep), 0.0, 1.0);
    if (m_trayId && m_trayLevel == (m_trayUp ? 1.0 : 0.0))
        finish(m_trayId, CommandStatus::State::Succeeded);
    if (m_move.id)
        updateMove(dt, person);
    else
        brake(dt);
}

Millis SimRobot::nextChange() const
{
    if (m_move.id || m_trayId || m_trayLevel != (m_trayUp ? 1.0 : 0.0))
        return std::numeric_limits<Millis>::min();
    const Millis arm = m_arm ? m_arm->nextChange() : kNever;
    return std::min({m_speech.id ? m_speech.endsAt : kNever, m_signals.nextChange(), arm});
}

void SimRobot::updateMove(double dt, const SimPerson& person)
{
    if (finishedLate(dt))
        return;
    followPersonOnPlace(person);
    Move& m = m_move;
    const bool toPerson = m.kind == RobotCommand::Kind::MoveToPerson || m.besidePerson;
    if (m.path.isEmpty() && m.phase == Phase::Drive && !planFirst(person, toPerson))
        return;
    if (toPerson && m.phase != Phase::Turn && dist(person.position(), m.personAt) > kPersonMoved &&
        m_clock.now() - m.lastPlan >= kRetryEvery) {
        const Move keep = m;
        if (!chooseGoalNearPerson(person))
            m = keep;
    }
    switch (m.phase) {
    case Phase::Wait:
        updateWait(dt, person, toPerson);
        break;
    case Phase::Turn:
        updateTurn(dt, person, toPerson);
        break;
    case Phase::Drive:
        updateDrive(dt, person, toPerson);
        break;
    }
}

bool SimRobot::finishedLate(double dt)
{
    Move& m = m_move;
    if (m_clock.now() <= m.deadline)
        return false;
    brake(dt);
    finish(m.id, CommandStatus::State::Failed,
           m.blockedOnce || m.phase == Phase::Wait
               ? ts::words::Simulation::tr("The robot could not reach %1 in time: the way was blocked.")
                     .arg(m.name)
               : ts::words::Simulation::tr("The robot could not reach %1 in time.").arg(m.name));
    return true;
}

void SimRobot::followPersonOnPlace(const SimPerson& person)
{
    Move& m = m_move;
    if (!m.besidePerson && personOnPlace(person)) {
        // The person stands on the place (in the doorway, at the hall entrance): the robot goes as
        // close as is comfortable and waits beside them, facing them, instead of pushing in.
        m.besidePerson = true;
        m.path.clear();
    } else if (m.besidePerson && m.phase == Phase::Drive && !personOnPlace(person)) {
        // They moved away: the place is free again.
        m.besidePerson = false;
        m.goal = m.placeAt;
        m.path.clear();
    }
}

bool SimRobot::planFirst(const SimPerson& person, bool toPerson)
{
    Move& m = m_move;
    if (toPerson) {
        if (!chooseGoalNearPerson(person)) {
            m.phase = Phase::Wait;
            m.retryAt = m_clock.now() + kRetryEvery;
            m.blockedOnce = true;
        }
        return true;
    }
    Plan::Failure f = Plan::Failure::None;
    if (replan(person, true) || replan(person, false, &f))
        return true;
    QString why;
    switch (f) {
    case Plan::Failure::GoalBlocked:
        why =
            ts::words::Simulation::tr("it is too close to furniture or a wall for the robot to stand there");
        break;
    case Plan::Failure::StartBlocked:
        why = ts::words::Simulation::tr("the robot is stuck where it is");
        break;
    default:
        why = ts::words::Simulation::tr("there is no way there wide enough for the robot");
    }
    finish(m.id, CommandStatus::State::Failed,
           ts::words::Simulation::tr("The robot cannot reach %1: %2.").arg(m.name, why));
    return false;
}

void SimRobot::updateWait(double dt, const SimPerson& person, bool toPerson)
{
    Move& m = m_move;
    const Millis now = m_clock.now();
    brake(dt);
    if (now < m.retryAt)
        return;
    const bool ok = toPerson ? chooseGoalNearPerson(person) : replan(person, true);
    if (ok)
        m.phase = Phase::Drive;
    m.retryAt = now + kRetryEvery;
    m.progressFrom = position();
    m.progressAt = now;
}

void SimRobot::updateTurn(double dt, const SimPerson& person, bool toPerson)
{
    Move& m = m_move;
    const QPointF here = position();
    brake(dt);
    const double want = toPerson
                            ? std::atan2(person.position().y() - here.y(), person.position().x() - here.x())
                            : m.goalHeading;
    turnTowards(dt, want);
    if (std::abs(wrap(want - heading())) < kFacingTolerance && speed() < kStandingSpeed) {
        m_arrivedAt = m.placeId;
        finish(m.id, CommandStatus::State::Succeeded);
    }
}

void SimRobot::updateDrive(double dt, const SimPerson& person, bool toPerson)
{
    Move& m = m_move;
    const Millis now = m_clock.now();
    const QPointF here = position();
    const bool stuck =
        now - m.progressAt >= kProgressWindow && dist(here, m.progressFrom) < kProgressDistance;
    if (now - m.progressAt >= kProgressWindow) {
        m.progressFrom = here;
        m.progressAt = now;
    }
    if ((stuck || personOnPathAhead(person)) && now - m.lastPlan >= kReplanAtMost) {
        m.blockedOnce = true;
        const bool ok = toPerson ? chooseGoalNearPerson(person) : replan(person, true);
        if (!ok) {
            m.phase = Phase::Wait;
            m.retryAt = now + kRetryEvery;
            brake(dt);
            return;
        }
    }
    // Next waypoint: passed when close enough, the closer the slower we go.
    const double passAt = std::max(kPassAtLeast, speed() * kPassPerSpeed);
    while (m.next + 1 < m.path.size() && dist(here, m.path[m.next]) < passAt)
        ++m.next;
    const QPointF target = m.path.isEmpty() ? here : m.path[m.next];
    const bool last = m.next + 1 >= m.path.size();
    if (last && dist(here, target) < m_config.arriveTolerance) {
        m.phase = Phase::Turn;
        brake(dt);
        return;
    }
    double remaining = dist(here, target);
    if (!last) {
        // Slow down before a corner so the turn stays on the path: full speed on a straight line, down to
        // kCornerSlowest of it at a hairpin.
        const QPointF a = target - here, b = m.path[m.next + 1] - target;
        const double la = std::hypot(a.x(), a.y()), lb = std::hypot(b.x(), b.y());
        const double cosTurn = la > 1e-6 && lb > 1e-6 ? QPointF::dotProduct(a, b) / (la * lb) : 1.0;
        const double cornerSpeed =
            m_config.maxSpeed * std::clamp((cosTurn + kCornerEase) / (1 + kCornerEase), kCornerSlowest, 1.0);
        const double v = std::sqrt(cornerSpeed * cornerSpeed + 2 * m_config.maxAcceleration * remaining);
        remaining = v * v / (2 * m_config.maxAcceleration);
    }
    drive(dt, target, remaining);
}

void SimRobot::drive(double dt, const QPointF& target, double remaining)
{
    const QPointF here = position();
    const QPointF d = target - here;
    const double len = std::hypot(d.x(), d.y());
    const double a = m_config.maxAcceleration;
    double v =
        std::min({m_config.maxSpeed, std::sqrt(2 * a * std::max(0.0, remaining)) * kBrakeMargin, len / dt});
    const double want = std::atan2(d.y(), d.x());
    const double err = std::abs(wrap(want - heading()));
    v *= std::clamp(std::cos(err), kLeastHeadingSpeed, 1.0); // turn first, rather than crab sideways at speed
    const b2Vec2 cur = m_body->GetLinearVelocity();
    const b2Vec2 des(static_cast<float>(len > 1e-9 ? d.x() / len * v : 0),
                     static_cast<float>(len > 1e-9 ? d.y() / len * v : 0));
    b2Vec2 dv = des - cur;
    const float maxDv = static_cast<float>(a * dt);
    if (dv.Length() > maxDv)
        dv *= maxDv / dv.Length();
    m_body->SetLinearVelocity(cur + dv);
    m_body->SetAwake(true);
    if (len > 0.02)
        turnTowards(dt, want);
    else
        m_body->SetAngularVelocity(0);
}

void SimRobot::turnTowards(double dt, double want)
{
    const double err = wrap(want - heading());
    const double w = std::clamp(err / dt, -m_config.maxTurnRate, m_config.maxTurnRate);
    m_body->SetAngularVelocity(static_cast<float>(w));
    m_body->SetAwake(true);
}

void SimRobot::brake(double dt)
{
    const b2Vec2 cur = m_body->GetLinearVelocity();
    const float maxDv = static_cast<float>(m_config.maxAcceleration * dt);
    const float s = cur.Length();
    m_body->SetLinearVelocity(s <= maxDv ? b2Vec2(0, 0) : cur - (maxDv / s) * cur);
    if (!m_move.id || m_move.phase != Phase::Turn)
        m_body->SetAngularVelocity(0);
}

QString SimRobot::activity() const
{
    if (!m_move.id)
        return speaking() ? ts::words::Simulation::tr("Speaking")
                          : ts::words::Simulation::tr("Waiting for something to do");
    const bool toPerson = m_move.kind == RobotCommand::Kind::MoveToPerson;
    switch (m_move.phase) {
    case Phase::Wait:
        return ts::words::Simulation::tr("Waiting: the way to %1 is blocked").arg(m_move.name);
    case Phase::Turn:
        return toPerson ? ts::words::Simulation::tr("Turning to face the person")
                        : ts::words::Simulation::tr("Arriving at %1").arg(m_move.name);
    case Phase::Drive:
        break;
    }
    return toPerson ? ts::words::Simulation::tr("Coming to the person")
                    : ts::words::Simulation::tr("Going to %1").arg(m_move.name);
}

QList<QPointF> SimRobot::remainingPath() const
{
    if (!m_move.id || m_move.path.isEmpty())
        return {};
    QList<QPointF> out{position()};
    out += m_move.path.mid(m_move.next);
    return out;
}

} // namespace ts::sim
