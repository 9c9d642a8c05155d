#pragma once
// Appliances: the house's switchable things (appliances, lights, taps, cupboard doors and drawers,
// doors, the toilet flush, the doorbell) with their state, at the positions of their sensors.
// A click toggles a two-state sensor; a momentary one (doorbell, flush) goes on and falls back after
// its pulse. Pressure sensors are not here: the person's body presses them. Every change goes to
// the sensor store at the clock's time.

#include "core/house/housemodel.h"
#include "core/util/result.h"
#include "core/util/timeutil.h"

#include <QList>
#include <QPointF>

namespace ts {
class SensorStore;
}

namespace ts::sim {

struct Device
{
    int sensorId = 0;
    QString name;
    QString type;
    QString looks; ///< the house file's picture for it, empty to guess (thingpainter.h)
    QPointF at;
    QString furniture;  ///< key of the furniture it is part of
    int doorIndex = -1; ///< the house's door (doors[]) this contact belongs to, if any
    bool momentary = false;
    Millis pulse = 0;
    double value = 0;
    Millis offAt = 0; ///< momentary: when it falls back
};

class Appliances
{
public:
    Appliances(const HouseModel& house, SensorStore& store);

    const QList<Device>& devices() const { return m_devices; }
    const Device* device(int sensorId) const;
    /// The device nearest to p within `tolerance` metres (its sensor's spot or its doorway); 0 if none.
    int deviceAt(const QPointF& p, double tolerance) const;

    /// Switches a two-state device over, or presses a momentary one.
    Status toggle(int sensorId);
    /// Sets a device's value (a momentary device set active falls back after its pulse).
    Status set(int sensorId, double value);
    /// Lets momentary devices fall back once their pulse is over.
    void update();
    /// When update() will next let a momentary device fall back (0: none is on).
    Millis nextExpiry() const { return m_nextExpiry; }
    /// A real home: takes every device's state from its sensor, writing nothing.
    void follow();
    /// Values of every device in a fixed order, for the state hash.
    QList<double> values() const;

private:
    Device* find(int sensorId);

    const HouseModel& m_house;
    SensorStore& m_store;
    QList<Device> m_devices;
    Millis m_nextExpiry = 0; // earliest offAt of a momentary device that is on; 0 none
};

} // namespace ts::sim
