#pragma once
// The topics and payloads the bridge publishes (docs/mqtt.md is their reference): sensor states,
// Home Assistant discovery, robot commands and messages to carers. One place, so the documentation,
// the bridge and the tests agree on every field.

#include "core/robot/robot.h"
#include "core/store/sensor.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

namespace ts {
struct HouseModel;
struct OutboxMessage;
} // namespace ts

namespace ts::mqtt {

namespace topic {
QString status(const QString& prefix);                        ///< <prefix>/status: online / offline
QString state(const QString& prefix, int sensorId);           ///< <prefix>/state/<id>
QString setPattern(const QString& prefix);                    ///< <prefix>/house/+/set
QString robotCommand(const QString& prefix);                  ///< <prefix>/robot/command
QString robotStatus(const QString& prefix);                   ///< <prefix>/robot/status
QString carer(const QString& prefix, const QString& contact); ///< <prefix>/carer/<contact>
/// homeassistant/binary_sensor/<node>/sensor_<id>/config
QString discovery(const QString& discoveryPrefix, const QString& prefix, int sensorId);
/// The <sensor> of <prefix>/house/<sensor>/set, or empty when the topic is not one.
QString setTarget(const QString& prefix, const QString& topic);
} // namespace topic

/// {"name", "value", "word", "changed_at", "stale"}: one sensor's state, published retained.
QByteArray stateJson(const SensorState& sensor, bool stale);
/// Home Assistant MQTT discovery: the sensor as a binary sensor reading its state topic.
QByteArray discoveryJson(const SensorState& sensor, const QString& prefix);
/// {"id", "do", ...the action's fields of docs/behaviour-format.md}.
QJsonObject robotCommandJson(quint64 id, const RobotCommand& command, const HouseModel& house);
/// {"id", "at", "contact", "message", "behaviour"}.
QByteArray carerJson(const OutboxMessage& message);
/// House time as ISO 8601 without a zone ("2026-12-14T08:00:00.000"): the house's wall clock.
QString isoTime(Millis t);

} // namespace ts::mqtt
