#include "app/mqttoptions.h"

#include <QFileInfo>

namespace ts::app {

void addMqttOptions(QCommandLineParser& p)
{
    p.addOption(
        {QStringLiteral("mqtt"),
         QStringLiteral("Run a real home: its broker, mqtt://HOST:PORT or mqtts://HOST:PORT (docs/mqtt.md)."),
         QStringLiteral("url")});
    p.addOption({QStringLiteral("mqtt-prefix"),
                 QStringLiteral("The house's topics begin with this (default teachshow)."),
                 QStringLiteral("prefix"), QStringLiteral("teachshow")});
    p.addOption({QStringLiteral("mqtt-user"), QStringLiteral("The user name on the broker."),
                 QStringLiteral("user")});
    p.addOption(
        {QStringLiteral("mqtt-password-file"),
         QStringLiteral("A file whose first line is the broker password (never give the password itself)."),
         QStringLiteral("file")});
    p.addOption({QStringLiteral("mqtt-cafile"),
                 QStringLiteral("The CA certificate that signed the broker's (TLS)."),
                 QStringLiteral("file")});
    p.addOption({QStringLiteral("mqtt-stale-after"),
                 QStringLiteral("A house sensor silent this long is marked stale (default 2h; 0: never)."),
                 QStringLiteral("time"), QStringLiteral("2h")});
    p.addOption(
        {QStringLiteral("robot"),
         QStringLiteral("With --mqtt: mqtt (the robot answers over MQTT, the default) or sim (the simulated "
                        "robot acts; its commands are still published)."),
         QStringLiteral("sim|mqtt"), QStringLiteral("mqtt")});
}

Result<std::optional<MqttChoice>> mqttChoice(const QCommandLineParser& p)
{
    if (!p.isSet(QStringLiteral("mqtt"))) {
        for (const char* o : {"mqtt-user", "mqtt-password-file", "mqtt-cafile"})
            if (p.isSet(QLatin1String(o)))
                return fail(QStringLiteral("--%1 needs --mqtt (the broker's address)").arg(QLatin1String(o)));
        return std::optional<MqttChoice>{};
    }
    MqttChoice choice;
    auto settings = mqtt::parseBrokerAddress(p.value(QStringLiteral("mqtt")));
    if (!settings)
        return fail(settings.error());
    choice.settings = *settings;
    choice.settings.prefix = p.value(QStringLiteral("mqtt-prefix")).trimmed();
    if (const QString why = mqtt::prefixProblem(choice.settings.prefix); !why.isEmpty())
        return fail(QStringLiteral("--mqtt-prefix: %1").arg(why));
    choice.settings.user = p.value(QStringLiteral("mqtt-user"));
    choice.settings.passwordFile = p.value(QStringLiteral("mqtt-password-file"));
    if (!choice.settings.passwordFile.isEmpty()) {
        // Read once now, so a wrong file is said before anything starts; the client reads it again.
        if (auto pw = mqtt::readPasswordFile(choice.settings.passwordFile); !pw)
            return fail(pw.error());
        if (choice.settings.user.isEmpty())
            return fail(QStringLiteral("--mqtt-password-file needs --mqtt-user: whose password is it?"));
    }
    choice.settings.caFile = p.value(QStringLiteral("mqtt-cafile"));
    if (!choice.settings.caFile.isEmpty() && !QFileInfo(choice.settings.caFile).isFile())
        return fail(QStringLiteral("--mqtt-cafile: there is no file %1").arg(choice.settings.caFile));
    const auto silence = mqtt::parseSilence(p.value(QStringLiteral("mqtt-stale-after")));
    if (!silence)
        return fail(QStringLiteral("--mqtt-stale-after: \"%1\" is not a time like 30m, 2h or 0")
                        .arg(p.value(QStringLiteral("mqtt-stale-after")).left(40)));
    choice.settings.staleAfter = *silence;
    const QString robot = p.value(QStringLiteral("robot")).trimmed().toLower();
    if (robot == QLatin1String("sim"))
        choice.robot = mqtt::MqttHome::RobotKind::Simulated;
    else if (robot != QLatin1String("mqtt"))
        return fail(QStringLiteral("--robot: \"%1\" should be sim or mqtt").arg(robot.left(40)));
    return std::optional<MqttChoice>{choice};
}

} // namespace ts::app
