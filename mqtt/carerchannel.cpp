#include "mqtt/carerchannel.h"

#include "mqtt/messages.h"

namespace ts::mqtt {

Status CarerChannel::deliver(const OutboxMessage& message)
{
    return m_client.publish(topic::carer(m_client.settings().prefix, message.contact), carerJson(message), 1,
                            false);
}

} // namespace ts::mqtt
