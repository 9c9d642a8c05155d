// TLS with a CA file and a user with a password file, each against a broker configured for it (a
// self-signed CA and server certificate made by the test; a mosquitto_passwd file). The password is
// never in what the bridge says.
#include "mqtttestpeer.h"

#include <QFile>
#include <QTemporaryDir>

namespace ts::mqtt::test {
namespace {

using ts::test::BrokerOptions;
using ts::test::TestBroker;

TEST(MqttSecurity, TlsWithTheBrokersCaCarriesSensors)
{
    TestBroker broker(BrokerOptions{true, false, false});
    ASSERT_TRUE(broker.start()) << broker.why().toStdString();
    Home home(broker);
    EXPECT_TRUE(home.settings.tls);
    ASSERT_TRUE(home.start()) << home.client->lastProblem().toStdString();
    Peer devices(broker, QStringLiteral("devices"));
    devices.publish(QStringLiteral("zigbee2mqtt/fridge_door"), R"({"contact": false})");
    ASSERT_TRUE(home.pumpUntil([&] { return home.value(61) == 1; }));
}

TEST(MqttSecurity, TlsWithAnotherCaIsRefusedInPlainWords)
{
    TestBroker broker(BrokerOptions{true, false, false});
    ASSERT_TRUE(broker.start()) << broker.why().toStdString();
    const QString other = broker.otherCaFile();
    Home home(broker, QStringLiteral("home"), [&](MqttSettings& s) { s.caFile = other; });
    ASSERT_TRUE(home.client->start().ok());
    ASSERT_TRUE(home.pumpUntil([&] { return home.client->state() == MqttClient::State::WaitingToRetry; }));
    EXPECT_TRUE(home.client->lastProblem().contains(QStringLiteral("TLS handshake")))
        << home.client->lastProblem().toStdString();
    EXPECT_TRUE(home.pumpUntil(
        [&] { return home.logged(QStringLiteral("TLS handshake with the broker failed")) >= 1; }));
}

TEST(MqttSecurity, PlainConnectionToATlsBrokerIsNotMistakenForSuccess)
{
    TestBroker broker(BrokerOptions{true, false, false});
    ASSERT_TRUE(broker.start()) << broker.why().toStdString();
    Home home(broker, QStringLiteral("home"), [](MqttSettings& s) {
        s.tls = false;
        s.caFile.clear();
    });
    ASSERT_TRUE(home.client->start().ok());
    ASSERT_TRUE(home.pumpUntil([&] { return home.client->state() == MqttClient::State::WaitingToRetry; }));
    EXPECT_EQ(home.client->connects(), 0);
}

TEST(MqttSecurity, MissingCaFileIsRefusedBeforeConnecting)
{
    MqttSettings s;
    s.caFile = QStringLiteral("/nonexistent/ca.crt");
    MqttClient client(s);
    Status started = client.start();
    ASSERT_FALSE(started.ok());
    EXPECT_TRUE(started.error().startsWith(QStringLiteral("--mqtt-cafile: there is no file")));
}

TEST(MqttSecurity, UserAndPasswordFromAFile)
{
    TestBroker broker(BrokerOptions{false, true, false});
    ASSERT_TRUE(broker.start()) << broker.why().toStdString();
    Home home(broker, QStringLiteral("home"), [&](MqttSettings& s) {
        s.user = TestBroker::user();
        s.passwordFile = broker.passwordFile();
    });
    ASSERT_TRUE(home.start()) << home.client->lastProblem().toStdString();
    MqttSettings deviceSettings = home.settings;
    deviceSettings.clientId = QStringLiteral("devices");
    Peer devices(broker, QStringLiteral("devices"), {}, &deviceSettings);
    devices.publish(QStringLiteral("tasmota/stat/tv/POWER"), "ON");
    ASSERT_TRUE(home.pumpUntil([&] { return home.value(49) == 1; }));
    for (const QString& line : home.log)
        EXPECT_FALSE(line.contains(QStringLiteral("kettle-42"))) << line.toStdString();
}

TEST(MqttSecurity, WrongPasswordOrNoneIsRefusedInPlainWords)
{
    TestBroker broker(BrokerOptions{false, true, false});
    ASSERT_TRUE(broker.start()) << broker.why().toStdString();
    QTemporaryDir dir;
    const QString wrong = dir.filePath(QStringLiteral("wrong"));
    QFile f(wrong);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("teapot-7\n");
    f.close();

    Home withWrong(broker, QStringLiteral("wrong"), [&](MqttSettings& s) {
        s.user = TestBroker::user();
        s.passwordFile = wrong;
    });
    ASSERT_TRUE(withWrong.client->start().ok());
    ASSERT_TRUE(
        withWrong.pumpUntil([&] { return withWrong.client->state() == MqttClient::State::WaitingToRetry; }));
    EXPECT_TRUE(withWrong.client->lastProblem().contains(QStringLiteral("refused")))
        << withWrong.client->lastProblem().toStdString();
    EXPECT_TRUE(
        withWrong.client->lastProblem().contains(QStringLiteral("--mqtt-user and the password file")));
    EXPECT_EQ(withWrong.client->connects(), 0);
    for (const QString& line : withWrong.log)
        EXPECT_FALSE(line.contains(QStringLiteral("teapot-7"))) << line.toStdString();

    Home anonymous(broker, QStringLiteral("anonymous"));
    ASSERT_TRUE(anonymous.client->start().ok());
    ASSERT_TRUE(
        anonymous.pumpUntil([&] { return anonymous.client->state() == MqttClient::State::WaitingToRetry; }));
    EXPECT_TRUE(anonymous.client->lastProblem().contains(QStringLiteral("refused")));

    MqttSettings noUser;
    noUser.passwordFile = wrong;
    MqttClient client(noUser);
    Status started = client.start();
    ASSERT_FALSE(started.ok());
    EXPECT_TRUE(started.error().contains(QStringLiteral("needs --mqtt-user")));
}

} // namespace
} // namespace ts::mqtt::test
