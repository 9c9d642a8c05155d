#include "mqtt/mqttworld.h"

#include "mqtt/payloadreader.h"

namespace ts::mqtt {

MqttWorld::MqttWorld(MqttBridge& bridge, SensorStore& store, const HouseModel& house)
    : m_bridge(bridge), m_robot(std::make_unique<MqttRobot>(bridge.client(), store, house))
{
    bridge.setRobotStatusHandler([this, &bridge](const MqttMessage& m) {
        if (Status s = m_robot->handleStatus(m.payload); !s)
            emit bridge.logLine(QStringLiteral("MQTT: %1: the robot's answer \"%2\" cannot be used: %3")
                                    .arg(m.topic, quotedPayload(m.payload), s.error()));
    });
}

MqttWorld::MqttWorld(MqttBridge& bridge, Robot& robot, const HouseModel& house,
                     std::function<void(Millis)> update)
    : m_bridge(bridge), m_mirror(std::make_unique<CommandMirror>(robot, bridge.client(), house)),
      m_update(std::move(update))
{
}

Robot& MqttWorld::robot()
{
    if (m_robot)
        return *m_robot;
    return *m_mirror;
}

Status MqttWorld::apply(const ScriptEvent&)
{
    return fail(QStringLiteral("a real home is not scripted: its sensors come from the broker"));
}

void MqttWorld::step(Millis dt)
{
    m_bridge.pump();
    if (m_robot)
        m_robot->update();
    if (m_update)
        m_update(dt);
}

} // namespace ts::mqtt
