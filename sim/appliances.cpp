#include "sim/appliances.h"

#include "core/house/housefile.h"
#include "core/store/sensorstore.h"
#include "core/util/faults.h"
#include "core/util/words.h"
#include "sim/clearancemap.h"

#include <cmath>
#include <limits>

namespace ts::sim {

Appliances::Appliances(const HouseModel& house, SensorStore& store) : m_house(house), m_store(store)
{
    for (const HouseSensor& s : house.sensors) {
        const auto defaults = housefile::typeDefaults(s.type);
        if (defaults && defaults->pressedByPerson)
            continue;
        Device d;
        d.sensorId = s.id;
        d.name = s.name;
        d.type = s.type;
        d.looks = s.looks;
        d.at = {s.x, s.y};
        d.furniture = s.furniture;
        d.momentary = s.momentary;
        d.pulse = static_cast<Millis>(std::llround(s.pulseSeconds * 1000));
        for (qsizetype i = 0; i < house.doors.size(); ++i)
            if (house.doors[i].sensorId == s.id)
                d.doorIndex = static_cast<int>(i);
        if (const auto v = store.value(s.id))
            d.value = *v;
        if (d.momentary && d.value != 0) { // left on by an earlier run: let it fall back
            d.offAt = store.clock().now() + d.pulse;
            m_nextExpiry = m_nextExpiry ? std::min(m_nextExpiry, d.offAt) : d.offAt;
        }
        m_devices.append(d);
    }
}

const Device* Appliances::device(int sensorId) const
{
    for (const Device& d : m_devices)
        if (d.sensorId == sensorId)
            return &d;
    return nullptr;
}

Device* Appliances::find(int sensorId)
{
    for (Device& d : m_devices)
        if (d.sensorId == sensorId)
            return &d;
    return nullptr;
}

int Appliances::deviceAt(const QPointF& p, double tolerance) const
{
    int best = 0;
    double bestDistance = std::numeric_limits<double>::max();
    for (const Device& d : m_devices) {
        double dd = std::hypot(p.x() - d.at.x(), p.y() - d.at.y());
        if (d.doorIndex >= 0) {
            const HouseDoor& door = m_house.doors[d.doorIndex];
            dd = std::min(dd, segmentDistance(p, door.from, door.to));
        }
        if (dd <= tolerance && dd < bestDistance) {
            bestDistance = dd;
            best = d.sensorId;
        }
    }
    return best;
}

Status Appliances::toggle(int sensorId)
{
    const Device* d = device(sensorId);
    if (!d)
        return fail(
            ts::words::Simulation::tr("Sensor %1 is not something that can be switched.").arg(sensorId));
    // The store is the truth: something else (the window's sensor table) may have set it meanwhile.
    const double now = m_store.value(sensorId).value_or(d->value);
    return set(sensorId, d->momentary ? 1.0 : (now != 0 ? 0.0 : 1.0));
}

Status Appliances::set(int sensorId, double value)
{
    Device* d = find(sensorId);
    if (!d)
        return fail(
            ts::words::Simulation::tr("Sensor %1 is not something that can be switched.").arg(sensorId));
    auto r = m_store.set(sensorId, value);
    if (!r)
        return fail(r.error());
    d->value = value;
    if (d->momentary && value != 0) {
        d->offAt = m_store.clock().now() + d->pulse;
        m_nextExpiry = m_nextExpiry ? std::min(m_nextExpiry, d->offAt) : d->offAt;
    }
    return {};
}

void Appliances::update()
{
    const Millis now = m_store.clock().now();
    if (!m_nextExpiry || now < m_nextExpiry)
        return;
    m_nextExpiry = 0;
    QList<SensorUpdate> off;
    for (Device& d : m_devices) {
        if (!d.momentary || d.value == 0)
            continue;
        if (d.offAt <= now) {
            d.value = 0;
            off.append(SensorUpdate{d.sensorId, 0, std::nullopt});
        } else {
            m_nextExpiry = m_nextExpiry ? std::min(m_nextExpiry, d.offAt) : d.offAt;
        }
    }
    if (!off.isEmpty())
        faults::check(ts::words::Store::tr("switching off the appliances whose time is up"),
                      m_store.setMany(off));
}

void Appliances::follow()
{
    for (Device& d : m_devices) {
        d.value = m_store.value(d.sensorId).value_or(0);
        d.offAt = 0;
    }
    m_nextExpiry = 0;
}

QList<double> Appliances::values() const
{
    QList<double> v;
    v.reserve(m_devices.size());
    for (const Device& d : m_devices)
        v.append(d.value);
    return v;
}

} // namespace ts::sim
