// Actions for the robot's signals to people (the original's `light`, `torso`, `GUI`, `expression` and
// `APoss` commands): "light" shows a colour, "gesture" moves the torso (nod, look down ...), "ask" puts a
// question on the robot's screen whose answers become sensors (each answer sets its sensor to 1), "face"
// shows a face on the screen, "offer" shows or takes away a standing choice (its sensor is set to 1 each
// time the person chooses it).
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/actions/kinds.h"
#include "core/behaviour/condition.h"
#include "core/behaviour/houseindex.h"
#include "core/robot/robot.h"
#include "core/util/plaintext.h"
#include "core/util/words.h"

#include <QJsonArray>

namespace ts {

namespace {

// The colour words, for the translators (the stored form stays English).
[[maybe_unused]] const char* const kColourWords[] = {
    QT_TRANSLATE_NOOP("ts::Actions", "white"), QT_TRANSLATE_NOOP("ts::Actions", "yellow"),
    QT_TRANSLATE_NOOP("ts::Actions", "red"), QT_TRANSLATE_NOOP("ts::Actions", "green"),
    QT_TRANSLATE_NOOP("ts::Actions", "blue")};
// The faces, likewise.
[[maybe_unused]] const char* const kFaceWords[] = {
    QT_TRANSLATE_NOOP("ts::Actions", "basic"), QT_TRANSLATE_NOOP("ts::Actions", "happy"),
    QT_TRANSLATE_NOOP("ts::Actions", "sad"), QT_TRANSLATE_NOOP("ts::Actions", "surprised")};

class SignalAction : public Action
{
public:
    SignalAction(RobotCommand command, bool wait) : Action(wait), m_command(std::move(command)) {}
    ActionStart begin(ActionContext& ctx) const override
    {
        return ActionStart::robot(ctx.robot.start(m_command));
    }

protected:
    RobotCommand m_command;
};

class LightAction : public SignalAction
{
public:
    LightAction(const QString& colour, bool wait) : SignalAction(RobotCommand::light(colour), wait) {}
    QString kind() const override { return QStringLiteral("light"); }
    QString text(const HouseIndex&) const override
    {
        if (m_command.text == QLatin1String("off"))
            return words::Actions::tr("turn the light off");
        return words::Actions::tr("turn the light %1")
            .arg(words::Actions::tr(m_command.text.toUtf8().constData()));
    }
    QJsonObject toJson(const HouseIndex*) const override
    {
        QJsonObject o = baseJson();
        o.insert(QStringLiteral("colour"), m_command.text);
        return o;
    }
};

class GestureAction : public SignalAction
{
public:
    GestureAction(Gesture g, bool wait) : SignalAction(RobotCommand::torso(g), wait) {}
    QString kind() const override { return QStringLiteral("gesture"); }
    QString text(const HouseIndex&) const override
    {
        switch (m_command.gesture) {
        case Gesture::Nod:
            return words::Actions::tr("nod");
        case Gesture::LookDown:
            return words::Actions::tr("look down");
        case Gesture::LeanBack:
            return words::Actions::tr("lean back");
        case Gesture::Shake:
            return words::Actions::tr("shake the torso");
        case Gesture::Home:
            break;
        }
        return words::Actions::tr("stand up straight");
    }
    QJsonObject toJson(const HouseIndex*) const override
    {
        QJsonObject o = baseJson();
        o.insert(QStringLiteral("gesture"), gestureName(m_command.gesture));
        return o;
    }
};

class AskAction : public SignalAction
{
public:
    AskAction(const RobotQuestion& q, bool wait) : SignalAction(RobotCommand::ask(q), wait) {}
    QString kind() const override { return QStringLiteral("ask"); }
    QString text(const HouseIndex&) const override
    {
        QStringList answers;
        for (const RobotQuestion::Answer& a : m_command.question.answers)
            answers << quoted(a.text);
        return words::Actions::tr("ask %1 on the screen (%2)")
            .arg(quoted(m_command.question.text), answers.join(QStringLiteral(", ")));
    }
    QJsonObject toJson(const HouseIndex* names) const override
    {
        auto ref = [names](int id) { return names ? QJsonValue(names->sensorName(id)) : QJsonValue(id); };
        QJsonObject o = baseJson();
        o.insert(QStringLiteral("question"), m_command.question.text);
        QJsonArray answers;
        for (const RobotQuestion::Answer& a : m_command.question.answers)
            answers.append(
                QJsonObject{{QStringLiteral("text"), a.text}, {QStringLiteral("sensor"), ref(a.sensor)}});
        o.insert(QStringLiteral("answers"), answers);
        if (m_command.question.askingSensor)
            o.insert(QStringLiteral("asking"), ref(m_command.question.askingSensor));
        return o;
    }
    QList<int> sensorsWritten() const override
    {
        QList<int> ids;
        if (m_command.question.askingSensor)
            ids << m_command.question.askingSensor;
        return ids;
    }
};

class FaceAction : public SignalAction
{
public:
    FaceAction(const QString& face, bool wait) : SignalAction(RobotCommand::face(face), wait) {}
    QString kind() const override { return QStringLiteral("face"); }
    QString text(const HouseIndex&) const override
    {
        return words::Actions::tr("show a %1 face")
            .arg(words::Actions::tr(m_command.text.toUtf8().constData()));
    }
    QJsonObject toJson(const HouseIndex*) const override
    {
        QJsonObject o = baseJson();
        o.insert(QStringLiteral("face"), m_command.text);
        return o;
    }
};

class OfferAction : public SignalAction
{
public:
    OfferAction(const RobotQuestion::Answer& choice, bool show)
        : SignalAction(RobotCommand::offer(choice, show), true)
    {
    }
    QString kind() const override { return QStringLiteral("offer"); }
    QString text(const HouseIndex&) const override
    {
        return m_command.raise ? words::Actions::tr("offer %1 on the screen").arg(quoted(m_command.text))
                               : words::Actions::tr("take %1 off the screen").arg(quoted(m_command.text));
    }
    QJsonObject toJson(const HouseIndex* names) const override
    {
        QJsonObject o = baseJson();
        o.insert(QStringLiteral("text"), m_command.text);
        const int sensor = m_command.question.answers.value(0).sensor;
        o.insert(QStringLiteral("sensor"),
                 names ? QJsonValue(names->sensorName(sensor)) : QJsonValue(sensor));
        if (!m_command.raise)
            o.insert(QStringLiteral("show"), false);
        return o;
    }
};

Result<ActionPtr> parseOffer(const QJsonObject& o, bool, const HouseIndex& house, const QString& path)
{
    RobotQuestion::Answer choice;
    choice.text = o.value(QStringLiteral("text")).toString();
    if (choice.text.trimmed().isEmpty())
        return fail(QStringLiteral("%1.text: the choice has no words").arg(path));
    if (const QString why = plaintext::wordsProblem(choice.text); !why.isEmpty())
        return fail(QStringLiteral("%1.text: %2").arg(path, why));
    auto s = house.sensorRef(o.value(QStringLiteral("sensor")), path + QStringLiteral(".sensor"));
    if (!s)
        return fail(s.error());
    choice.sensor = *s;
    const QJsonValue show = o.value(QStringLiteral("show"));
    if (!show.isUndefined() && !show.isBool())
        return fail(QStringLiteral("%1.show: true (offer it) or false (take it away)").arg(path));
    return ActionPtr(std::make_shared<OfferAction>(choice, show.toBool(true)));
}

Result<ActionPtr> parseAsk(const QJsonObject& o, bool wait, const HouseIndex& house, const QString& path)
{
    RobotQuestion q;
    q.text = o.value(QStringLiteral("question")).toString();
    if (q.text.trimmed().isEmpty())
        return fail(QStringLiteral("%1.question: there is no question to ask").arg(path));
    if (const QString why = plaintext::wordsProblem(q.text); !why.isEmpty())
        return fail(QStringLiteral("%1.question: %2").arg(path, why));
    const QJsonArray answers = o.value(QStringLiteral("answers")).toArray();
    if (answers.isEmpty() || answers.size() > 6)
        return fail(QStringLiteral("%1.answers: a question has 1 to 6 answers, not %2")
                        .arg(path)
                        .arg(answers.size()));
    for (int i = 0; i < answers.size(); ++i) {
        const QString at = QStringLiteral("%1.answers[%2]").arg(path).arg(i);
        const QJsonObject a = answers.at(i).toObject();
        RobotQuestion::Answer answer;
        answer.text = a.value(QStringLiteral("text")).toString();
        if (answer.text.trimmed().isEmpty())
            return fail(QStringLiteral("%1.text: the answer has no words").arg(at));
        if (const QString why = plaintext::wordsProblem(answer.text); !why.isEmpty())
            return fail(QStringLiteral("%1.text: %2").arg(at, why));
        auto s = house.sensorRef(a.value(QStringLiteral("sensor")), at + QStringLiteral(".sensor"));
        if (!s)
            return fail(s.error());
        answer.sensor = *s;
        q.answers << answer;
    }
    if (o.contains(QStringLiteral("asking"))) {
        auto s = house.sensorRef(o.value(QStringLiteral("asking")), path + QStringLiteral(".asking"));
        if (!s)
            return fail(s.error());
        q.askingSensor = *s;
    }
    return ActionPtr(std::make_shared<AskAction>(q, wait));
}

} // namespace

void registerSignalActions(ActionFactory& f)
{
    f.registerKind(
        QStringLiteral("light"),
        [](const QJsonObject& o, bool wait, const HouseIndex&, const QString& path) -> Result<ActionPtr> {
            const QString c = o.value(QStringLiteral("colour")).toString();
            if (!lightColours().contains(c))
                return fail(QStringLiteral("%1.colour: the light can be %2, not %3")
                                .arg(path, lightColours().join(QStringLiteral(", ")), quoted(c)));
            return ActionPtr(std::make_shared<LightAction>(c, wait));
        });
    f.registerKind(
        QStringLiteral("gesture"),
        [](const QJsonObject& o, bool wait, const HouseIndex&, const QString& path) -> Result<ActionPtr> {
            const QString n = o.value(QStringLiteral("gesture")).toString();
            const auto g = gestureFromName(n);
            if (!g)
                return fail(QStringLiteral(
                                "%1.gesture: the robot can nod, look_down, lean_back, shake or home, not %2")
                                .arg(path, quoted(n)));
            return ActionPtr(std::make_shared<GestureAction>(*g, wait));
        });
    f.registerKind(QStringLiteral("ask"), parseAsk);
    f.registerKind(
        QStringLiteral("face"),
        [](const QJsonObject& o, bool wait, const HouseIndex&, const QString& path) -> Result<ActionPtr> {
            const QString n = o.value(QStringLiteral("face")).toString();
            if (!faceNames().contains(n))
                return fail(QStringLiteral("%1.face: the screen can show %2, not %3")
                                .arg(path, faceNames().join(QStringLiteral(", ")), quoted(n)));
            return ActionPtr(std::make_shared<FaceAction>(n, wait));
        });
    f.registerKind(QStringLiteral("offer"), parseOffer);
}

ActionPtr makeLight(const QString& colour, bool wait)
{
    return std::make_shared<LightAction>(colour, wait);
}
ActionPtr makeGesture(Gesture g, bool wait)
{
    return std::make_shared<GestureAction>(g, wait);
}
ActionPtr makeAsk(const RobotQuestion& q, bool wait)
{
    return std::make_shared<AskAction>(q, wait);
}

} // namespace ts
