// Where the person and the robot are, and the robot's tray: "person_in", "person_at", "robot_at", "tray".
// They are sensor values of the person's and the robot's sensors, phrased as a person says them.
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/conditions/kinds.h"
#include "core/behaviour/conditions/sensorvalue.h"
#include "core/behaviour/houseindex.h"
#include "core/store/sensor.h"
#include "core/util/words.h"

namespace ts {

namespace {

class WhereCondition : public SensorValueCondition
{
public:
    enum class Who { PersonRoom, PersonPlace, RobotPlace };
    WhereCondition(Who who, int location)
        : SensorValueCondition(sensorFor(who), Op::Equal, location), m_who(who)
    {
    }
    static int sensorFor(Who who)
    {
        return who == Who::PersonRoom    ? sensorid::kPersonRoom
               : who == Who::PersonPlace ? sensorid::kPersonPlace
                                         : sensorid::kRobotPlace;
    }
    /// The kinds' names, by Who.
    static constexpr const char* kKinds[] = {"person_in", "person_at", "robot_at"};
    static QString kindOf(Who who) { return QLatin1String(kKinds[int(who)]); }
    QString kind() const override { return kindOf(m_who); }
    QString subject(const HouseIndex&) const override
    {
        return m_who == Who::RobotPlace ? words::Conditions::tr("the robot")
                                        : words::Conditions::tr("the person");
    }
    QString complement(const HouseIndex& house) const override
    {
        const int id = int(m_value);
        if (m_who == Who::PersonRoom)
            return words::Conditions::tr("in the %1").arg(house.shownLocationName(id));
        // A place named "In the Kitchen" (the middle of a room) reads as being in that room.
        if (house.locationName(id).startsWith(QStringLiteral("In "), Qt::CaseInsensitive) &&
            house.roomOf(id) && house.roomOf(id) != id)
            return words::Conditions::tr("in the %1").arg(house.shownLocationName(house.roomOf(id)));
        return words::Conditions::tr("at the %1").arg(house.shownLocationName(id));
    }

protected:
    void writeFields(QJsonObject& o, const HouseIndex* names) const override
    {
        const int id = int(m_value);
        o.insert(m_who == Who::PersonRoom ? QStringLiteral("room") : QStringLiteral("place"),
                 names ? QJsonValue(names->locationName(id)) : QJsonValue(id));
    }

private:
    Who m_who;
};

class TrayCondition : public SensorValueCondition
{
public:
    enum class State { Raised, Lowered, Full, Empty };
    explicit TrayCondition(State s)
        : SensorValueCondition(s == State::Raised || s == State::Lowered ? sensorid::kTrayRaised
                                                                         : sensorid::kTrayFull,
                               Op::Equal, s == State::Raised || s == State::Full ? 1 : 0),
          m_state(s)
    {
    }
    static QString stateName(State s)
    {
        switch (s) {
        case State::Raised:
            return QStringLiteral("raised");
        case State::Lowered:
            return QStringLiteral("lowered");
        case State::Full:
            return QStringLiteral("full");
        case State::Empty:
            return QStringLiteral("empty");
        }
        return {};
    }
    static constexpr char kKind[] = "tray";
    QString kind() const override { return QLatin1String(kKind); }
    QString subject(const HouseIndex&) const override { return words::Conditions::tr("the robot's tray"); }
    QString complement(const HouseIndex&) const override
    {
        switch (m_state) {
        case State::Raised:
            return words::Conditions::tr("raised", "the tray");
        case State::Lowered:
            return words::Conditions::tr("lowered", "the tray");
        case State::Full:
            return words::Conditions::tr("full", "the tray");
        case State::Empty:
            break;
        }
        return words::Conditions::tr("empty", "the tray");
    }

protected:
    void writeFields(QJsonObject& o, const HouseIndex*) const override
    {
        o.insert(QStringLiteral("state"), stateName(m_state));
    }

private:
    State m_state;
};

ConditionFactory::Parser whereParser(WhereCondition::Who who)
{
    return [who](const QJsonObject& o, const HouseIndex& house, const QString& path) -> Result<ConditionPtr> {
        const bool room = who == WhereCondition::Who::PersonRoom;
        const QString field = room ? QStringLiteral("room") : QStringLiteral("place");
        auto id = house.locationRef(o.value(field), path + QLatin1Char('.') + field,
                                    room ? QStringLiteral("room") : QString());
        if (!id)
            return fail(id.error());
        if (who == WhereCondition::Who::RobotPlace && !house.location(*id)->robot)
            return fail(
                QStringLiteral("%1.place: the robot cannot go to the %2").arg(path, house.locationName(*id)));
        return ConditionPtr(std::make_shared<WhereCondition>(who, *id));
    };
}

Result<ConditionPtr> parseTray(const QJsonObject& o, const HouseIndex&, const QString& path)
{
    const QString s = o.value(QStringLiteral("state")).toString();
    for (auto st : {TrayCondition::State::Raised, TrayCondition::State::Lowered, TrayCondition::State::Full,
                    TrayCondition::State::Empty})
        if (TrayCondition::stateName(st) == s)
            return ConditionPtr(std::make_shared<TrayCondition>(st));
    return fail(
        QStringLiteral("%1.state: the tray can be \"raised\", \"lowered\", \"full\" or \"empty\", not %2")
            .arg(path, quoted(s)));
}

} // namespace

void registerWhereKinds(ConditionFactory& f)
{
    for (auto who :
         {WhereCondition::Who::PersonRoom, WhereCondition::Who::PersonPlace, WhereCondition::Who::RobotPlace})
        f.registerKind(WhereCondition::kindOf(who), whereParser(who));
    f.add<TrayCondition>(parseTray);
}

QJsonObject conditionjson::tray(const QString& state)
{
    return {{QStringLiteral("kind"), QLatin1String(TrayCondition::kKind)}, {QStringLiteral("state"), state}};
}

std::optional<conditionjson::Where> conditionjson::where(const QJsonObject& json)
{
    const QString kind = json.value(QStringLiteral("kind")).toString();
    for (auto who :
         {WhereCondition::Who::PersonRoom, WhereCondition::Who::PersonPlace, WhereCondition::Who::RobotPlace})
        if (kind == WhereCondition::kindOf(who)) {
            const bool room = who == WhereCondition::Who::PersonRoom;
            return Where{Where::Who(int(who)),
                         json.value(room ? QStringLiteral("room") : QStringLiteral("place")).toInt()};
        }
    return std::nullopt;
}

QJsonObject conditionjson::personIn(int room)
{
    return {{QStringLiteral("kind"), WhereCondition::kindOf(WhereCondition::Who::PersonRoom)},
            {QStringLiteral("room"), room}};
}

QJsonObject conditionjson::personAt(int place)
{
    return {{QStringLiteral("kind"), WhereCondition::kindOf(WhereCondition::Who::PersonPlace)},
            {QStringLiteral("place"), place}};
}

QJsonObject conditionjson::robotAt(int place)
{
    return {{QStringLiteral("kind"), WhereCondition::kindOf(WhereCondition::Who::RobotPlace)},
            {QStringLiteral("place"), place}};
}

} // namespace ts
