// Reading a real home's payloads (no broker): the house file's "mqtt" field, Zigbee2MQTT JSON, plain
// words, numbers with a threshold, the /set topic, and the messages the bridge publishes.
#include "core/behaviour/outbox.h"
#include "core/house/housefile.h"
#include "core/house/mqttmapping.h"
#include "mqtt/messages.h"
#include "mqtt/mqttsettings.h"
#include "mqtt/payloadreader.h"
#include "support/testdb.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace ts::mqtt {
namespace {

// The built-in house with one sensor's "mqtt" field replaced by `mapping` (JSON text).
Result<HouseModel> houseWith(int sensorId, const char* mapping)
{
    HouseModel h = test::robotHouse();
    QJsonObject root = QJsonDocument::fromJson(housefile::serialise(h)).object();
    QJsonArray sensors = root.value(QStringLiteral("sensors")).toArray();
    for (qsizetype i = 0; i < sensors.size(); ++i) {
        QJsonObject s = sensors[i].toObject();
        if (s.value(QStringLiteral("id")).toInt() == sensorId) {
            s.insert(QStringLiteral("mqtt"),
                     QJsonDocument::fromJson(QByteArray("[") + mapping + "]").array().at(0));
            sensors[i] = s;
        }
    }
    root.insert(QStringLiteral("sensors"), sensors);
    return housefile::parse(QJsonDocument(root).toJson(), QStringLiteral("home.json"));
}

SensorState reed()
{
    SensorState s;
    s.id = 61;
    s.name = QStringLiteral("Fridge door");
    s.activeWord = QStringLiteral("Open");
    s.inactiveWord = QStringLiteral("Closed");
    return s;
}

SensorState power()
{
    SensorState s;
    s.id = 51;
    s.name = QStringLiteral("Kettle");
    s.activeWord = QStringLiteral("On");
    s.inactiveWord = QStringLiteral("Off");
    return s;
}

double read(const char* mapping, const char* payload, const SensorState& s)
{
    auto m = housefile::parseMapping(QJsonDocument::fromJson(QByteArray("[") + mapping + "]").array().at(0),
                                     QStringLiteral("sensors[0].mqtt"));
    EXPECT_TRUE(m.ok()) << m.error().toStdString();
    auto v = readMapped(*m, payload, s);
    EXPECT_TRUE(v.ok()) << payload << ": " << v.error().toStdString();
    return v.ok() ? *v : -1;
}

TEST(MqttMapping, HouseFileKeepsTheMappingThroughSavingAndReading)
{
    auto h = houseWith(51, R"({"topic": "zigbee2mqtt/kettle_plug", "json": "power", "above": 5})");
    ASSERT_TRUE(h.ok()) << h.error().toStdString();
    ASSERT_TRUE(h->sensor(51)->mqtt.has_value());
    EXPECT_EQ(h->sensor(51)->mqtt->topic, QStringLiteral("zigbee2mqtt/kettle_plug"));
    EXPECT_EQ(h->sensor(51)->mqtt->jsonField, QStringLiteral("power"));
    EXPECT_EQ(h->sensor(51)->mqtt->above, 5.0);
    EXPECT_FALSE(h->sensor(50)->mqtt.has_value());
    auto again = housefile::parse(housefile::serialise(*h), QStringLiteral("again.json"));
    ASSERT_TRUE(again.ok()) << again.error().toStdString();
    EXPECT_EQ(again->sensor(51)->mqtt->topic, h->sensor(51)->mqtt->topic);
    EXPECT_EQ(again->sensor(51)->mqtt->above, 5.0);
}

TEST(MqttMapping, HouseFileRefusesABadMappingNamingTheField)
{
    struct Case
    {
        const char* mapping;
        const char* says;
    };
    const Case cases[] = {
        {R"("zigbee2mqtt/plug")", "sensors[50].mqtt: should be an object"},
        {R"({"json": "power"})", "sensors[50].mqtt.topic: the topic is missing"},
        {R"({"topic": "zigbee2mqtt/+"})", "sensors[50].mqtt.topic: may not hold + or #"},
        {R"({"topic": "z/p", "above": "five"})", "sensors[50].mqtt.above: should be a number"},
        {R"({"topic": "z/p", "above": 5, "on": ["ON"]})", "not both"},
        {R"({"topic": "z/p", "on": ["ON"], "off": ["on"]})", "cannot mean both on and off"},
        {R"({"topic": "z/p", "invert": "yes"})", "sensors[50].mqtt.invert: should be true or false"},
        {R"({"topic": "z/p", "colour": "red"})", "unknown field \"colour\""},
    };
    for (const Case& c : cases) {
        auto h = houseWith(51, c.mapping);
        ASSERT_FALSE(h.ok()) << c.mapping;
        EXPECT_TRUE(h.error().startsWith(QStringLiteral("home.json: "))) << h.error().toStdString();
        EXPECT_TRUE(h.error().contains(QString::fromUtf8(c.says)))
            << c.mapping << " -> " << h.error().toStdString();
    }
}

TEST(MqttMapping, Zigbee2MqttContactFalseIsOpen)
{
    EXPECT_EQ(read(R"({"topic": "zigbee2mqtt/kitchen_door", "json": "contact"})",
                   R"({"battery": 97, "contact": false, "linkquality": 120})", reed()),
              1);
    EXPECT_EQ(
        read(R"({"topic": "zigbee2mqtt/kitchen_door", "json": "contact"})", R"({"contact": true})", reed()),
        0);
    // Said otherwise in the house file, it is not inverted.
    EXPECT_EQ(read(R"({"topic": "t", "json": "contact", "invert": false})", R"({"contact": true})", reed()),
              1);
}

TEST(MqttMapping, PlainWordsOfEveryCommonKind)
{
    const char* plain = R"({"topic": "tasmota/stat/kettle/POWER"})";
    EXPECT_EQ(read(plain, "ON", power()), 1);
    EXPECT_EQ(read(plain, "OFF", power()), 0);
    EXPECT_EQ(read(plain, " on\n", power()), 1);
    EXPECT_EQ(read(plain, "open", reed()), 1);
    EXPECT_EQ(read(plain, "closed", reed()), 0);
    EXPECT_EQ(read(plain, "Open", reed()), 1); // the sensor's own word
    EXPECT_EQ(read(plain, "true", reed()), 1);
    EXPECT_EQ(read(plain, "0", reed()), 0);
    EXPECT_EQ(read(plain, R"({"state": "ON"})", power()), 1); // Tasmota / Zigbee2MQTT switches
    EXPECT_EQ(read(R"({"topic": "t", "on": ["ajar", "wide"], "off": ["shut"]})", "AJAR", reed()), 1);
    EXPECT_EQ(read(R"({"topic": "t", "on": ["ajar"], "off": ["shut"]})", "shut", reed()), 0);
}

TEST(MqttMapping, NumbersWithAThreshold)
{
    const char* plug = R"({"topic": "zigbee2mqtt/kettle_plug", "json": "power", "above": 5})";
    EXPECT_EQ(read(plug, R"({"power": 1850.5, "state": "ON"})", power()), 1);
    EXPECT_EQ(read(plug, R"({"power": 5})", power()), 0); // above, not at
    EXPECT_EQ(read(plug, R"({"power": 0.4})", power()), 0);
    EXPECT_EQ(read(plug, R"({"power": "12"})", power()), 1);
    EXPECT_EQ(read(R"({"topic": "shelly/plug/power", "above": 5})", "7.25", power()), 1);
    EXPECT_EQ(read(R"({"topic": "t", "json": "energy.power", "above": 5})", R"({"energy": {"power": 30}})",
                   power()),
              1);
}

TEST(MqttMapping, UnreadablePayloadsSayWhyAndGiveNoValue)
{
    auto mapping = [](const char* json) {
        return *housefile::parseMapping(QJsonDocument::fromJson(QByteArray("[") + json + "]").array().at(0),
                                        QStringLiteral("m"));
    };
    struct Case
    {
        const char* mapping;
        QByteArray payload;
        const char* says;
    };
    const Case cases[] = {
        {R"({"topic": "t", "json": "contact"})", R"({"contact": )", "not readable JSON"},
        {R"({"topic": "t", "json": "contact"})", R"({"battery": 90})", "no field \"contact\""},
        {R"({"topic": "t", "json": "power", "above": 5})", R"({"power": "lots"})", "is not a number"},
        {R"({"topic": "t"})", "maybe", "is not a reading"},
        {R"({"topic": "t"})", "", "the message is empty"},
        {R"({"topic": "t"})", R"({"battery": 90})", "say which field to read"},
        {R"({"topic": "t", "on": ["ajar"]})", "open", "none of the words"},
        {R"({"topic": "t"})", QByteArray("O\x01N"), "not plain text"},
        {R"({"topic": "t"})", QByteArray(70000, 'x'), "longer than 64 kB"},
    };
    for (const Case& c : cases) {
        auto v = readMapped(mapping(c.mapping), c.payload, reed());
        ASSERT_FALSE(v.ok()) << c.payload.left(40).constData();
        EXPECT_TRUE(v.error().contains(QString::fromUtf8(c.says))) << v.error().toStdString();
    }
}

TEST(MqttMapping, SetTopicTakesAWordOrANumberForAnySensor)
{
    EXPECT_EQ(*readSetValue("Open", reed()), 1);
    EXPECT_EQ(*readSetValue("closed", reed()), 0);
    EXPECT_EQ(*readSetValue("ON", power()), 1);
    EXPECT_EQ(*readSetValue("230", power()), 1); // house sensors have two states
    SensorState room;
    room.kind = SensorKind::Location;
    room.name = QStringLiteral("Person's room");
    EXPECT_EQ(*readSetValue("10", room), 10); // a place is a number
    auto bad = readSetValue("purple", power());
    ASSERT_FALSE(bad.ok());
    EXPECT_TRUE(bad.error().contains(QStringLiteral("\"purple\" is not a value for Kettle")))
        << bad.error().toStdString();
}

TEST(MqttMapping, LogLinesQuoteOnlyPrintableText)
{
    EXPECT_EQ(quotedPayload("ON"), QStringLiteral("ON"));
    EXPECT_FALSE(quotedPayload(QByteArray("a\x01\x02z")).contains(QChar(1)));
    EXPECT_LE(quotedPayload(QByteArray(5000, 'y')).size(), 61);
}

TEST(MqttSettings, BrokerAddressesAndTheirRefusals)
{
    auto plain = parseBrokerAddress(QStringLiteral("mqtt://127.0.0.1:1884"));
    ASSERT_TRUE(plain.ok()) << plain.error().toStdString();
    EXPECT_EQ(plain->host, QStringLiteral("127.0.0.1"));
    EXPECT_EQ(plain->port, 1884);
    EXPECT_FALSE(plain->tls);
    auto tls = parseBrokerAddress(QStringLiteral("mqtts://broker.local"));
    ASSERT_TRUE(tls.ok());
    EXPECT_TRUE(tls->tls);
    EXPECT_EQ(tls->port, 8883);
    EXPECT_EQ(parseBrokerAddress(QStringLiteral("mqtt://localhost"))->port, 1883);

    auto secret = parseBrokerAddress(QStringLiteral("mqtt://carer:kettle@127.0.0.1:1883"));
    ASSERT_FALSE(secret.ok());
    EXPECT_TRUE(secret.error().contains(QStringLiteral("--mqtt-password-file")));
    EXPECT_FALSE(secret.error().contains(QStringLiteral("kettle"))); // the password is not repeated
    EXPECT_FALSE(parseBrokerAddress(QStringLiteral("http://127.0.0.1")).ok());
    EXPECT_FALSE(parseBrokerAddress(QStringLiteral("127.0.0.1:1883")).ok());
    EXPECT_FALSE(parseBrokerAddress(QStringLiteral("mqtt://127.0.0.1:99999")).ok());

    EXPECT_TRUE(prefixProblem(QStringLiteral("teachshow")).isEmpty());
    EXPECT_TRUE(prefixProblem(QStringLiteral("home/robot")).isEmpty());
    EXPECT_FALSE(prefixProblem(QStringLiteral("home/#")).isEmpty());
    EXPECT_FALSE(prefixProblem(QStringLiteral("/home")).isEmpty());
    EXPECT_EQ(parseSilence(QStringLiteral("10m")), 10 * kMinute);
    EXPECT_EQ(parseSilence(QStringLiteral("0")), 0);
    EXPECT_FALSE(parseSilence(QStringLiteral("soon")).has_value());
}

TEST(MqttSettings, PasswordFileIsReadAndItsProblemsNamed)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("pw"));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("kettle-42\r\nsecond line ignored\n");
    f.close();
    auto pw = readPasswordFile(path);
    ASSERT_TRUE(pw.ok()) << pw.error().toStdString();
    EXPECT_EQ(*pw, QByteArray("kettle-42"));

    auto missing = readPasswordFile(dir.filePath(QStringLiteral("none")));
    ASSERT_FALSE(missing.ok());
    EXPECT_TRUE(missing.error().startsWith(QStringLiteral("--mqtt-password-file: there is no file")));
    QFile empty(dir.filePath(QStringLiteral("empty")));
    ASSERT_TRUE(empty.open(QIODevice::WriteOnly));
    empty.write("\n");
    empty.close();
    EXPECT_TRUE(readPasswordFile(empty.fileName()).error().contains(QStringLiteral("is empty")));
}

