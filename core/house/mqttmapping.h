#pragma once
// The house file's "mqtt" field of a sensor (docs/house-format.md, docs/mqtt.md): which topic a real
// home publishes the sensor on and how its payload reads. Only the checking of what the file says lives
// here; the reading of messages is the bridge's (mqtt/payloadreader.h), so core knows nothing of MQTT.

#include "core/house/housemodel.h"
#include "core/util/result.h"

#include <QJsonObject>
#include <QJsonValue>

namespace ts::housefile {

/// Reads a sensor's "mqtt" object; a refusal names the field, for example
/// "sensors[3].mqtt.topic: may not hold + or # (name one topic, not a pattern)".
Result<SensorMapping> parseMapping(const QJsonValue& value, const QString& path);
QJsonObject serialiseMapping(const SensorMapping& mapping);

} // namespace ts::housefile
