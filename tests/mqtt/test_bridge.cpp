// The bridge against a broker of the test's own: a real home's sensors in (mapped topics and the /set
// topic), every change out as a retained state, Home Assistant discovery, and what it does with
// messages it cannot use.
#include "mqtt/messages.h"
#include "mqtttestpeer.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlQuery>

namespace ts::mqtt::test {
namespace {

using ts::test::TestBroker;

struct MqttBridgeTest : testing::Test
{
    void SetUp() override { ASSERT_TRUE(broker.start()) << broker.why().toStdString(); }
    TestBroker broker;
};

SensorDef stateSensor(int id, const char* name, SensorKind kind)
{
    SensorDef d;
    d.id = id;
    d.name = QString::fromUtf8(name);
    d.kind = kind;
    d.type = kind == SensorKind::Activity ? QStringLiteral("activity") : QStringLiteral("state");
    d.activeWord = QStringLiteral("True");
    d.inactiveWord = QStringLiteral("False");
    return d;
}

qint64 logRows(Home& home, int sensor)
{
    QSqlQuery q = home.f.db->query();
    q.prepare(QStringLiteral("SELECT COUNT(*) FROM sensor_log WHERE sensor_id = ?"));
    q.addBindValue(sensor);
    return q.exec() && q.next() ? q.value(0).toLongLong() : -1;
}

TEST_F(MqttBridgeTest, SensorsComeInFromTheirTopicsAndTheSetTopic)
{
    Home home(broker);
    ASSERT_TRUE(home.start());
    Peer devices(broker, QStringLiteral("devices"));
    devices.publish(QStringLiteral("zigbee2mqtt/fridge_door"), R"({"battery": 97, "contact": false})");
    devices.publish(QStringLiteral("zigbee2mqtt/kettle_plug"), R"({"power": 1850, "state": "ON"})");
    devices.publish(QStringLiteral("tasmota/stat/tv/POWER"), "ON");
    devices.publish(QStringLiteral("teachshow/house/53/set"), "On");
    devices.publish(QStringLiteral("teachshow/house/Toaster/set"), "1");
    ASSERT_TRUE(home.pumpUntil([&] { return home.value(56) == 1; })) << home.log.join('\n').toStdString();
    EXPECT_EQ(home.value(61), 1); // {"contact": false}: the fridge door is open
    EXPECT_EQ(home.value(51), 1);
    EXPECT_EQ(home.value(49), 1);
    EXPECT_EQ(home.value(53), 1);
    EXPECT_EQ(home.f.store->find(61)->valueWord(), QStringLiteral("Open"));
    EXPECT_EQ(logRows(home, 61), 2); // installed, then opened
    EXPECT_LE(home.f.store->find(61)->changedAt, home.f.clock.now());

    devices.publish(QStringLiteral("zigbee2mqtt/kettle_plug"), R"({"power": 0.3, "state": "ON"})");
    ASSERT_TRUE(home.pumpUntil([&] { return home.value(51) == 0; }));
    EXPECT_EQ(home.bridge->counts().malformed, 0);
    EXPECT_EQ(home.bridge->counts().unknown, 0);
}

TEST_F(MqttBridgeTest, EveryChangeIsPublishedRetainedAsJson)
{
    Home home(broker);
    ASSERT_TRUE(home.f.store->define(stateSensor(500, "Reminded about the oven", SensorKind::Semantic)));
    ASSERT_TRUE(home.start());
    Peer devices(broker, QStringLiteral("devices"));
    devices.publish(QStringLiteral("zigbee2mqtt/kettle_plug"), R"({"power": 2000})");
    ASSERT_TRUE(home.pumpUntil([&] { return home.value(51) == 1; }));
    ASSERT_TRUE(home.f.store->set(500, 1).ok()); // the engine changes a semantic sensor
    home.f.store->set(105, 1).value();           // and the robot moves

    // Someone who comes later still sees the states: they are retained.
    Peer watcher(broker, QStringLiteral("watcher"), {QStringLiteral("teachshow/state/#")});
    ASSERT_TRUE(watcher.waitFor(QStringLiteral("teachshow/state/51"), "\"value\":1"));
    const QJsonObject kettle =
        QJsonDocument::fromJson(watcher.last.value(QStringLiteral("teachshow/state/51"))).object();
    EXPECT_EQ(kettle.value(QStringLiteral("name")).toString(), QStringLiteral("Kettle"));
    EXPECT_EQ(kettle.value(QStringLiteral("word")).toString(), QStringLiteral("On"));
    EXPECT_EQ(kettle.value(QStringLiteral("changed_at")).toString(),
              isoTime(home.f.store->find(51)->changedAt));
    ASSERT_TRUE(watcher.waitFor(QStringLiteral("teachshow/state/500"), "\"word\":\"True\""));
    ASSERT_TRUE(watcher.waitFor(QStringLiteral("teachshow/state/105"), "\"value\":1"));
    // What a newcomer gets first is the retained state (later ones come live, without the flag).
    const auto first = std::find_if(watcher.all.cbegin(), watcher.all.cend(), [](const MqttMessage& m) {
        return m.topic == QLatin1String("teachshow/state/51");
    });
    ASSERT_NE(first, watcher.all.cend());
    EXPECT_TRUE(first->retained);
}

TEST_F(MqttBridgeTest, HomeAssistantIsToldOfSemanticSensorsAndActivitiesAndTheStatus)
{
    Home home(broker);
    ASSERT_TRUE(home.f.store->define(stateSensor(500, "Reminded about the oven", SensorKind::Semantic)));
    Peer ha(broker, QStringLiteral("home-assistant"),
            {QStringLiteral("homeassistant/#"), QStringLiteral("teachshow/status")});
    ASSERT_TRUE(home.start());
    ASSERT_TRUE(ha.waitFor(QStringLiteral("teachshow/status"), "online"));
    const QString config500 =
        topic::discovery(QStringLiteral("homeassistant"), QStringLiteral("teachshow"), 500);
    ASSERT_TRUE(ha.waitFor(config500, "Reminded about the oven"));
    // An activity learnt while running is announced at once.
    ASSERT_TRUE(home.f.store->define(stateSensor(900, "Preparing food", SensorKind::Activity)));
    ASSERT_TRUE(
        ha.waitFor(topic::discovery(QStringLiteral("homeassistant"), QStringLiteral("teachshow"), 900),
                   "\"state_topic\":\"teachshow/state/900\""));
    // House sensors come from the house's own devices: not announced again.
    ha.collect();
    EXPECT_FALSE(
        ha.last.contains(topic::discovery(QStringLiteral("homeassistant"), QStringLiteral("teachshow"), 51)));

    home.client->stop();
    ASSERT_TRUE(ha.waitFor(QStringLiteral("teachshow/status"), "offline"));
}

TEST_F(MqttBridgeTest, UnreadableMessagesAndUnknownSensorsAreToldOnceCountedAndIgnored)
{
    Home home(broker);
    ASSERT_TRUE(home.start());
    Peer devices(broker, QStringLiteral("devices"));
    for (int i = 0; i < 3; ++i) {
        devices.publish(QStringLiteral("zigbee2mqtt/fridge_door"), R"({"contact": "perhaps)");
        devices.publish(QStringLiteral("teachshow/house/77/set"), "On");
        devices.publish(QStringLiteral("teachshow/house/51/set"), "purple");
    }
    devices.publish(QStringLiteral("tasmota/stat/tv/POWER"), "ON"); // and it goes on working
    ASSERT_TRUE(home.pumpUntil([&] { return home.value(49) == 1; }));
    EXPECT_EQ(home.bridge->counts().malformed, 6);
    EXPECT_EQ(home.bridge->counts().unknown, 3);
    EXPECT_EQ(home.logged(QStringLiteral("zigbee2mqtt/fridge_door: the message")), 1)
        << home.log.join('\n').toStdString();
    EXPECT_EQ(home.logged(QStringLiteral("teachshow/house/77/set: there is no sensor \"77\"")), 1);
    EXPECT_EQ(home.logged(QStringLiteral("teachshow/house/51/set: the message \"purple\" cannot be read")),
              1);
    EXPECT_EQ(home.value(61), 0);
    EXPECT_EQ(home.value(51), 0);
}

} // namespace
} // namespace ts::mqtt::test
