// Actions that command the robot: "move_to" a place, "go_to_person", "tray" up or down, "say" a text.
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/actions/kinds.h"
#include "core/behaviour/condition.h"
#include "core/behaviour/houseindex.h"
#include "core/robot/robot.h"
#include "core/util/plaintext.h"
#include "core/util/words.h"

namespace ts {

namespace {

class RobotAction : public Action
{
public:
    RobotAction(RobotCommand command, bool wait) : Action(wait), m_command(std::move(command)) {}
    ActionStart begin(ActionContext& ctx) const override
    {
        return ActionStart::robot(ctx.robot.start(m_command));
    }

protected:
    RobotCommand m_command;
};

class MoveToAction : public RobotAction
{
public:
    MoveToAction(int place, bool wait) : RobotAction(RobotCommand::moveTo(place), wait) {}
    QString kind() const override { return QStringLiteral("move_to"); }
    QString text(const HouseIndex& house) const override
    {
        const int id = m_command.placeId, room = house.roomOf(id);
        // "In the Kitchen", the middle of a room: "go into the Kitchen", in the room's shown name.
        if (house.locationName(id).startsWith(QStringLiteral("In the "), Qt::CaseInsensitive) && room &&
            room != id)
            return words::Actions::tr("go into the %1").arg(house.shownLocationName(room));
        return words::Actions::tr("go to the %1").arg(house.shownLocationName(id));
    }
    QJsonObject toJson(const HouseIndex* names) const override
    {
        QJsonObject o = baseJson();
        o.insert(QStringLiteral("place"),
                 names ? QJsonValue(names->locationName(m_command.placeId)) : QJsonValue(m_command.placeId));
        return o;
    }
    ActionStart begin(ActionContext& ctx) const override
    {
        const Location* l = ctx.house.location(m_command.placeId);
        if (!l || !l->robot)
            return ActionStart::failed(words::Actions::tr("the robot cannot go to the %1")
                                           .arg(ctx.house.shownLocationName(m_command.placeId)));
        return RobotAction::begin(ctx);
    }
};

class PersonAction : public RobotAction
{
public:
    explicit PersonAction(bool wait) : RobotAction(RobotCommand::moveToPerson(), wait) {}
    QString kind() const override { return QStringLiteral("go_to_person"); }
    QString text(const HouseIndex&) const override { return words::Actions::tr("go to where I am"); }
    QJsonObject toJson(const HouseIndex*) const override { return baseJson(); }
};

class TrayAction : public RobotAction
{
public:
    TrayAction(bool up, bool wait) : RobotAction(RobotCommand::tray(up), wait) {}
    QString kind() const override { return QStringLiteral("tray"); }
    QString text(const HouseIndex&) const override
    {
        return m_command.raise ? words::Actions::tr("raise the tray") : words::Actions::tr("lower the tray");
    }
    QJsonObject toJson(const HouseIndex*) const override
    {
        QJsonObject o = baseJson();
        o.insert(QStringLiteral("position"), m_command.raise ? QStringLiteral("up") : QStringLiteral("down"));
        return o;
    }
};

class SayAction : public RobotAction
{
public:
    SayAction(const QString& text, bool wait) : RobotAction(RobotCommand::say(text), wait) {}
    QString kind() const override { return QStringLiteral("say"); }
    QString text(const HouseIndex&) const override
    {
        return words::Actions::tr("say %1").arg(quoted(m_command.text));
    }
    QJsonObject toJson(const HouseIndex*) const override
    {
        QJsonObject o = baseJson();
        o.insert(QStringLiteral("text"), m_command.text);
        return o;
    }
};

} // namespace

void registerRobotActions(ActionFactory& f)
{
    f.registerKind(QStringLiteral("move_to"),
                   [](const QJsonObject& o, bool wait, const HouseIndex& house,
                      const QString& path) -> Result<ActionPtr> {
                       auto id = house.locationRef(o.value(QStringLiteral("place")),
                                                   path + QStringLiteral(".place"), {});
                       if (!id)
                           return fail(id.error());
                       if (!house.location(*id)->robot)
                           return fail(QStringLiteral("%1.place: the robot cannot go to the %2")
                                           .arg(path, house.locationName(*id)));
                       return ActionPtr(std::make_shared<MoveToAction>(*id, wait));
                   });
    f.registerKind(QStringLiteral("go_to_person"),
                   [](const QJsonObject&, bool wait, const HouseIndex&, const QString&) -> Result<ActionPtr> {
                       return ActionPtr(std::make_shared<PersonAction>(wait));
                   });
    f.registerKind(
        QStringLiteral("tray"),
        [](const QJsonObject& o, bool wait, const HouseIndex&, const QString& path) -> Result<ActionPtr> {
            const QString p = o.value(QStringLiteral("position")).toString();
            if (p != QLatin1String("up") && p != QLatin1String("down"))
                return fail(QStringLiteral("%1.position: the tray goes \"up\" or \"down\", not %2")
                                .arg(path, quoted(p)));
            return ActionPtr(std::make_shared<TrayAction>(p == QLatin1String("up"), wait));
        });
    f.registerKind(
        QStringLiteral("say"),
        [](const QJsonObject& o, bool wait, const HouseIndex&, const QString& path) -> Result<ActionPtr> {
            // Kept exactly as written: the words are the person's.
            const QString text = o.value(QStringLiteral("text")).toString();
            if (const QString why = plaintext::wordsProblem(text); !why.isEmpty())
                return fail(QStringLiteral("%1.text: %2").arg(path, why));
            return ActionPtr(std::make_shared<SayAction>(text, wait));
        });
}

ActionPtr makeMoveTo(int place, bool wait)
{
    return std::make_shared<MoveToAction>(place, wait);
}
ActionPtr makeGoToPerson(bool wait)
{
    return std::make_shared<PersonAction>(wait);
}
ActionPtr makeTray(bool up, bool wait)
{
    return std::make_shared<TrayAction>(up, wait);
}
ActionPtr makeSay(const QString& text, bool wait)
{
    return std::make_shared<SayAction>(text, wait);
}

} // namespace ts
