#pragma once
// MqttWorld: a real home as the runtime's sensor source (a World, like the Box2D house): each step
// stores what the broker delivered since the last one and lets the robot catch up. The robot is the MQTT
// robot, or another robot (the simulated one) whose commands are mirrored on <prefix>/robot/command.
// A real home has no script: script events are refused in words.

#include "core/scenario/world.h"
#include "mqtt/mqttbridge.h"
#include "mqtt/mqttrobot.h"

#include <functional>
#include <memory>

namespace ts::mqtt {

class MqttWorld : public World
{
public:
    /// The MQTT robot answers on <prefix>/robot/status.
    MqttWorld(MqttBridge& bridge, SensorStore& store, const HouseModel& house);
    /// Another robot acts; `update` is called every step with its length (the scripted robot's update(),
    /// or the Box2D house's step in the window).
    MqttWorld(MqttBridge& bridge, Robot& robot, const HouseModel& house, std::function<void(Millis)> update);

    Robot& robot() override;
    Status apply(const ScriptEvent& event) override;
    void step(Millis dt) override;
    Millis stepSize() const override { return 20; }

    /// Called every step with its length, after the broker's news is stored (the window steps its drawing).
    void setUpdate(std::function<void(Millis)> update) { m_update = std::move(update); }

    MqttBridge& bridge() { return m_bridge; }
    /// The MQTT robot; null when another robot acts.
    MqttRobot* mqttRobot() { return m_robot.get(); }

private:
    MqttBridge& m_bridge;
    std::unique_ptr<MqttRobot> m_robot;
    std::unique_ptr<CommandMirror> m_mirror;
    std::function<void(Millis)> m_update;
};

} // namespace ts::mqtt
