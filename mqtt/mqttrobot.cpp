#include "mqtt/mqttrobot.h"

#include "core/house/houseobjects.h"
#include "core/store/sensorstore.h"
#include "core/util/faults.h"
#include "core/util/words.h"
#include "mqtt/messages.h"

#include <QJsonDocument>
#include <QJsonObject>

namespace ts::mqtt {

namespace {

bool isMove(RobotCommand::Kind k)
{
    return k == RobotCommand::Kind::MoveToPlace || k == RobotCommand::Kind::MoveToPerson;
}

QByteArray compact(const QJsonObject& o)
{
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

} // namespace

MqttRobot::MqttRobot(MqttClient& client, SensorStore& store, const HouseModel& house)
    : m_client(client), m_store(store), m_house(house)
{
}

Millis MqttRobot::timeoutOf(const RobotCommand& c) const
{
    if (c.timeout > 0)
        return c.timeout;
    if (m_client.settings().robotTimeout > 0)
        return m_client.settings().robotTimeout;
    // A question waits for the person, as long as a drive at least.
    return isMove(c.kind) || c.kind == RobotCommand::Kind::Ask ? kMoveTimeout : kOtherTimeout;
}

void MqttRobot::setSensor(int id, double value, const QString* text)
{
    if (!m_store.contains(id))
        return;
    faults::check(words::Store::tr("saving sensor %1").arg(id),
                  text ? m_store.set(id, value, *text) : m_store.set(id, value));
}

quint64 MqttRobot::start(const RobotCommand& command)
{
    const Millis now = m_store.clock().now();
    // One base: a new movement replaces the running one, as the Robot interface says.
    if (isMove(command.kind))
        for (auto it = m_commands.begin(); it != m_commands.end(); ++it)
            if (isMove(it->command.kind) && !it->status.finished())
                cancel(it.key());
    const quint64 id = m_next++;
    Command c{command, now, now + timeoutOf(command), {CommandStatus::State::Running, {}}};
    const QJsonObject json = robotCommandJson(id, command, m_house);
    if (Status s = m_client.publish(topic::robotCommand(m_client.settings().prefix), compact(json), 1, false);
        !s)
        c.status = {CommandStatus::State::Failed, s.error()};
    m_commands.insert(id, c);
    if (c.status.finished())
        return id;
    switch (command.kind) {
    case RobotCommand::Kind::MoveToPlace:
    case RobotCommand::Kind::MoveToPerson:
        setSensor(sensorid::kRobotMoving, 1);
        setSensor(sensorid::kRobotPlace, 0);
        break;
    case RobotCommand::Kind::Say:
        setSensor(sensorid::kRobotSpeaking, 1, &command.text);
        break;
    case RobotCommand::Kind::Ask:
        if (command.question.askingSensor)
            setSensor(command.question.askingSensor, 1);
        break;
    case RobotCommand::Kind::Tray:
    case RobotCommand::Kind::Light:
    case RobotCommand::Kind::Gesture:
    case RobotCommand::Kind::Face:
    case RobotCommand::Kind::Offer:
    case RobotCommand::Kind::Grasp:
    case RobotCommand::Kind::Put:
    case RobotCommand::Kind::HandOver:
    case RobotCommand::Kind::Receive:
        break; // the robot's own sensors say nothing of these until it is done
    }
    return id;
}

CommandStatus MqttRobot::status(quint64 id) const
{
    auto it = m_commands.constFind(id);
    return it == m_commands.constEnd()
               ? CommandStatus{CommandStatus::State::Unknown, QStringLiteral("no such command")}
               : it->status;
}

void MqttRobot::finish(quint64 id, Command& c, CommandStatus::State state, const QString& reason)
{
    Q_UNUSED(id);
    c.status = {state, reason};
    const bool done = state == CommandStatus::State::Succeeded;
    switch (c.command.kind) {
    case RobotCommand::Kind::MoveToPlace:
        setSensor(sensorid::kRobotMoving, 0);
        if (done) {
            setSensor(sensorid::kRobotPlace, c.command.placeId);
            if (const HousePlace* p = m_house.place(c.command.placeId))
                setSensor(sensorid::kRobotRoom, p->roomId);
        }
        break;
    case RobotCommand::Kind::MoveToPerson:
        setSensor(sensorid::kRobotMoving, 0);
        break;
    case RobotCommand::Kind::Say: {
        const QString none;
        setSensor(sensorid::kRobotSpeaking, 0, &none);
        break;
    }
    case RobotCommand::Kind::Tray:
        if (done)
            setSensor(sensorid::kTrayRaised, c.command.raise ? 1 : 0);
        break;
    case RobotCommand::Kind::Ask: {
        const RobotQuestion& q = c.command.question;
        if (done && c.answer >= 1 && c.answer <= q.answers.size() && q.answers[c.answer - 1].sensor)
            setSensor(q.answers[c.answer - 1].sensor, 1);
        if (q.askingSensor)
            setSensor(q.askingSensor, 0);
        break;
    }
    case RobotCommand::Kind::Grasp:
    case RobotCommand::Kind::Receive:
        if (done)
            moveObject(c.command.object, houseobjects::kOnTray);
        break;
    case RobotCommand::Kind::Put:
        // Put down where the robot stands (its place sensor, kept from its moves).
        if (done)
            if (const SensorState* at = m_store.find(sensorid::kRobotPlace); at && at->value > 0)
                moveObject(c.command.object, at->value);
        break;
    case RobotCommand::Kind::HandOver:
        if (done)
            moveObject(c.command.object, houseobjects::kWithPerson);
        break;
    case RobotCommand::Kind::Light:
    case RobotCommand::Kind::Gesture:
    case RobotCommand::Kind::Face:
    case RobotCommand::Kind::Offer:
        break;
    }
}

void MqttRobot::moveObject(int object, double to)
{
    setSensor(object, to);
    bool loaded = false;
    for (const HouseObject& o : m_house.objects)
        if (const SensorState* s = m_store.find(o.id); s && s->value == houseobjects::kOnTray)
            loaded = true;
    setSensor(sensorid::kTrayFull, loaded ? 1 : 0);
}

void MqttRobot::cancel(quint64 id)
{
    auto it = m_commands.find(id);
    if (it == m_commands.end() || it->status.finished())
        return;
    faults::check(words::Store::tr("telling the robot to stop"),
                  m_client.publish(topic::robotCommand(m_client.settings().prefix),
                                   compact({{QStringLiteral("id"), qint64(id)},
                                            {QStringLiteral("do"), QStringLiteral("cancel")}}),
                                   1, false));
    finish(id, *it, CommandStatus::State::Cancelled, {});
}

void MqttRobot::cancelAll()
{
    for (auto it = m_commands.begin(); it != m_commands.end(); ++it)
        if (!it->status.finished())
            cancel(it.key());
}

Status MqttRobot::handleStatus(const QByteArray& payload)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(payload, &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        return fail(QStringLiteral("the answer is not a JSON object like {\"id\": 3, \"state\": \"done\"}"));
    const QJsonObject o = doc.object();
    const double rawId = o.value(QStringLiteral("id")).toDouble(-1);
    if (rawId < 1 || rawId != double(quint64(rawId)))
        return fail(QStringLiteral("the answer has no command id"));
    const quint64 id = quint64(rawId);
    const QString state = o.value(QStringLiteral("state")).toString().trimmed().toLower();
    auto it = m_commands.find(id);
    if (it == m_commands.end())
        return fail(
            QStringLiteral("there is no command %1 (it may have been sent before this start)").arg(id));
    if (state == QLatin1String("running") || state == QLatin1String("accepted"))
        return {};
    if (state != QLatin1String("done") && state != QLatin1String("failed"))
        return fail(QStringLiteral("the state \"%1\" should be done or failed").arg(state.left(40)));
    if (it->status.finished())
        return {}; // a late answer to a command that timed out or was cancelled changes nothing
    if (it->command.kind == RobotCommand::Kind::Ask && state == QLatin1String("done")) {
        const int n = int(it->command.question.answers.size());
        const double answer = o.value(QStringLiteral("answer")).toDouble(0);
        if (answer < 1 || answer > n || answer != double(int(answer)))
            return fail(QStringLiteral("the answer to command %1, a question, needs \"answer\": 1 to %2 (the "
                                       "person's choice)")
                            .arg(id)
                            .arg(n));
        it->answer = int(answer);
    }
    QString reason = o.value(QStringLiteral("reason")).toString().trimmed().left(500);
    if (state == QLatin1String("failed") && reason.isEmpty())
        reason = QStringLiteral("the robot said it failed, without a reason");
    finish(id, *it,
           state == QLatin1String("done") ? CommandStatus::State::Succeeded : CommandStatus::State::Failed,
           reason);
    return {};
}

void MqttRobot::update()
{
    const Millis now = m_store.clock().now();
    for (auto it = m_commands.begin(); it != m_commands.end(); ++it)
        if (!it->status.finished() && now >= it->deadline)
            finish(it.key(), *it, CommandStatus::State::Failed,
                   QStringLiteral("the robot did not answer within %1 (nothing on %2 for command %3)")
                       .arg(housetime::formatDuration(it->deadline - it->startedAt),
                            topic::robotStatus(m_client.settings().prefix))
                       .arg(it.key()));
    // Forget commands finished long ago, so a long run does not grow.
    for (auto it = m_commands.begin(); it != m_commands.end();)
        it = it->status.finished() && now - it->deadline > kHour ? m_commands.erase(it) : std::next(it);
}

qsizetype MqttRobot::running() const
{
    return std::count_if(m_commands.cbegin(), m_commands.cend(),
                         [](const Command& c) { return !c.status.finished(); });
}

CommandMirror::CommandMirror(Robot& inner, MqttClient& client, const HouseModel& house)
    : m_inner(inner), m_client(client), m_house(house)
{
}

quint64 CommandMirror::start(const RobotCommand& command)
{
    const quint64 id = m_inner.start(command);
    faults::check(words::Store::tr("passing on the robot's command"),
                  m_client.publish(topic::robotCommand(m_client.settings().prefix),
                                   compact(robotCommandJson(id, command, m_house)), 1, false));
    return id;
}

void CommandMirror::cancel(quint64 id)
{
    m_inner.cancel(id);
    faults::check(words::Store::tr("telling the robot to stop"),
                  m_client.publish(topic::robotCommand(m_client.settings().prefix),
                                   compact({{QStringLiteral("id"), qint64(id)},
                                            {QStringLiteral("do"), QStringLiteral("cancel")}}),
                                   1, false));
}

} // namespace ts::mqtt
