// End to end: a broker, `teachshow run --mqtt` as a home runs it, the microwave switched on over MQTT,
// and the taught behaviour's robot command and the state messages coming back; the robot's answer, a
// clean stop (offline, exit 0) and a killed program (the broker's last will says offline).
#include "mqtttestpeer.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <csignal>

namespace ts::mqtt::test {
namespace {

using ts::test::TestBroker;

const char* kBehaviours = R"({"format": "teachshow-behaviours", "version": 1,
  "user_behaviours": [{"template": "whenever", "name": "Microwave on",
    "trigger": {"kind": "sensor", "sensor": "Microwave", "value": "On"},
    "actions": [{"do": "move_to", "place": "Kitchen Entrance"}, {"do": "say", "text": "Your meal is cooking"}]}]})";

struct MqttEndToEnd : testing::Test
{
    void SetUp() override
    {
        ASSERT_TRUE(broker.start()) << broker.why().toStdString();
        QFile f(dir.filePath(QStringLiteral("microwave.json")));
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(kBehaviours);
    }
    void TearDown() override
    {
        if (run.state() != QProcess::NotRunning) {
            run.kill();
            run.waitForFinished(5000);
        }
    }
    void startRun(const QStringList& extra = {})
    {
        run.setProcessChannelMode(QProcess::SeparateChannels);
        run.start(QStringLiteral(TEACHSHOW_BINARY),
                  QStringList{QStringLiteral("run"), QStringLiteral("--db"),
                              dir.filePath(QStringLiteral("home.db")), QStringLiteral("--mqtt"),
                              broker.address(), QStringLiteral("--behaviours"),
                              dir.filePath(QStringLiteral("microwave.json"))} +
                      extra);
        ASSERT_TRUE(run.waitForStarted(10000));
    }
    QString output() { return QString::fromUtf8(run.readAllStandardOutput() + run.readAllStandardError()); }

    TestBroker broker;
    QTemporaryDir dir;
    QProcess run;
};

TEST_F(MqttEndToEnd, MicrowaveOnOverMqttSendsTheTaughtRobotCommandAndStates)
{
    Peer watcher(broker, QStringLiteral("watcher"), {QStringLiteral("teachshow/#")});
    startRun({QStringLiteral("--robot"), QStringLiteral("mqtt")});
    ASSERT_TRUE(watcher.waitFor(QStringLiteral("teachshow/status"), "online", 30000))
        << output().toStdString();
    ASSERT_TRUE(watcher.waitFor(QStringLiteral("teachshow/state/54"), "\"word\":\"Off\"", 10000));

    watcher.publish(QStringLiteral("teachshow/house/Microwave/set"), "On");
    ASSERT_TRUE(watcher.waitFor(QStringLiteral("teachshow/state/54"), "\"word\":\"On\""));
    ASSERT_TRUE(watcher.waitFor(QStringLiteral("teachshow/robot/command"), "move_to", 10000))
        << output().toStdString();
    const QJsonObject command =
        QJsonDocument::fromJson(watcher.last.value(QStringLiteral("teachshow/robot/command"))).object();
    EXPECT_EQ(command.value(QStringLiteral("place")).toString(), QStringLiteral("Kitchen Entrance"));
    const qint64 id = command.value(QStringLiteral("id")).toInteger();
    ASSERT_GT(id, 0);

    // The robot arrives: the house knows where it is, and the behaviour's next step goes out.
    watcher.publish(QStringLiteral("teachshow/robot/status"),
                    QStringLiteral(R"({"id": %1, "state": "done"})").arg(id).toUtf8());
    ASSERT_TRUE(watcher.waitFor(QStringLiteral("teachshow/robot/command"), "Your meal is cooking", 10000))
        << output().toStdString();
    ASSERT_TRUE(watcher.waitFor(QStringLiteral("teachshow/state/100"), "\"value\":7"));

    ::kill(pid_t(run.processId()), SIGTERM);
    ASSERT_TRUE(run.waitForFinished(15000));
    EXPECT_EQ(run.exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(run.exitCode(), 0) << output().toStdString();
    ASSERT_TRUE(watcher.waitFor(QStringLiteral("teachshow/status"), "offline"));
    const QString said = output();
    EXPECT_TRUE(said.contains(QStringLiteral("Microwave on")))
        << said.toStdString(); // one line per robot action
    EXPECT_TRUE(said.contains(QStringLiteral("connected to ") + broker.address())) << said.toStdString();
}

TEST_F(MqttEndToEnd, AKilledProgramIsSaidOfflineByItsLastWill)
{
    Peer watcher(broker, QStringLiteral("watcher"), {QStringLiteral("teachshow/status")});
    startRun({QStringLiteral("--robot"), QStringLiteral("sim")});
    ASSERT_TRUE(watcher.waitFor(QStringLiteral("teachshow/status"), "online", 30000))
        << output().toStdString();
    run.kill(); // SIGKILL: no goodbye of its own
    run.waitForFinished(5000);
    // The broker notices within one and a half keep-alives at most; a closed socket it sees at once.
    ASSERT_TRUE(watcher.waitFor(QStringLiteral("teachshow/status"), "offline", 60000));
}

TEST_F(MqttEndToEnd, BadMqttOptionsAreRefusedNamingTheOption)
{
    run.start(QStringLiteral(TEACHSHOW_BINARY),
              {QStringLiteral("run"), QStringLiteral("--db"), dir.filePath(QStringLiteral("home.db")),
               QStringLiteral("--mqtt"), QStringLiteral("mqtt://carer:secret@127.0.0.1:1883")});
    ASSERT_TRUE(run.waitForFinished(30000));
    EXPECT_NE(run.exitCode(), 0);
    const QString said = output();
    EXPECT_TRUE(said.contains(QStringLiteral("--mqtt: the address may not hold a user or password")))
        << said.toStdString();
    EXPECT_FALSE(said.contains(QStringLiteral("secret")));

    run.start(QStringLiteral(TEACHSHOW_BINARY),
              {QStringLiteral("run"), QStringLiteral("--db"), dir.filePath(QStringLiteral("home.db")),
               QStringLiteral("--mqtt"), broker.address(), QStringLiteral("--robot"),
               QStringLiteral("android")});
    ASSERT_TRUE(run.waitForFinished(30000));
    EXPECT_NE(run.exitCode(), 0);
    EXPECT_TRUE(output().contains(QStringLiteral("--robot: \"android\" should be sim or mqtt")));
}

} // namespace
} // namespace ts::mqtt::test
