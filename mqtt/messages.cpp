#include "mqtt/messages.h"

#include "core/behaviour/outbox.h"
#include "core/house/housemodel.h"

#include <QJsonArray>
#include <QJsonDocument>

namespace ts::mqtt {

namespace {

// A topic level may not hold the wildcards or the separator.
QString level(QString text)
{
    for (QChar& c : text)
        if (c == QLatin1Char('/') || c == QLatin1Char('+') || c == QLatin1Char('#') || c.unicode() < 32)
            c = QLatin1Char('_');
    return text;
}

QString node(const QString& prefix)
{
    return QStringLiteral("teachshow_") + level(prefix).replace(QLatin1Char(' '), QLatin1Char('_'));
}

} // namespace

namespace topic {

QString status(const QString& prefix)
{
    return prefix + QStringLiteral("/status");
}
QString state(const QString& prefix, int sensorId)
{
    return prefix + QStringLiteral("/state/") + QString::number(sensorId);
}
QString setPattern(const QString& prefix)
{
    return prefix + QStringLiteral("/house/+/set");
}
QString robotCommand(const QString& prefix)
{
    return prefix + QStringLiteral("/robot/command");
}
QString robotStatus(const QString& prefix)
{
    return prefix + QStringLiteral("/robot/status");
}
QString carer(const QString& prefix, const QString& contact)
{
    return prefix + QStringLiteral("/carer/") + level(contact);
}
QString discovery(const QString& discoveryPrefix, const QString& prefix, int sensorId)
{
    return QStringLiteral("%1/binary_sensor/%2/sensor_%3/config")
        .arg(discoveryPrefix, node(prefix))
        .arg(sensorId);
}
QString setTarget(const QString& prefix, const QString& t)
{
    const QString head = prefix + QStringLiteral("/house/");
    if (!t.startsWith(head) || !t.endsWith(QLatin1String("/set")))
        return {};
    const QString middle = t.mid(head.size(), t.size() - head.size() - 4);
    return middle.contains(QLatin1Char('/')) ? QString() : middle;
}

} // namespace topic

QString isoTime(Millis t)
{
    return housetime::toDateTime(t).toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss.zzz"));
}

QByteArray stateJson(const SensorState& s, bool stale)
{
    const QJsonObject o{{QStringLiteral("name"), s.name},
                        {QStringLiteral("value"), s.value},
                        {QStringLiteral("word"), s.valueWord()},
                        {QStringLiteral("changed_at"), isoTime(s.changedAt)},
                        {QStringLiteral("stale"), stale}};
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

QByteArray discoveryJson(const SensorState& s, const QString& prefix)
{
    const QString id = node(prefix);
    const QJsonObject device{{QStringLiteral("identifiers"), QJsonArray{id}},
                             {QStringLiteral("name"), QStringLiteral("Teach Me - Show Me (%1)").arg(prefix)},
                             {QStringLiteral("manufacturer"), QStringLiteral("Teach Me - Show Me")},
                             {QStringLiteral("model"), QStringLiteral("house runtime")}};
    const QJsonObject o{
        {QStringLiteral("name"), s.name},
        {QStringLiteral("unique_id"), QStringLiteral("%1_%2").arg(id).arg(s.id)},
        {QStringLiteral("state_topic"), topic::state(prefix, s.id)},
        {QStringLiteral("value_template"), QStringLiteral("{{ 'ON' if value_json.value else 'OFF' }}")},
        {QStringLiteral("json_attributes_topic"), topic::state(prefix, s.id)},
        {QStringLiteral("availability_topic"), topic::status(prefix)},
        {QStringLiteral("payload_available"), QStringLiteral("online")},
        {QStringLiteral("payload_not_available"), QStringLiteral("offline")},
        {QStringLiteral("device"), device}};
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

QJsonObject robotCommandJson(quint64 id, const RobotCommand& c, const HouseModel& house)
{
    QJsonObject o{{QStringLiteral("id"), qint64(id)}};
    switch (c.kind) {
    case RobotCommand::Kind::MoveToPlace: {
        o.insert(QStringLiteral("do"), QStringLiteral("move_to"));
        const HousePlace* p = house.place(c.placeId);
        o.insert(QStringLiteral("place"), p ? p->name : QString::number(c.placeId));
        o.insert(QStringLiteral("place_id"), c.placeId);
        if (p) {
            o.insert(QStringLiteral("x"), p->x);
            o.insert(QStringLiteral("y"), p->y);
            o.insert(QStringLiteral("orientation"), p->orientation);
        }
        break;
    }
    case RobotCommand::Kind::MoveToPerson:
        o.insert(QStringLiteral("do"), QStringLiteral("go_to_person"));
        break;
    case RobotCommand::Kind::Tray:
        o.insert(QStringLiteral("do"), QStringLiteral("tray"));
        o.insert(QStringLiteral("position"), c.raise ? QStringLiteral("up") : QStringLiteral("down"));
        break;
    case RobotCommand::Kind::Say:
        o.insert(QStringLiteral("do"), QStringLiteral("say"));
        o.insert(QStringLiteral("text"), c.text);
        break;
    case RobotCommand::Kind::Light:
        o.insert(QStringLiteral("do"), QStringLiteral("light"));
        o.insert(QStringLiteral("colour"), c.text);
        break;
    case RobotCommand::Kind::Gesture:
        o.insert(QStringLiteral("do"), QStringLiteral("gesture"));
        o.insert(QStringLiteral("gesture"), gestureName(c.gesture));
        break;
    case RobotCommand::Kind::Ask: {
        o.insert(QStringLiteral("do"), QStringLiteral("ask"));
        o.insert(QStringLiteral("text"), c.question.text);
        QJsonArray answers;
        for (const RobotQuestion::Answer& a : c.question.answers)
            answers.append(a.text);
        o.insert(QStringLiteral("answers"), answers);
        break;
    }
    case RobotCommand::Kind::Face:
        o.insert(QStringLiteral("do"), QStringLiteral("face"));
        o.insert(QStringLiteral("face"), c.text);
        break;
    case RobotCommand::Kind::Offer:
        o.insert(QStringLiteral("do"), QStringLiteral("offer"));
        o.insert(QStringLiteral("text"), c.text);
        o.insert(QStringLiteral("show"), c.raise);
        break;
    case RobotCommand::Kind::Grasp:
    case RobotCommand::Kind::Put:
    case RobotCommand::Kind::HandOver:
    case RobotCommand::Kind::Receive: {
        // Fetch and carry (issue 15): the object by name and by its sensor's id.
        const char* what = c.kind == RobotCommand::Kind::Grasp      ? "grasp"
                           : c.kind == RobotCommand::Kind::Put      ? "put"
                           : c.kind == RobotCommand::Kind::HandOver ? "hand_over"
                                                                    : "receive";
        o.insert(QStringLiteral("do"), QString::fromLatin1(what));
        const HouseObject* obj = house.object(c.object);
        o.insert(QStringLiteral("object"), obj ? obj->name : QString::number(c.object));
        o.insert(QStringLiteral("object_id"), c.object);
        break;
    }
    default:
        break;
    }
    if (c.timeout > 0)
        o.insert(QStringLiteral("timeout_s"), double(c.timeout) / 1000.0);
    return o;
}

QByteArray carerJson(const OutboxMessage& m)
{
    const QJsonObject o{{QStringLiteral("id"), m.id},
                        {QStringLiteral("at"), isoTime(m.at)},
                        {QStringLiteral("contact"), m.contact},
                        {QStringLiteral("message"), m.message},
                        {QStringLiteral("behaviour"), m.behaviourName}};
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

} // namespace ts::mqtt
