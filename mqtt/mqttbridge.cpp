#include "mqtt/mqttbridge.h"

#include "core/store/sensorstore.h"
#include "core/util/faults.h"
#include "core/util/words.h"
#include "mqtt/messages.h"
#include "mqtt/payloadreader.h"

namespace ts::mqtt {

namespace {

bool announced(const SensorState& s)
{
    return s.kind == SensorKind::Semantic || s.kind == SensorKind::Activity;
}

} // namespace

MqttBridge::MqttBridge(MqttClient& client, SensorStore& store, const HouseModel& house, QObject* parent)
    : QObject(parent), m_client(client), m_store(store), m_house(house), m_prefix(client.settings().prefix)
{
    for (const HouseSensor& s : house.sensors)
        if (s.mqtt)
            m_mapped[s.mqtt->topic].append(s.id);
    const Millis now = store.clock().now();
    for (const SensorState& s : store.all())
        if (s.kind == SensorKind::Physical)
            m_lastHeard.insert(s.id, now);

    client.setSubscriptions(subscriptions());
    client.setWill(topic::status(m_prefix), "offline");
    client.setBirth(topic::status(m_prefix), "online");
    connect(&client, &MqttClient::connected, this, &MqttBridge::onConnected);
    connect(&client, &MqttClient::stateChanged, this, &MqttBridge::onClientState);
    connect(&store, &SensorStore::sensorChanged, this,
            [this](int id, double value, double, Millis at) { onSensorChanged(id, value, at); });
    connect(&store, &SensorStore::sensorsRedefined, this, [this] {
        if (m_client.state() == MqttClient::State::Connected)
            publishDiscovery();
    });
}

QStringList MqttBridge::subscriptions() const
{
    QStringList topics = m_mapped.keys();
    topics.sort();
    topics.append(topic::setPattern(m_prefix));
    topics.append(topic::robotStatus(m_prefix));
    return topics;
}

QList<int> MqttBridge::staleSensors() const
{
    QList<int> ids = m_stale.values();
    std::sort(ids.begin(), ids.end());
    return ids;
}

int MqttBridge::pump()
{
    const QList<MqttMessage> messages = m_client.takeMessages();
    const Millis now = m_store.clock().now();
    const qint64 nowNs = arrivalClockNs();
    QList<SensorUpdate> batch;
    QList<qint64> arrivals;
    auto flush = [&] {
        if (batch.isEmpty())
            return;
        if (Status s = m_store.setMany(batch); !s)
            emit logLine(QStringLiteral("MQTT: %1 sensor readings could not be stored: %2")
                             .arg(batch.size())
                             .arg(s.error()));
        if (m_delay) {
            const qint64 stored = arrivalClockNs();
            for (qint64 a : arrivals)
                m_delay(stored - a);
        }
        batch.clear();
        arrivals.clear();
    };
    for (const MqttMessage& m : messages) {
        ++m_counts.received;
        // The broker's arrival time, on the house clock.
        const Millis at = now - std::max<qint64>(0, nowNs - m.arrivedNs) / 1'000'000;
        if (m.topic == topic::robotStatus(m_prefix)) {
            flush();
            if (m_robotStatus)
                m_robotStatus(m);
            continue;
        }
        auto take = [&](int id, double value) {
            batch.append(SensorUpdate{id, value, std::nullopt, at});
            arrivals.append(m.arrivedNs);
            ++m_counts.readings;
            heard(id, at);
        };
        if (const QString target = topic::setTarget(m_prefix, m.topic); !target.isEmpty()) {
            bool isNumber = false;
            int id = target.toInt(&isNumber);
            if (!isNumber)
                id = m_store.idByName(target);
            const SensorState* s = id > 0 ? m_store.find(id) : nullptr;
            if (!s) {
                ++m_counts.unknown;
                tellOnce(QStringLiteral("unknown ") + m.topic,
                         QStringLiteral("MQTT: %1: there is no sensor \"%2\"; messages for it are ignored")
                             .arg(m.topic, target.left(60)));
                continue;
            }
            auto value = readSetValue(m.payload, *s);
            if (value) {
                take(id, *value);
            } else {
                ++m_counts.malformed;
                tellOnce(QStringLiteral("malformed ") + m.topic,
                         QStringLiteral("MQTT: %1: the message \"%2\" cannot be read: %3; it is ignored")
                             .arg(m.topic, quotedPayload(m.payload), value.error()));
            }
            continue;
        }
        const auto mapped = m_mapped.constFind(m.topic);
        if (mapped == m_mapped.constEnd()) {
            ++m_counts.unknown;
            tellOnce(QStringLiteral("unknown ") + m.topic,
                     QStringLiteral("MQTT: %1: no sensor is read from this topic; its messages are ignored")
                         .arg(m.topic));
            continue;
        }
        for (int id : *mapped) {
            const HouseSensor* hs = m_house.sensor(id);
            const SensorState* s = m_store.find(id);
            if (!hs || !s)
                continue;
            auto value = readMapped(*hs->mqtt, m.payload, *s);
            if (value) {
                take(id, *value);
            } else {
                ++m_counts.malformed;
                tellOnce(
                    QStringLiteral("malformed %1 %2").arg(m.topic).arg(id),
                    QStringLiteral("MQTT: %1: the message \"%2\" cannot be read as the %3: %4; it is ignored")
                        .arg(m.topic, quotedPayload(m.payload), s->name, value.error()));
            }
        }
    }
    flush();
    checkStale(now);
    return int(messages.size());
}

void MqttBridge::heard(int id, Millis at)
{
    if (!m_lastHeard.contains(id))
        return;
    m_lastHeard[id] = std::max(m_lastHeard.value(id), at);
    if (m_stale.remove(id)) {
        const SensorState* s = m_store.find(id);
        emit logLine(QStringLiteral("MQTT: the %1 is heard again").arg(s ? s->name : QString::number(id)));
        emit staleChanged(id, false);
        publishState(id, true);
    }
}

void MqttBridge::checkStale(Millis now)
{
    const Millis silence = m_client.settings().staleAfter;
    if (silence <= 0)
        return;
    for (auto it = m_lastHeard.cbegin(); it != m_lastHeard.cend(); ++it) {
        if (m_stale.contains(it.key()) || now - it.value() < silence)
            continue;
        m_stale.insert(it.key());
        const SensorState* s = m_store.find(it.key());
        if (!s)
            continue;
        emit logLine(
            QStringLiteral("MQTT: the %1 has said nothing for %2: it is marked stale, and its last value "
                           "(%3) is kept")
                .arg(s->name, housetime::formatDuration(silence), s->valueWord()));
        emit staleChanged(it.key(), true);
        publishState(it.key(), true);
    }
}

void MqttBridge::tellOnce(const QString& key, const QString& line)
{
    if (m_told.contains(key))
        return;
    if (m_told.size() < 10000) // a flood of made-up topics cannot grow this for ever
        m_told.insert(key);
    emit logLine(line + QStringLiteral(" (said once for this topic)"));
}

void MqttBridge::onSensorChanged(int id, double value, Millis at)
{
    if (m_client.state() != MqttClient::State::Connected)
        return; // every state is published again on connecting
    const SensorState* s = m_store.find(id);
    if (!s)
        return;
    SensorState change = *s;
    change.value = value;
    change.changedAt = at;
    faults::check(
        words::Store::tr("sending sensor %1 to the home's broker").arg(id),
        m_client.publish(topic::state(m_prefix, id), stateJson(change, m_stale.contains(id)), 1, true));
}

void MqttBridge::publishState(int id, bool force)
{
    if (!force || m_client.state() != MqttClient::State::Connected)
        return;
    if (const SensorState* s = m_store.find(id))
        faults::check(
            words::Store::tr("sending sensor %1 to the home's broker").arg(id),
            m_client.publish(topic::state(m_prefix, id), stateJson(*s, m_stale.contains(id)), 1, true));
}

void MqttBridge::publishDiscovery()
{
    const QString discoveryPrefix = m_client.settings().discoveryPrefix;
    for (const SensorState& s : m_store.all()) {
        if (!announced(s) || m_announced.contains(s.id))
            continue;
        if (m_client.publish(topic::discovery(discoveryPrefix, m_prefix, s.id), discoveryJson(s, m_prefix), 1,
                             true))
            m_announced.insert(s.id);
    }
}

void MqttBridge::onConnected(bool sessionPresent)
{
    emit logLine(QStringLiteral("MQTT: connected to %1 as %2 (%3)")
                     .arg(m_client.settings().describe(), m_client.settings().effectiveClientId(),
                          sessionPresent ? QStringLiteral("the broker kept our session")
                                         : QStringLiteral("a new session")));
    m_announced.clear(); // a broker without persistence forgot them
    publishDiscovery();
    for (const SensorState& s : m_store.all())
        publishState(s.id, true);
}

void MqttBridge::onClientState(MqttClient::State state, const QString& problem)
{
    if (state == MqttClient::State::WaitingToRetry)
        emit logLine(QStringLiteral("MQTT: %1").arg(problem));
}

} // namespace ts::mqtt