TEST(MqttMessages, StateDiscoveryCommandAndCarerPayloads)
{
    SensorState s = power();
    s.value = 1;
    s.changedAt = test::at("2026-12-14 08:00:05");
    const QJsonObject state = QJsonDocument::fromJson(stateJson(s, false)).object();
    EXPECT_EQ(state.value(QStringLiteral("name")).toString(), QStringLiteral("Kettle"));
    EXPECT_EQ(state.value(QStringLiteral("value")).toDouble(), 1);
    EXPECT_EQ(state.value(QStringLiteral("word")).toString(), QStringLiteral("On"));
    EXPECT_EQ(state.value(QStringLiteral("changed_at")).toString(),
              QStringLiteral("2026-12-14T08:00:05.000"));
    EXPECT_FALSE(state.value(QStringLiteral("stale")).toBool());

    SensorState activity;
    activity.id = 900;
    activity.kind = SensorKind::Activity;
    activity.name = QStringLiteral("Preparing food");
    EXPECT_EQ(topic::discovery(QStringLiteral("homeassistant"), QStringLiteral("teachshow"), 900),
              QStringLiteral("homeassistant/binary_sensor/teachshow_teachshow/sensor_900/config"));
    const QJsonObject d =
        QJsonDocument::fromJson(discoveryJson(activity, QStringLiteral("teachshow"))).object();
    EXPECT_EQ(d.value(QStringLiteral("name")).toString(), QStringLiteral("Preparing food"));
    EXPECT_EQ(d.value(QStringLiteral("state_topic")).toString(), QStringLiteral("teachshow/state/900"));
    EXPECT_EQ(d.value(QStringLiteral("availability_topic")).toString(), QStringLiteral("teachshow/status"));
    EXPECT_FALSE(d.value(QStringLiteral("unique_id")).toString().isEmpty());

    const HouseModel house = test::robotHouse();
    const QJsonObject move = robotCommandJson(7, RobotCommand::moveTo(7), house);
    EXPECT_EQ(move.value(QStringLiteral("id")).toInt(), 7);
    EXPECT_EQ(move.value(QStringLiteral("do")).toString(), QStringLiteral("move_to"));
    EXPECT_EQ(move.value(QStringLiteral("place")).toString(), house.place(7)->name);
    EXPECT_EQ(robotCommandJson(8, RobotCommand::say(QStringLiteral("Hello")), house)
                  .value(QStringLiteral("text"))
                  .toString(),
              QStringLiteral("Hello"));
    EXPECT_EQ(
        robotCommandJson(9, RobotCommand::tray(true), house).value(QStringLiteral("position")).toString(),
        QStringLiteral("up"));
    EXPECT_EQ(
        robotCommandJson(10, RobotCommand::moveToPerson(), house).value(QStringLiteral("do")).toString(),
        QStringLiteral("go_to_person"));

    EXPECT_EQ(topic::carer(QStringLiteral("teachshow"), QStringLiteral("Anna/B+#")),
              QStringLiteral("teachshow/carer/Anna_B__"));
    EXPECT_EQ(topic::setTarget(QStringLiteral("teachshow"), QStringLiteral("teachshow/house/51/set")),
              QStringLiteral("51"));
    EXPECT_TRUE(
        topic::setTarget(QStringLiteral("teachshow"), QStringLiteral("teachshow/house/a/b/set")).isEmpty());
    OutboxMessage m{
        3, s.changedAt, QStringLiteral("Anna"), QStringLiteral("Still in bed"), QStringLiteral("Morning"),
        {}};
    const QJsonObject carer = QJsonDocument::fromJson(carerJson(m)).object();
    EXPECT_EQ(carer.value(QStringLiteral("message")).toString(), QStringLiteral("Still in bed"));
    EXPECT_EQ(carer.value(QStringLiteral("behaviour")).toString(), QStringLiteral("Morning"));
}

} // namespace
} // namespace ts::mqtt
