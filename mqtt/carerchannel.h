#pragma once
// CarerChannel: messages to carers leave through MQTT, on <prefix>/carer/<contact> at QoS 1 (the
// client keeps them until the broker has them, across a lost connection). The outbox keeps every
// message whatever happens; a message that could not even be queued is marked failed with the reason.

#include "core/behaviour/outbox.h"
#include "mqtt/mqttclient.h"

namespace ts::mqtt {

class CarerChannel : public DeliveryChannel
{
public:
    explicit CarerChannel(MqttClient& client) : m_client(client) {}
    Status deliver(const OutboxMessage& message) override;

private:
    MqttClient& m_client;
};

} // namespace ts::mqtt
