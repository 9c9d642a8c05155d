#include "core/robot/scriptedrobot.h"

#include "core/clock/clock.h"
#include "core/store/sensorstore.h"
#include "core/util/faults.h"
#include "core/util/words.h"

#include <QLineF>
#include <cmath>

namespace ts {

ScriptedRobot::ScriptedRobot(SensorStore& sensors, const HouseModel& house, const Clock& clock)
    : m_sensors(sensors), m_house(house), m_clock(clock), m_signals(&sensors, clock),
      m_arm(sensors, house, clock)
{
    m_arm.setBody({[this] { return int(m_sensors.value(sensorid::kRobotPlace).value_or(0)); },
                   [this] { return position(); }, [this] { return m_person ? m_person() : std::nullopt; },
                   [this](bool up) { setSensor(sensorid::kTrayRaised, up ? 1 : 0); },
                   [this](const QString& words) { start(RobotCommand::say(words)); }});
    const HousePlace* start = house.place(house.robot.startPlace);
    if (start) {
        m_position = QPointF(start->x, start->y);
        setSensor(sensorid::kRobotPlace, start->id);
        setSensor(sensorid::kRobotRoom, start->roomId);
    }
}

ScriptedRobot::Channel ScriptedRobot::channelOf(RobotCommand::Kind k)
{
    switch (k) {
    case RobotCommand::Kind::MoveToPlace:
    case RobotCommand::Kind::MoveToPerson:
        return Channel::Base;
    case RobotCommand::Kind::Say:
        return Channel::Speech;
    case RobotCommand::Kind::Tray:
        return Channel::Tray;
    case RobotCommand::Kind::Light:
    case RobotCommand::Kind::Gesture:
    case RobotCommand::Kind::Ask:
    case RobotCommand::Kind::Face:
    case RobotCommand::Kind::Offer:
    case RobotCommand::Kind::Grasp:
    case RobotCommand::Kind::Put:
    case RobotCommand::Kind::HandOver:
    case RobotCommand::Kind::Receive:
        break; // RobotSignals and the Manipulator run these
    }
    return Channel::Base;
}

Millis ScriptedRobot::speechTime(const QString& text)
{
    const qsizetype words = text.split(QLatin1Char(' '), Qt::SkipEmptyParts).size();
    return Millis(words * 400) + kSecond;
}

void ScriptedRobot::setSensor(int id, double value, const QString* text)
{
    if (!m_sensors.contains(id))
        return;
    faults::check(words::Store::tr("saving sensor %1").arg(id),
                  text ? m_sensors.set(id, value, *text) : m_sensors.set(id, value));
}

int ScriptedRobot::nearestRobotPlace(const QPointF& p) const
{
    int best = 0;
    double bestDist = 1e18;
    for (const HousePlace& place : m_house.places) {
        if (!place.robot)
            continue;
        const double d = QLineF(p, QPointF(place.x, place.y)).length();
        if (d < bestDist) {
            bestDist = d;
            best = place.id;
        }
    }
    return best;
}

void ScriptedRobot::setUnreachable(int placeId, bool blocked)
{
    if (blocked)
        m_blocked.insert(placeId);
    else
        m_blocked.remove(placeId);
}

QPointF ScriptedRobot::position() const
{
    auto it = m_active.constFind(int(Channel::Base));
    if (it == m_active.constEnd())
        return m_position;
    const Running& r = m_commands.value(*it);
    const Millis span = std::max<Millis>(1, r.endsAt - r.startedAt);
    const double f = std::clamp(double(m_clock.now() - r.startedAt) / double(span), 0.0, 1.0);
    return r.from + (r.to - r.from) * f;
}

quint64 ScriptedRobot::start(const RobotCommand& command)
{
    if (RobotSignals::handles(command.kind)) {
        const quint64 id = m_next++;
        m_signals.start(id, command);
        return id;
    }
    if (Manipulator::handles(command.kind)) {
        const quint64 id = m_next++;
        m_arm.start(id, command);
        return id;
    }
    const Millis now = m_clock.now();
    const Channel ch = channelOf(command.kind);
    if (auto it = m_active.constFind(int(ch)); it != m_active.constEnd())
        cancel(*it);
    const quint64 id = m_next++;
    Running r;
    r.command = command;
    r.startedAt = now;
    r.status.state = CommandStatus::State::Running;
    auto failNow = [&](const QString& reason) {
        r.status = {CommandStatus::State::Failed, reason};
        r.endsAt = now;
        m_commands.insert(id, r);
        return id;
    };
    switch (command.kind) {
    case RobotCommand::Kind::MoveToPlace:
    case RobotCommand::Kind::MoveToPerson: {
        QPointF target;
        int place = 0;
        if (command.kind == RobotCommand::Kind::MoveToPlace) {
            const HousePlace* p = m_house.place(command.placeId);
            if (!p || !p->robot)
                return failNow(QStringLiteral("the robot cannot go to place %1").arg(command.placeId));
            if (m_blocked.contains(p->id))
                return failNow(QStringLiteral("the %1 cannot be reached: the way is blocked")
                                   .arg(m_house.placeLabel(p->id)));
            target = QPointF(p->x, p->y);
            place = p->id;
        } else {
            const std::optional<QPointF> person = m_person ? m_person() : std::nullopt;
            if (!person)
                return failNow(QStringLiteral("the robot does not know where the person is"));
            place = nearestRobotPlace(*person);
            const HousePlace* p = m_house.place(place);
            if (!p)
                return failNow(QStringLiteral("there is no place near the person the robot can go to"));
            if (m_blocked.contains(p->id))
                return failNow(QStringLiteral("the %1 cannot be reached: the way is blocked")
                                   .arg(m_house.placeLabel(p->id)));
            target = QPointF(p->x, p->y);
        }
        r.from = position();
        r.to = target;
        r.place = place;
        const Millis travel = Millis(std::ceil(QLineF(r.from, r.to).length() / kSpeed * 1000.0));
        const Millis timeout = command.timeout > 0 ? command.timeout : kMoveTimeout;
        r.failsAtEnd = travel > timeout;
        r.endsAt = now + std::min(travel, timeout);
        m_position = r.from;
        setSensor(sensorid::kRobotMoving, 1);
        setSensor(sensorid::kRobotPlace, 0);
        break;
    }
    case RobotCommand::Kind::Tray:
        r.endsAt = now + kTrayTime;
        break;
    case RobotCommand::Kind::Say: {
        r.endsAt = now + speechTime(command.text);
        setSensor(sensorid::kRobotSpeaking, 1, &command.text);
        break;
    }
    default:
        break;
    }
    m_commands.insert(id, r);
    m_active.insert(int(ch), id);
    return id;
}

CommandStatus ScriptedRobot::status(quint64 id) const
{
    if (m_signals.knows(id))
        return m_signals.status(id);
    if (m_arm.knows(id))
        return m_arm.status(id);
    auto it = m_commands.constFind(id);
    return it == m_commands.constEnd()
               ? CommandStatus{CommandStatus::State::Unknown, QStringLiteral("no such command")}
               : it->status;
}

void ScriptedRobot::finish(quint64 id, Running& r, CommandStatus::State state, const QString& reason)
{
    r.status = {state, reason};
    const Channel ch = channelOf(r.command.kind);
    if (m_active.value(int(ch)) == id)
        m_active.remove(int(ch));
    switch (ch) {
    case Channel::Base: {
        const bool arrived = state == CommandStatus::State::Succeeded;
        const Millis span = std::max<Millis>(1, r.endsAt - r.startedAt);
        const double f =
            arrived ? 1.0 : std::clamp(double(m_clock.now() - r.startedAt) / double(span), 0.0, 1.0);
        m_position = r.from + (r.to - r.from) * f;
        setSensor(sensorid::kRobotMoving, 0);
        if (arrived) {
            setSensor(sensorid::kRobotPlace, r.place);
            if (const HousePlace* p = m_house.place(r.place))
                setSensor(sensorid::kRobotRoom, p->roomId);
        } else {
            setSensor(sensorid::kRobotRoom, m_house.roomAt(m_position));
        }
        break;
    }
    case Channel::Speech: {
        const QString none;
        setSensor(sensorid::kRobotSpeaking, 0, &none);
        break;
    }
    case Channel::Tray:
        if (state == CommandStatus::State::Succeeded)
            setSensor(sensorid::kTrayRaised, r.command.raise ? 1 : 0);
        break;
    }
}

void ScriptedRobot::cancel(quint64 id)
{
    if (m_signals.knows(id))
        return m_signals.cancel(id);
    if (m_arm.knows(id))
        return m_arm.cancel(id);
    auto it = m_commands.find(id);
    if (it == m_commands.end() || it->status.finished())
        return;
    finish(id, *it, CommandStatus::State::Cancelled);
}

void ScriptedRobot::cancelAll()
{
    m_signals.cancelAll();
    m_arm.cancelAll();
    for (auto it = m_commands.begin(); it != m_commands.end(); ++it)
        if (!it->status.finished())
            finish(it.key(), *it, CommandStatus::State::Cancelled);
}

Millis ScriptedRobot::nextChange() const
{
    Millis next = std::min(m_signals.nextChange(), m_arm.nextChange());
    for (const Running& r : m_commands)
        if (!r.status.finished())
            next = std::min(next, r.endsAt);
    return next;
}

void ScriptedRobot::update()
{
    m_signals.update();
    m_arm.update();
    const Millis now = m_clock.now();
    for (auto it = m_commands.begin(); it != m_commands.end(); ++it) {
        Running& r = *it;
        if (r.status.finished() || now < r.endsAt)
            continue;
        if (r.failsAtEnd)
            finish(it.key(), r, CommandStatus::State::Failed,
                   QStringLiteral("the robot gave up after %1: the place is too far")
                       .arg(housetime::formatDuration(r.endsAt - r.startedAt)));
        else
            finish(it.key(), r, CommandStatus::State::Succeeded);
    }
    // Forget commands finished long ago, so a long run does not grow.
    for (auto it = m_commands.begin(); it != m_commands.end();)
        it = it->status.finished() && now - it->endsAt > kHour ? m_commands.erase(it) : std::next(it);
}

} // namespace ts
