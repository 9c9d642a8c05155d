#pragma once
// MqttSettings: how the bridge reaches a real home's broker (docs/mqtt.md). Built from the command line
// (`--mqtt mqtt://HOST:PORT`, `--mqtt-prefix`, `--mqtt-user`, `--mqtt-password-file`, `--mqtt-cafile`).
// The password is never part of the settings: only the file it is read from, when connecting, so it
// appears in no argument list, log or history.

#include "core/util/result.h"
#include "core/util/timeutil.h"

#include <QByteArray>
#include <QString>

namespace ts::mqtt {

struct MqttSettings
{
    QString host = QStringLiteral("127.0.0.1");
    int port = 1883;
    bool tls = false; ///< mqtts:// (or a CA file given): TLS, the broker's certificate checked
    QString caFile;   ///< the CA that signed the broker's certificate
    QString user;
    QString passwordFile; ///< the password is its first line
    QString prefix = QStringLiteral("teachshow");
    QString clientId; ///< empty: "teachshow-<prefix>", the same every start (persistent session)
    QString discoveryPrefix = QStringLiteral("homeassistant");
    int keepAliveSeconds = 30;
    Millis reconnectMin = kSecond; ///< first wait after a lost connection, doubled up to reconnectMax
    Millis reconnectMax = 30 * kSecond;
    Millis staleAfter = 2 * kHour; ///< a house sensor silent this long is marked stale; 0: never
    Millis robotTimeout = 0;       ///< a robot command's time-out when the action gives none; 0: per kind

    QString effectiveClientId() const;
    /// "mqtt://127.0.0.1:1883" (never with credentials), for messages.
    QString describe() const;
};

/// Reads "mqtt://HOST[:PORT]" or "mqtts://HOST[:PORT]" into `base`. A user or password in the address
/// is refused: they belong in --mqtt-user and a password file.
Result<MqttSettings> parseBrokerAddress(const QString& address, MqttSettings base = {});
/// Why a topic prefix cannot be used ("may not hold + or #"); empty when it can.
QString prefixProblem(const QString& prefix);
/// The password: the file's first line. Refused in words when missing, empty or not a small text file.
Result<QByteArray> readPasswordFile(const QString& path);
/// Reads "30s", "10m", "2h", "1d" or "0" (never).
std::optional<Millis> parseSilence(const QString& text);

} // namespace ts::mqtt
