#include "mqtt/payloadreader.h"

#include "core/util/plaintext.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>
#include <cmath>

namespace ts::mqtt {

namespace {

constexpr qsizetype kMaxPayload = 64 * 1024;

const QStringList& commonOn()
{
    static const QStringList words{QStringLiteral("on"),      QStringLiteral("true"),
                                   QStringLiteral("open"),    QStringLiteral("yes"),
                                   QStringLiteral("active"),  QStringLiteral("occupied"),
                                   QStringLiteral("detected")};
    return words;
}

const QStringList& commonOff()
{
    static const QStringList words{
        QStringLiteral("off"), QStringLiteral("false"),    QStringLiteral("closed"), QStringLiteral("close"),
        QStringLiteral("no"),  QStringLiteral("inactive"), QStringLiteral("free"),   QStringLiteral("clear")};
    return words;
}

// One reading out of a payload: a word or a number (JSON true/false become words).
struct Token
{
    QString word;
    std::optional<double> number;
};

Token tokenOf(const QJsonValue& v)
{
    if (v.isBool())
        return {v.toBool() ? QStringLiteral("true") : QStringLiteral("false"), std::nullopt};
    if (v.isDouble())
        return {QString::number(v.toDouble()), v.toDouble()};
    const QString s = v.toString().trimmed();
    bool ok = false;
    const double d = s.toDouble(&ok);
    return {s, ok && std::isfinite(d) ? std::optional<double>(d) : std::nullopt};
}

QJsonValue fieldAt(const QJsonObject& o, const QString& path)
{
    QJsonValue v = o;
    for (const QString& key : path.split(QLatin1Char('.'))) {
        if (!v.isObject())
            return QJsonValue(QJsonValue::Undefined);
        v = v.toObject().value(key);
    }
    return v;
}

Result<Token> tokenise(const QByteArray& payload, const QString& jsonField)
{
    if (payload.size() > kMaxPayload)
        return fail(QStringLiteral("the message is longer than 64 kB"));
    const QByteArray trimmed = payload.trimmed();
    if (trimmed.isEmpty())
        return fail(QStringLiteral("the message is empty"));
    const bool looksLikeJson = trimmed.startsWith('{') || trimmed.startsWith('[') || trimmed.startsWith('"');
    if (jsonField.isEmpty() && !looksLikeJson) {
        const QString text = QString::fromUtf8(trimmed);
        if (plaintext::hasUnshowable(text, false))
            return fail(QStringLiteral("the message is not plain text"));
        return tokenOf(QJsonValue(text));
    }
    QJsonParseError error;
    // A bare JSON value ("ON", 12.5) parses as an array's only element.
    const QJsonDocument doc = QJsonDocument::fromJson(
        trimmed.startsWith('{') || trimmed.startsWith('[') ? trimmed : QByteArray("[") + trimmed + "]",
        &error);
    if (error.error != QJsonParseError::NoError)
        return fail(jsonField.isEmpty()
                        ? QStringLiteral("the message is not readable JSON")
                        : QStringLiteral("the message is not readable JSON (a field \"%1\" was expected)")
                              .arg(jsonField));
    if (!doc.isObject()) {
        const QJsonArray a = doc.array();
        if (!jsonField.isEmpty() || a.size() != 1 || a[0].isObject() || a[0].isArray())
            return fail(QStringLiteral("the message is a list, not a reading"));
        return tokenOf(a[0]);
    }
    const QJsonObject o = doc.object();
    QString field = jsonField;
    if (field.isEmpty()) {
        // Tasmota and Zigbee2MQTT switches say {"state": "ON"}; others {"value": 1}.
        for (const char* guess : {"state", "value"})
            if (o.contains(QLatin1String(guess)))
                field = QLatin1String(guess);
        if (field.isEmpty())
            return fail(
                QStringLiteral("the message is a JSON object; say which field to read with \"json\" in the "
                               "house file"));
    }
    const QJsonValue v = fieldAt(o, field);
    if (v.isUndefined() || v.isNull())
        return fail(QStringLiteral("the message has no field \"%1\"").arg(field));
    if (v.isObject() || v.isArray())
        return fail(
            QStringLiteral("the field \"%1\" is not a reading (it holds an object or a list)").arg(field));
    return tokenOf(v);
}

std::optional<double> wordValue(const QString& word, const SensorState& s, const QStringList& on,
                                const QStringList& off)
{
    if (on.contains(word, Qt::CaseInsensitive))
        return 1;
    if (off.contains(word, Qt::CaseInsensitive))
        return 0;
    if (!s.activeWord.isEmpty() && word.compare(s.activeWord, Qt::CaseInsensitive) == 0)
        return 1;
    if (!s.inactiveWord.isEmpty() && word.compare(s.inactiveWord, Qt::CaseInsensitive) == 0)
        return 0;
    return std::nullopt;
}

QString expectedWords(const SensorState& s)
{
    return QStringLiteral("%1/%2, ON/OFF, open/closed, true/false or a number")
        .arg(s.activeWord, s.inactiveWord);
}

} // namespace

Result<double> readMapped(const SensorMapping& mapping, const QByteArray& payload, const SensorState& sensor)
{
    auto token = tokenise(payload, mapping.jsonField);
    if (!token)
        return fail(token.error());
    double value = 0;
    if (mapping.above) {
        if (!token->number)
            return fail(
                QStringLiteral("\"%1\" is not a number (a number above %2 means %3)")
                    .arg(plaintext::shown(token->word), QString::number(*mapping.above), sensor.activeWord));
        value = *token->number > *mapping.above ? 1 : 0;
    } else if (!mapping.onWords.isEmpty() || !mapping.offWords.isEmpty()) {
        const auto v = wordValue(token->word, SensorState{}, mapping.onWords, mapping.offWords);
        if (!v)
            return fail(QStringLiteral("\"%1\" is none of the words the house file gives (%2 / %3)")
                            .arg(plaintext::shown(token->word), mapping.onWords.join(QStringLiteral(", ")),
                                 mapping.offWords.join(QStringLiteral(", "))));
        value = *v;
    } else if (token->number) {
        value = *token->number > 0 ? 1 : 0;
    } else if (const auto v = wordValue(token->word, sensor, commonOn(), commonOff())) {
        value = *v;
    } else {
        return fail(QStringLiteral("\"%1\" is not a reading (expected %2)")
                        .arg(plaintext::shown(token->word), expectedWords(sensor)));
    }
    // Zigbee2MQTT's contact is true while the magnet touches: the door is closed.
    const bool invert = mapping.invert.value_or(
        mapping.jsonField.compare(QLatin1String("contact"), Qt::CaseInsensitive) == 0);
    return invert ? 1 - value : value;
}

Result<double> readSetValue(const QByteArray& payload, const SensorState& sensor)
{
    auto token = tokenise(payload, {});
    if (!token)
        return fail(token.error());
    const bool twoState = sensor.kind == SensorKind::Physical;
    if (token->number)
        return twoState ? (*token->number != 0 ? 1.0 : 0.0) : *token->number;
    if (const auto v = wordValue(token->word, sensor, commonOn(), commonOff()))
        return *v;
    return fail(QStringLiteral("\"%1\" is not a value for %2 (expected %3)")
                    .arg(plaintext::shown(token->word), sensor.name, expectedWords(sensor)));
}

QString quotedPayload(const QByteArray& payload)
{
    return plaintext::shown(QString::fromUtf8(payload.left(200)).simplified(), 60);
}

} // namespace ts::mqtt
