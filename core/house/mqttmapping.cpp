#include "core/house/mqttmapping.h"

#include "core/util/plaintext.h"

#include <QJsonArray>
#include <cmath>

namespace ts::housefile {

namespace {

constexpr qsizetype kMaxTopic = 200;
constexpr qsizetype kMaxWords = 20;

QString field(const QString& path, const char* key)
{
    return path + QLatin1Char('.') + QLatin1String(key);
}

// A payload word may be written as text, a number or true/false; all compare as text.
Result<QStringList> words(const QJsonValue& v, const QString& path)
{
    if (v.isUndefined() || v.isNull())
        return QStringList{};
    const QJsonArray list = v.isArray() ? v.toArray() : QJsonArray{v};
    if (list.isEmpty() || list.size() > kMaxWords)
        return fail(QStringLiteral("%1: should list 1 to %2 payload words").arg(path).arg(kMaxWords));
    QStringList out;
    for (const QJsonValue& w : list) {
        if (w.isBool())
            out.append(w.toBool() ? QStringLiteral("true") : QStringLiteral("false"));
        else if (w.isDouble() && std::isfinite(w.toDouble()))
            out.append(QString::number(w.toDouble()));
        else if (w.isString() && !w.toString().trimmed().isEmpty() && w.toString().size() <= kMaxTopic &&
                 !plaintext::hasUnshowable(w.toString(), false))
            out.append(w.toString().trimmed());
        else
            return fail(QStringLiteral("%1: each payload word should be a short text, a number or true/false")
                            .arg(path));
    }
    return out;
}

} // namespace

Result<SensorMapping> parseMapping(const QJsonValue& value, const QString& path)
{
    if (!value.isObject())
        return fail(QStringLiteral(
                        "%1: should be an object with fields, like {\"topic\": \"zigbee2mqtt/kitchen_door\", "
                        "\"json\": \"contact\"}")
                        .arg(path));
    const QJsonObject o = value.toObject();
    static const QStringList known{QStringLiteral("topic"), QStringLiteral("json"), QStringLiteral("above"),
                                   QStringLiteral("on"),    QStringLiteral("off"),  QStringLiteral("invert")};
    for (auto it = o.begin(); it != o.end(); ++it)
        if (!known.contains(it.key()))
            return fail(QStringLiteral("%1: unknown field \"%2\" (use: %3)")
                            .arg(path, it.key().left(40), known.join(QStringLiteral(", "))));

    SensorMapping m;
    const QJsonValue topic = o.value(QStringLiteral("topic"));
    if (!topic.isString() || topic.toString().trimmed().isEmpty())
        return fail(QStringLiteral("%1: the topic is missing (the MQTT topic the sensor is published on)")
                        .arg(field(path, "topic")));
    m.topic = topic.toString().trimmed();
    if (m.topic.size() > kMaxTopic)
        return fail(
            QStringLiteral("%1: is longer than %2 characters").arg(field(path, "topic")).arg(kMaxTopic));
    if (m.topic.contains(QLatin1Char('+')) || m.topic.contains(QLatin1Char('#')))
        return fail(QStringLiteral("%1: may not hold + or # (name one topic, not a pattern)")
                        .arg(field(path, "topic")));
    if (plaintext::hasUnshowable(m.topic, false))
        return fail(
            QStringLiteral("%1: has a character that cannot be shown (such as a NUL or a control character)")
                .arg(field(path, "topic")));

    const QJsonValue json = o.value(QStringLiteral("json"));
    if (!json.isUndefined() && !json.isNull()) {
        if (!json.isString() || json.toString().trimmed().isEmpty() || json.toString().size() > kMaxTopic)
            return fail(
                QStringLiteral("%1: should be the name of the payload's field to read, like \"contact\"")
                    .arg(field(path, "json")));
        m.jsonField = json.toString().trimmed();
    }

    const QJsonValue above = o.value(QStringLiteral("above"));
    if (!above.isUndefined() && !above.isNull()) {
        if (!above.isDouble() || !std::isfinite(above.toDouble()))
            return fail(QStringLiteral("%1: should be a number (a plug's watts above it mean On)")
                            .arg(field(path, "above")));
        m.above = above.toDouble();
    }

    auto on = words(o.value(QStringLiteral("on")), field(path, "on"));
    if (!on)
        return fail(on.error());
    auto off = words(o.value(QStringLiteral("off")), field(path, "off"));
    if (!off)
        return fail(off.error());
    m.onWords = *on;
    m.offWords = *off;
    if (m.above && (!m.onWords.isEmpty() || !m.offWords.isEmpty()))
        return fail(QStringLiteral("%1: give either \"above\" (a number) or \"on\"/\"off\" (words), not both")
                        .arg(path));
    for (const QString& w : m.onWords)
        if (m.offWords.contains(w, Qt::CaseInsensitive))
            return fail(QStringLiteral("%1: \"%2\" cannot mean both on and off").arg(path, w));

    const QJsonValue invert = o.value(QStringLiteral("invert"));
    if (!invert.isUndefined() && !invert.isNull()) {
        if (!invert.isBool())
            return fail(QStringLiteral("%1: should be true or false").arg(field(path, "invert")));
        m.invert = invert.toBool();
    }
    return m;
}

QJsonObject serialiseMapping(const SensorMapping& m)
{
    QJsonObject o{{QStringLiteral("topic"), m.topic}};
    if (!m.jsonField.isEmpty())
        o.insert(QStringLiteral("json"), m.jsonField);
    if (m.above)
        o.insert(QStringLiteral("above"), *m.above);
    if (!m.onWords.isEmpty())
        o.insert(QStringLiteral("on"), QJsonArray::fromStringList(m.onWords));
    if (!m.offWords.isEmpty())
        o.insert(QStringLiteral("off"), QJsonArray::fromStringList(m.offWords));
    if (m.invert)
        o.insert(QStringLiteral("invert"), *m.invert);
    return o;
}

} // namespace ts::housefile
