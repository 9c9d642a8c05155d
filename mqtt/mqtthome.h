#pragma once
// MqttHome: everything a real home needs from the broker, made in one place for `teachshow run` and the
// window: the client, the bridge, the carers' channel and the sensor source (MqttWorld) with its robot:
// the MQTT robot, or the simulated (scripted) robot whose commands are still published.

#include "core/robot/scriptedrobot.h"
#include "mqtt/carerchannel.h"
#include "mqtt/mqttbridge.h"
#include "mqtt/mqttworld.h"

#include <memory>

namespace ts::mqtt {

class MqttHome
{
public:
    enum class RobotKind { Mqtt, Simulated };

    MqttHome(const MqttSettings& settings, SensorStore& store, const HouseModel& house, RobotKind robot);
    /// With a simulated robot of the caller's (the window's Box2D house), stepped by `step`.
    MqttHome(const MqttSettings& settings, SensorStore& store, const HouseModel& house, Robot& simulated,
             std::function<void(Millis)> step);
    /// Connects in the background; a reason naming the option when it cannot start at all.
    Status start();

    MqttClient& client() { return *m_client; }
    MqttBridge& bridge() { return *m_bridge; }
    MqttWorld& world() { return *m_world; }
    DeliveryChannel& carers() { return m_carers; }

private:
    std::unique_ptr<MqttClient> m_client;
    std::unique_ptr<MqttBridge> m_bridge;
    std::unique_ptr<ScriptedRobot> m_simulated;
    std::unique_ptr<MqttWorld> m_world;
    CarerChannel m_carers;
};

} // namespace ts::mqtt
