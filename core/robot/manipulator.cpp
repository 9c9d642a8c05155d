#include "core/robot/manipulator.h"

#include "core/clock/clock.h"
#include "core/house/houseobjects.h"
#include "core/store/sensorstore.h"
#include "core/util/words.h"

#include <cmath>
#include <limits>

namespace ts {

using words::Simulation;

Manipulator::Manipulator(SensorStore& sensors, const HouseModel& house, const Clock& clock)
    : m_sensors(sensors), m_house(house), m_clock(clock)
{
}

bool Manipulator::handles(RobotCommand::Kind kind)
{
    return kind == RobotCommand::Kind::Grasp || kind == RobotCommand::Kind::Put ||
           kind == RobotCommand::Kind::HandOver || kind == RobotCommand::Kind::Receive;
}

double Manipulator::where(int object) const
{
    if (!m_house.object(object))
        return 0;
    return m_sensors.value(object).value_or(m_house.object(object)->placeId);
}

QList<int> Manipulator::onTray() const
{
    QList<int> out;
    for (const HouseObject& o : m_house.objects)
        if (where(o.id) == houseobjects::kOnTray)
            out << o.id;
    return out;
}

QString Manipulator::objectName(int object) const
{
    const QString label = m_house.objectLabel(object); // as a carer reads and hears it
    return label.isEmpty() ? QString::number(object) : label;
}

QString Manipulator::whereWords(int object) const
{
    const double w = where(object);
    if (w == houseobjects::kOnTray)
        return Simulation::tr("it is on my tray");
    if (w == houseobjects::kWithPerson)
        return Simulation::tr("you have it");
    const HousePlace* p = m_house.place(int(w));
    return p ? Simulation::tr("it is at the %1").arg(m_house.placeLabel(p->id))
             : Simulation::tr("nobody knows where it is");
}

QString Manipulator::problem(const RobotCommand& c) const
{
    const HouseObject* o = m_house.object(c.object);
    if (!o)
        return Simulation::tr("there is no such object in the house");
    const QString name = objectName(c.object);
    const double w = where(c.object);
    const int here = m_body.place ? m_body.place() : 0;
    switch (c.kind) {
    case RobotCommand::Kind::Grasp:
        if (!o->graspable)
            return Simulation::tr("my arm cannot pick up the %1").arg(name);
        if (here == 0 || w != here)
            return Simulation::tr("the %1 is not here: %2").arg(name, whereWords(c.object));
        if (onTray().size() >= houseobjects::kTrayCapacity)
            return Simulation::tr("my tray is full");
        return {};
    case RobotCommand::Kind::Put:
        if (w != houseobjects::kOnTray)
            return Simulation::tr("the %1 is not on my tray").arg(name);
        if (here == 0)
            return Simulation::tr("I am not at a place where I can put it down");
        if (!o->graspable)
            return Simulation::tr("my arm cannot lift the %1 off the tray").arg(name);
        return {};
    case RobotCommand::Kind::HandOver:
        if (w != houseobjects::kOnTray)
            return Simulation::tr("the %1 is not on my tray").arg(name);
        return {};
    case RobotCommand::Kind::Receive:
        if (w != houseobjects::kOnTray && onTray().size() >= houseobjects::kTrayCapacity)
            return Simulation::tr("my tray is full");
        return {};
    default:
        return {};
    }
}

void Manipulator::start(quint64 id, const RobotCommand& c)
{
    m_status.insert(id, CommandStatus{CommandStatus::State::Running, {}});
    if (const QString why = problem(c); !why.isEmpty())
        return finish(id, CommandStatus::State::Failed, why);
    const Millis now = m_clock.now();
    Running r{c, now, -1};
    const QString name = objectName(c.object);
    switch (c.kind) {
    case RobotCommand::Kind::Grasp:
        r.endsAt = now + kGraspTime;
        break;
    case RobotCommand::Kind::Put:
        r.endsAt = now + kPutTime;
        break;
    case RobotCommand::Kind::HandOver:
    case RobotCommand::Kind::Receive:
        if (c.kind == RobotCommand::Kind::Receive && where(c.object) == houseobjects::kOnTray)
            return finish(id, CommandStatus::State::Succeeded);
        r.endsAt = now + (c.timeout > 0 ? c.timeout : kOfferTimeout);
        if (m_body.tray)
            m_body.tray(true);
        if (m_body.say)
            m_body.say(c.kind == RobotCommand::Kind::HandOver
                           ? Simulation::tr("Here is the %1.").arg(name)
                           : Simulation::tr("Please put the %1 on my tray.").arg(name));
        break;
    default:
        break;
    }
    m_running.insert(id, r);
}

CommandStatus Manipulator::status(quint64 id) const
{
    return m_status.value(id, CommandStatus{CommandStatus::State::Unknown, {}});
}

void Manipulator::finish(quint64 id, CommandStatus::State state, const QString& reason)
{
    auto it = m_status.find(id);
    if (it == m_status.end() || it->state != CommandStatus::State::Running)
        return;
    *it = CommandStatus{state, reason};
    m_running.remove(id);
}

void Manipulator::cancel(quint64 id)
{
    finish(id, CommandStatus::State::Cancelled, Simulation::tr("It was cancelled."));
}

void Manipulator::cancelAll()
{
    const QList<quint64> ids = m_running.keys();
    for (quint64 id : ids)
        cancel(id);
}

bool Manipulator::personNear() const
{
    const std::optional<QPointF> p = m_body.person ? m_body.person() : std::nullopt;
    if (!p || !m_body.position)
        return false;
    const QPointF r = m_body.position();
    return std::hypot(p->x() - r.x(), p->y() - r.y()) <= kReach;
}

Status Manipulator::move(int object, double to)
{
    const bool wasLoaded = !onTray().isEmpty();
    if (auto r = m_sensors.set(object, to); !r)
        return fail(r.error());
    const bool loaded = !onTray().isEmpty();
    if (loaded != wasLoaded)
        if (auto r = m_sensors.set(sensorid::kTrayFull, loaded ? 1 : 0); !r)
            return fail(r.error());
    return {};
}

Millis Manipulator::nextChange() const
{
    Millis next = kNever;
    for (const Running& r : m_running) {
        if (r.command.kind == RobotCommand::Kind::Grasp || r.command.kind == RobotCommand::Kind::Put)
            next = std::min(next, r.endsAt);
        else
            return std::numeric_limits<Millis>::min(); // the person's nearness is watched step by step
    }
    return next;
}

void Manipulator::update()
{
    if (m_running.isEmpty())
        return;
    const Millis now = m_clock.now();
    const bool near = personNear();
    const QList<quint64> ids = m_running.keys();
    for (quint64 id : ids) {
        Running& r = m_running[id];
        const int object = r.command.object;
        const QString name = objectName(object);
        const double w = where(object);
        switch (r.command.kind) {
        case RobotCommand::Kind::Grasp:
        case RobotCommand::Kind::Put: {
            if (now < r.endsAt)
                break;
            const QString why = problem(r.command); // the person may have moved it meanwhile
            if (!why.isEmpty()) {
                finish(id, CommandStatus::State::Failed, why);
                break;
            }
            const double to =
                r.command.kind == RobotCommand::Kind::Grasp ? houseobjects::kOnTray : double(m_body.place());
            if (Status s = move(object, to); !s)
                finish(id, CommandStatus::State::Failed, s.error());
            else
                finish(id, CommandStatus::State::Succeeded);
            break;
        }
        case RobotCommand::Kind::HandOver:
        case RobotCommand::Kind::Receive: {
            const bool offer = r.command.kind == RobotCommand::Kind::HandOver;
            const bool done = offer ? w != houseobjects::kOnTray : w == houseobjects::kOnTray;
            if (done) { // a click or a script did it
                if (offer && m_body.tray)
                    m_body.tray(false);
                finish(id, CommandStatus::State::Succeeded);
                break;
            }
            // The person hands over when near the robot (and, to give it, near what they give).
            const int room = m_house.roomAt(m_body.position ? m_body.position() : QPointF());
            const HousePlace* at = m_house.place(int(w));
            const bool canGive = w == houseobjects::kWithPerson || (at && at->roomId == room);
            const bool ready = near && (offer || canGive);
            r.nearSince = ready ? (r.nearSince < 0 ? now : r.nearSince) : -1;
            if (ready && now - r.nearSince >= kHandTime) {
                if (Status s = move(object, offer ? houseobjects::kWithPerson : houseobjects::kOnTray); !s) {
                    finish(id, CommandStatus::State::Failed, s.error());
                    break;
                }
                if (offer && m_body.tray)
                    m_body.tray(false);
                finish(id, CommandStatus::State::Succeeded);
            } else if (now >= r.endsAt) {
                finish(id, CommandStatus::State::Failed,
                       offer ? Simulation::tr("you did not take the %1").arg(name)
                             : Simulation::tr("nobody put the %1 on my tray").arg(name));
            }
            break;
        }
        default:
            break;
        }
    }
}

Status Manipulator::pickUp(int object)
{
    const HouseObject* o = m_house.object(object);
    if (!o)
        return fail(Simulation::tr("there is no object %1 in the house").arg(object));
    if (where(object) == houseobjects::kWithPerson)
        return fail(Simulation::tr("you already hold the %1").arg(objectName(o->id)));
    return move(object, houseobjects::kWithPerson);
}

Status Manipulator::putDown(int object, int place)
{
    const HouseObject* o = m_house.object(object);
    if (!o)
        return fail(Simulation::tr("there is no object %1 in the house").arg(object));
    if (place == houseobjects::kOnTray) {
        if (where(object) != houseobjects::kOnTray && onTray().size() >= houseobjects::kTrayCapacity)
            return fail(Simulation::tr("the robot's tray is full"));
    } else if (!m_house.place(place)) {
        return fail(Simulation::tr("there is no place %1 in the house").arg(place));
    }
    return move(object, place);
}

} // namespace ts
