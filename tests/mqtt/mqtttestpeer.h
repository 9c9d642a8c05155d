#pragma once
// Helpers for the bridge's tests: a Home (database, stepped clock, the robot house with a few sensors
// mapped to topics, the bridge) and a Peer (another MQTT client: the house's devices, or someone
// watching), both on a TestBroker.

#include "core/store/sensorstore.h"
#include "mqtt/mqttbridge.h"
#include "mqtt/mqttclient.h"
#include "support/testbroker.h"
#include "support/testdb.h"

#include <QHash>
#include <gtest/gtest.h>

namespace ts::mqtt::test {

using ts::test::waitUntil;

inline MqttSettings settingsFor(const ts::test::TestBroker& broker, const QString& clientId)
{
    auto s = parseBrokerAddress(broker.address());
    EXPECT_TRUE(s.ok()) << s.error().toStdString();
    MqttSettings settings = s.ok() ? *s : MqttSettings{};
    settings.clientId = clientId;
    if (settings.tls)
        settings.caFile = broker.caFile();
    settings.reconnectMin = 500;
    settings.reconnectMax = 4 * kSecond;
    return settings;
}

/// Another client on the broker: publishes as the house's devices would, and keeps what it receives.
struct Peer
{
    Peer(const ts::test::TestBroker& broker, const QString& id, const QStringList& topics = {},
         const MqttSettings* base = nullptr)
        : client(base ? *base : settingsFor(broker, id))
    {
        client.setSubscriptions(topics);
        Status s = client.start();
        EXPECT_TRUE(s.ok()) << s.error().toStdString();
        EXPECT_TRUE(waitUntil([&] { return client.state() == MqttClient::State::Connected; }))
            << client.lastProblem().toStdString();
    }
    void publish(const QString& topic, const QByteArray& payload, bool retain = false)
    {
        Status s = client.publish(topic, payload, 1, retain);
        EXPECT_TRUE(s.ok()) << s.error().toStdString();
    }
    void collect()
    {
        for (MqttMessage& m : client.takeMessages()) {
            last.insert(m.topic, m.payload);
            all.append(m);
        }
    }
    /// Waits for a message on `topic` whose payload holds `part`.
    bool waitFor(const QString& topic, const QByteArray& part = {}, int ms = 5000)
    {
        return waitUntil(
            [&] {
                collect();
                return last.contains(topic) && last.value(topic).contains(part);
            },
            ms);
    }
    MqttClient client;
    QHash<QString, QByteArray> last;
    QList<MqttMessage> all;
};

/// The robot house with the fridge door on Zigbee2MQTT, the kettle's plug measuring watts and the TV
/// on a Tasmota plug, bridged to the broker.
struct Home
{
    explicit Home(const ts::test::TestBroker& broker, const QString& id = QStringLiteral("home"),
                  const std::function<void(MqttSettings&)>& tweak = {})
    {
        for (HouseSensor& s : f.house.sensors) {
            if (s.id == 61)
                s.mqtt = SensorMapping{
                    QStringLiteral("zigbee2mqtt/fridge_door"), QStringLiteral("contact"), {}, {}, {}, {}};
            if (s.id == 51)
                s.mqtt = SensorMapping{
                    QStringLiteral("zigbee2mqtt/kettle_plug"), QStringLiteral("power"), 5.0, {}, {}, {}};
            if (s.id == 49)
                s.mqtt = SensorMapping{QStringLiteral("tasmota/stat/tv/POWER"), {}, {}, {}, {}, {}};
        }
        settings = settingsFor(broker, id);
        if (tweak)
            tweak(settings);
        client = std::make_unique<MqttClient>(settings);
        bridge = std::make_unique<MqttBridge>(*client, *f.store, f.house);
        QObject::connect(bridge.get(), &MqttBridge::logLine,
                         [this](const QString& line) { log.append(line); });
    }
    bool start()
    {
        Status s = client->start();
        EXPECT_TRUE(s.ok()) << s.error().toStdString();
        return s.ok() && waitUntil([&] { return client->state() == MqttClient::State::Connected; });
    }
    /// Pumps the bridge until `done` holds.
    bool pumpUntil(const std::function<bool()>& done, int ms = 5000)
    {
        return waitUntil(
            [&] {
                bridge->pump();
                return done();
            },
            ms);
    }
    double value(int id) const { return f.store->value(id).value_or(-1); }
    qsizetype logged(const QString& part) const
    {
        return std::count_if(log.cbegin(), log.cend(), [&](const QString& l) { return l.contains(part); });
    }

    ts::test::HouseFixture f;
    MqttSettings settings;
    std::unique_ptr<MqttClient> client;
    std::unique_ptr<MqttBridge> bridge;
    QStringList log;
};

} // namespace ts::mqtt::test
