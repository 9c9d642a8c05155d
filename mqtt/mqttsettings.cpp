#include "mqtt/mqttsettings.h"

#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QUrl>

namespace ts::mqtt {

QString MqttSettings::effectiveClientId() const
{
    return clientId.isEmpty() ? QStringLiteral("teachshow-") + prefix : clientId;
}

QString MqttSettings::describe() const
{
    return QStringLiteral("%1://%2:%3")
        .arg(tls ? QStringLiteral("mqtts") : QStringLiteral("mqtt"), host)
        .arg(port);
}

QString prefixProblem(const QString& prefix)
{
    if (prefix.trimmed().isEmpty())
        return QStringLiteral("the topic prefix is empty");
    if (prefix.contains(QLatin1Char('+')) || prefix.contains(QLatin1Char('#')))
        return QStringLiteral("the topic prefix \"%1\" may not hold + or #").arg(prefix.left(40));
    if (prefix.startsWith(QLatin1Char('/')) || prefix.endsWith(QLatin1Char('/')))
        return QStringLiteral("the topic prefix \"%1\" should not start or end with /").arg(prefix.left(40));
    if (prefix.size() > 100)
        return QStringLiteral("the topic prefix is longer than 100 characters");
    return {};
}

Result<MqttSettings> parseBrokerAddress(const QString& address, MqttSettings base)
{
    const QUrl url(address.trimmed(), QUrl::StrictMode);
    const QString scheme = url.scheme().toLower();
    if (!url.isValid() || (scheme != QLatin1String("mqtt") && scheme != QLatin1String("mqtts")) ||
        url.host().isEmpty())
        return fail(
            QStringLiteral("--mqtt: \"%1\" is not a broker address; write it like mqtt://192.0.2.10:1883 "
                           "(or mqtts:// for TLS)")
                .arg(address.left(80)));
    if (!url.userName().isEmpty() || !url.password().isEmpty())
        return fail(
            QStringLiteral("--mqtt: the address may not hold a user or password (they would show in the "
                           "list of running programs); use --mqtt-user and --mqtt-password-file"));
    if (!url.path().isEmpty() && url.path() != QLatin1String("/"))
        return fail(QStringLiteral("--mqtt: the address should end after the port (mqtt://HOST:PORT)"));
    base.tls = scheme == QLatin1String("mqtts");
    base.host = url.host();
    base.port = url.port(base.tls ? 8883 : 1883);
    if (base.port < 1 || base.port > 65535)
        return fail(QStringLiteral("--mqtt: the port should be 1 to 65535"));
    return base;
}

Result<QByteArray> readPasswordFile(const QString& path)
{
    QFile f(path);
    const QString name = QFileInfo(path).fileName();
    if (!QFileInfo(path).isFile())
        return fail(QStringLiteral("--mqtt-password-file: there is no file %1").arg(name));
    if (QFileInfo(path).size() > 4096)
        return fail(
            QStringLiteral("--mqtt-password-file: %1 is not a password file (more than 4 kB)").arg(name));
    if (!f.open(QIODevice::ReadOnly))
        return fail(QStringLiteral("--mqtt-password-file: %1 cannot be read: %2").arg(name, f.errorString()));
    QByteArray first = f.readLine();
    while (first.endsWith('\n') || first.endsWith('\r'))
        first.chop(1);
    if (first.isEmpty())
        return fail(
            QStringLiteral("--mqtt-password-file: the first line of %1 is empty; it should be the password")
                .arg(name));
    return first;
}

std::optional<Millis> parseSilence(const QString& text)
{
    static const QRegularExpression re(QStringLiteral("^\\s*(\\d{1,6})\\s*(s|m|h|d)?\\s*$"));
    const auto m = re.match(text.toLower());
    if (!m.hasMatch())
        return std::nullopt;
    const qint64 n = m.captured(1).toLongLong();
    const QString u = m.captured(2);
    const Millis unit = u == QLatin1String("d")   ? kDay
                        : u == QLatin1String("h") ? kHour
                        : u == QLatin1String("m") ? kMinute
                                                  : kSecond;
    if (n * unit > 365 * kDay)
        return std::nullopt;
    return n * unit;
}

} // namespace ts::mqtt
