// Faults: the broker stopped and started again mid-run (back-off, nothing lost that the broker kept,
// retained states read again), the bridge itself away for a while (its persistent session), and house
// sensors that fall silent (stale, their last values kept).
#include "mqtttestpeer.h"

#include <QRegularExpression>

namespace ts::mqtt::test {
namespace {

using ts::test::BrokerOptions;
using ts::test::TestBroker;

bool waitingToRetry(Home& home)
{
    return home.client->state() == MqttClient::State::WaitingToRetry;
}

TEST(MqttFaults, BrokerRestartMidRunBacksOffAndLosesNothingTheBrokerKept)
{
    TestBroker broker(BrokerOptions{false, false, true});
    ASSERT_TRUE(broker.start()) << broker.why().toStdString();
    Home home(broker, QStringLiteral("home"), [](MqttSettings& s) {
        s.reconnectMin = kSecond;
        s.reconnectMax = 8 * kSecond;
    });
    ASSERT_TRUE(home.start());
    const qint64 rowsBefore = home.f.store->logSize();

    broker.stop(); // it saves our session and subscriptions
    ASSERT_TRUE(home.pumpUntil([&] { return waitingToRetry(home); }));
    // Down for long enough to fail twice: the waits grow (1 s, then 2 s, then 4 s).
    ASSERT_TRUE(
        home.pumpUntil([&] { return home.logged(QStringLiteral("trying again in 2 seconds")) >= 1; }, 6000))
        << home.log.join('\n').toStdString();
    ASSERT_TRUE(broker.start()) << broker.why().toStdString();
    // Published while the bridge still waits: the broker keeps them for its session (QoS 1).
    {
        Peer devices(broker, QStringLiteral("devices"));
        for (int i = 0; i < 20; ++i)
            devices.publish(QStringLiteral("teachshow/house/53/set"), i % 2 == 0 ? "On" : "Off");
        EXPECT_TRUE(devices.client.flush(5000));
        devices.client.stop();
    }
    EXPECT_NE(home.client->state(), MqttClient::State::Connected)
        << "the test needs the bridge to be still away";
    ASSERT_TRUE(home.pumpUntil([&] { return home.client->state() == MqttClient::State::Connected; }, 15000));
    ASSERT_TRUE(home.pumpUntil([&] { return home.f.store->logSize() >= rowsBefore + 20; }))
        << home.f.store->logSize() - rowsBefore;
    EXPECT_EQ(home.f.store->logSize(), rowsBefore + 20); // every change, once
    EXPECT_EQ(home.value(53), 0);
    EXPECT_GE(home.client->connects(), 2);
    EXPECT_GE(home.logged(QStringLiteral("cannot reach the broker")), 1);
    EXPECT_TRUE(
        home.pumpUntil([&] { return home.logged(QStringLiteral("the broker kept our session")) >= 1; }));
}

TEST(MqttFaults, RetainedStatesAreReadAgainAfterAReconnect)
{
    TestBroker broker(BrokerOptions{false, false, false}); // forgets everything when stopped
    ASSERT_TRUE(broker.start()) << broker.why().toStdString();
    Home home(broker, QStringLiteral("home"), [](MqttSettings& s) { s.reconnectMin = 3 * kSecond; });
    ASSERT_TRUE(home.start());
    EXPECT_EQ(home.value(49), 0);

    broker.stop();
    ASSERT_TRUE(home.pumpUntil([&] { return waitingToRetry(home); }));
    ASSERT_TRUE(broker.start()) << broker.why().toStdString();
    {
        Peer tv(broker, QStringLiteral("tasmota-tv"));
        tv.publish(QStringLiteral("tasmota/stat/tv/POWER"), "ON", true);
        EXPECT_TRUE(tv.client.flush(5000));
        tv.client.stop();
    }
    EXPECT_NE(home.client->state(), MqttClient::State::Connected)
        << "the test needs the bridge to be still away";
    // The new broker knows nothing of the bridge: only subscribing again brings the retained state.
    ASSERT_TRUE(home.pumpUntil([&] { return home.value(49) == 1; }, 15000))
        << home.log.join('\n').toStdString();
    EXPECT_TRUE(home.pumpUntil([&] { return home.logged(QStringLiteral("a new session")) >= 2; }));
}

TEST(MqttFaults, WhatArrivesWhileTheBridgeIsAwayIsDeliveredWhenItComesBack)
{
    TestBroker broker;
    ASSERT_TRUE(broker.start()) << broker.why().toStdString();
    auto home = std::make_unique<Home>(broker);
    ASSERT_TRUE(home->start());
    home->client->stop(); // the house's program is stopped; its session stays with the broker
    Peer devices(broker, QStringLiteral("devices"));
    devices.publish(QStringLiteral("zigbee2mqtt/kettle_plug"), R"({"power": 1500})");
    devices.publish(QStringLiteral("teachshow/house/61/set"), "Open");
    ASSERT_TRUE(devices.client.flush(5000));

    // Started again (same client id): the two messages are waiting for it.
    auto again = std::make_unique<MqttClient>(home->settings);
    MqttBridge bridge(*again, *home->f.store, home->f.house);
    ASSERT_TRUE(again->start().ok());
    ASSERT_TRUE(waitUntil([&] {
        bridge.pump();
        return home->value(51) == 1 && home->value(61) == 1;
    })) << again->lastProblem().toStdString();
}

TEST(MqttFaults, SilentSensorsAreMarkedStaleAndKeepTheirLastValue)
{
    TestBroker broker;
    ASSERT_TRUE(broker.start()) << broker.why().toStdString();
    Home home(broker, QStringLiteral("home"), [](MqttSettings& s) { s.staleAfter = 10 * kMinute; });
    ASSERT_TRUE(home.start());
    Peer devices(broker, QStringLiteral("devices"), {QStringLiteral("teachshow/state/51")});
    devices.publish(QStringLiteral("zigbee2mqtt/kettle_plug"), R"({"power": 1500})");
    ASSERT_TRUE(home.pumpUntil([&] { return home.value(51) == 1; }));
    EXPECT_TRUE(home.bridge->staleSensors().isEmpty());

    home.f.clock.advance(9 * kMinute);
    devices.publish(QStringLiteral("tasmota/stat/tv/POWER"), "OFF"); // the TV says something
    ASSERT_TRUE(home.pumpUntil([&] { return home.bridge->counts().readings >= 2; }));
    home.f.clock.advance(2 * kMinute);
    home.bridge->pump();
    EXPECT_TRUE(home.bridge->isStale(51));  // 11 minutes without a word
    EXPECT_FALSE(home.bridge->isStale(49)); // heard 2 minutes ago
    EXPECT_TRUE(home.bridge->isStale(61));
    EXPECT_FALSE(home.bridge->isStale(105)); // the robot's own sensors never go stale
    EXPECT_EQ(home.value(51), 1);            // the scheduler goes on with the last value
    EXPECT_EQ(home.logged(QStringLiteral("the Kettle has said nothing for 10 minutes: it is marked stale")),
              1);
    ASSERT_TRUE(devices.waitFor(QStringLiteral("teachshow/state/51"), "\"stale\":true"));

    devices.publish(QStringLiteral("zigbee2mqtt/kettle_plug"),
                    R"({"power": 1400})"); // same value: still news
    ASSERT_TRUE(home.pumpUntil([&] { return !home.bridge->isStale(51); }));
    EXPECT_EQ(home.logged(QStringLiteral("the Kettle is heard again")), 1);
    ASSERT_TRUE(devices.waitFor(QStringLiteral("teachshow/state/51"), "\"stale\":false"));
}

} // namespace
} // namespace ts::mqtt::test
