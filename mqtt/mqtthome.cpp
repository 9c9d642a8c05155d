#include "mqtt/mqtthome.h"

#include "core/store/sensorstore.h"

namespace ts::mqtt {

MqttHome::MqttHome(const MqttSettings& settings, SensorStore& store, const HouseModel& house, RobotKind robot)
    : m_client(std::make_unique<MqttClient>(settings)),
      m_bridge(std::make_unique<MqttBridge>(*m_client, store, house)), m_carers(*m_client)
{
    if (robot == RobotKind::Mqtt) {
        m_world = std::make_unique<MqttWorld>(*m_bridge, store, house);
    } else {
        m_simulated = std::make_unique<ScriptedRobot>(store, house, store.clock());
        // Where the person is, the real house says: the place its sensors put them at.
        m_simulated->setPersonLocator([&store, &house]() -> std::optional<QPointF> {
            const HousePlace* p = house.place(int(store.value(sensorid::kPersonPlace).value_or(0)));
            return p ? std::optional<QPointF>(QPointF(p->x, p->y)) : std::nullopt;
        });
        m_world = std::make_unique<MqttWorld>(*m_bridge, *m_simulated, house,
                                              [this](Millis) { m_simulated->update(); });
    }
}

MqttHome::MqttHome(const MqttSettings& settings, SensorStore& store, const HouseModel& house,
                   Robot& simulated, std::function<void(Millis)> step)
    : m_client(std::make_unique<MqttClient>(settings)),
      m_bridge(std::make_unique<MqttBridge>(*m_client, store, house)),
      m_world(std::make_unique<MqttWorld>(*m_bridge, simulated, house, std::move(step))), m_carers(*m_client)
{
}

Status MqttHome::start()
{
    return m_client->start();
}

} // namespace ts::mqtt
