#pragma once
// Reading a real home's MQTT payloads as sensor values (docs/mqtt.md): Zigbee2MQTT's JSON
// ({"contact": false} → Open), plain words (ON/OFF, open/closed, true/false) and numbers with a
// threshold (a plug's watts above 5 → On). Pure functions, so every case is tested without a broker.
// A payload that cannot be read comes back as a reason in plain words, and nothing is changed.

#include "core/house/housemodel.h"
#include "core/store/sensor.h"
#include "core/util/result.h"

#include <QByteArray>

namespace ts::mqtt {

/// Reads a message on a sensor's mapped topic as its value (1 active, 0 inactive).
Result<double> readMapped(const SensorMapping& mapping, const QByteArray& payload, const SensorState& sensor);
/// Reads a `<prefix>/house/<sensor>/set` payload: one of the sensor's own words ("On", "Occupied"), a
/// common word (ON/OFF, open/closed, true/false, yes/no) or a number. House sensors are two-state, so
/// any number but 0 is active for them; other sensors (places, counters) take the number as it is.
Result<double> readSetValue(const QByteArray& payload, const SensorState& sensor);
/// The payload as it may be quoted in a log line: printable, at most 60 characters.
QString quotedPayload(const QByteArray& payload);

} // namespace ts::mqtt
