#pragma once
// The command line's MQTT options, shared by `teachshow run` and the window: --mqtt mqtt://HOST:PORT,
// --mqtt-prefix, --mqtt-user, --mqtt-password-file, --mqtt-cafile, --mqtt-stale-after, --robot sim|mqtt.
// The password is only ever read from its file (docs/mqtt.md).

#include "mqtt/mqtthome.h"
#include "mqtt/mqttsettings.h"

#include <QCommandLineParser>
#include <optional>

namespace ts::app {

void addMqttOptions(QCommandLineParser& parser);

struct MqttChoice
{
    mqtt::MqttSettings settings;
    mqtt::MqttHome::RobotKind robot = mqtt::MqttHome::RobotKind::Mqtt;
};

/// What the options ask for: nothing without --mqtt; a reason naming the option when one is wrong.
Result<std::optional<MqttChoice>> mqttChoice(const QCommandLineParser& parser);

} // namespace ts::app
