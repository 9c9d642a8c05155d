#include "core/scenario/scriptedworld.h"

#include "core/clock/clock.h"
#include "core/store/sensorstore.h"
#include "core/util/faults.h"
#include "core/util/words.h"

#include <QLineF>
#include <algorithm>

namespace ts {

namespace {
constexpr double kSeatReach = 1.0; ///< metres from a place to the seat sensor it presses
constexpr Millis kDefaultPulse = 2 * kSecond;
} // namespace

ScriptedWorld::ScriptedWorld(SensorStore& sensors, const HouseModel& house, const Clock& clock)
    : m_sensors(sensors), m_house(house), m_clock(clock), m_robot(sensors, house, clock)
{
    m_person = house.person.startPoint.value_or(QPointF());
    faults::check(words::Store::tr("saving sensor %1").arg(sensorid::kPersonRoom),
                  m_sensors.set(sensorid::kPersonRoom, house.roomAt(m_person)));
    m_robot.setPersonLocator([this]() -> std::optional<QPointF> { return m_person; });
}

int ScriptedWorld::seatSensorNear(const QPointF& p) const
{
    int best = 0;
    double bestDist = kSeatReach;
    for (const HouseSensor& s : m_house.sensors) {
        if (s.type != QLatin1String("pressure"))
            continue;
        const double d = QLineF(p, QPointF(s.x, s.y)).length();
        if (d <= bestDist) {
            bestDist = d;
            best = s.id;
        }
    }
    return best;
}

Status ScriptedWorld::standUp()
{
    if (!m_seat)
        return {};
    const int seat = m_seat;
    m_seat = 0;
    if (auto r = m_sensors.set(seat, 0); !r)
        return fail(r.error());
    return {};
}

Status ScriptedWorld::moveTo(const ScriptEvent& e)
{
    QPointF target;
    int place = 0;
    if (e.placeId) {
        const HousePlace* p = m_house.place(e.placeId);
        if (!p)
            return fail(QStringLiteral("%1: there is no place %2").arg(e.source, QString::number(e.placeId)));
        target = QPointF(p->x, p->y);
        place = p->id;
    } else if (e.point) {
        target = *e.point;
    } else {
        return fail(QStringLiteral("%1: there is nowhere to go").arg(e.source));
    }
    if (Status s = standUp(); !s)
        return s;
    m_person = target;
    const int room = place ? m_house.place(place)->roomId : m_house.roomAt(target);
    return m_sensors.setMany(
        {{sensorid::kPersonPlace, double(place), {}}, {sensorid::kPersonRoom, double(room), {}}});
}

Status ScriptedWorld::apply(const ScriptEvent& e)
{
    switch (e.action) {
    case ScriptEvent::Action::Set:
        if (auto r = m_sensors.set(e.sensorId, e.value); !r)
            return fail(QStringLiteral("%1: %2").arg(e.source, r.error()));
        return {};
    case ScriptEvent::Action::Press: {
        if (auto r = m_sensors.set(e.sensorId, 1); !r)
            return fail(QStringLiteral("%1: %2").arg(e.source, r.error()));
        const HouseSensor* hs = m_house.sensor(e.sensorId);
        const Millis pulse = hs && hs->pulseSeconds > 0 ? Millis(hs->pulseSeconds * 1000) : kDefaultPulse;
        m_releases.append({e.sensorId, m_clock.now() + pulse});
        return {};
    }
    case ScriptEvent::Action::Walk:
        return moveTo(e);
    case ScriptEvent::Action::Sit:
    case ScriptEvent::Action::Lie: {
        if (Status s = moveTo(e); !s)
            return s;
        m_seat = seatSensorNear(m_person);
        if (m_seat)
            if (auto r = m_sensors.set(m_seat, 1); !r)
                return fail(r.error());
        return {};
    }
    case ScriptEvent::Action::Stand:
        return standUp();
    case ScriptEvent::Action::Tray:
        if (auto r = m_sensors.set(sensorid::kTrayFull, e.value); !r)
            return fail(r.error());
        return {};
    case ScriptEvent::Action::Answer:
        if (Status s = m_robot.answer(int(e.value)); !s)
            return fail(QStringLiteral("%1: %2").arg(e.source, s.error()));
        return {};
    case ScriptEvent::Action::PickUp:
    case ScriptEvent::Action::PutDown: {
        const Status s = e.action == ScriptEvent::Action::PickUp
                             ? m_robot.arm().pickUp(e.sensorId)
                             : m_robot.arm().putDown(e.sensorId, e.placeId);
        if (!s)
            return fail(QStringLiteral("%1: %2").arg(e.source, s.error()));
        return {};
    }
    }
    return {};
}

void ScriptedWorld::step(Millis)
{
    const Millis now = m_clock.now();
    for (int i = 0; i < m_releases.size();) {
        if (m_releases.at(i).at <= now) {
            faults::check(words::Store::tr("saving sensor %1").arg(m_releases.at(i).sensor),
                          m_sensors.set(m_releases.at(i).sensor, 0));
            m_releases.removeAt(i);
        } else {
            ++i;
        }
    }
    m_robot.update();
}

} // namespace ts

namespace ts {

Millis ScriptedWorld::nextChange() const
{
    Millis next = m_robot.nextChange();
    for (const Release& r : m_releases)
        next = std::min(next, r.at);
    return next;
}

} // namespace ts
