// Where the person and the robot are, and the robot's tray: "person_in", "person_at", "robot_at", "tray".
// They are sensor values of the person's and the robot's sensors, phrased as a person says them.
#include "behaviour/conditionfactory.h"
#include "behaviour/conditions/kinds.h"
#include "behaviour/conditions/sensorvalue.h"
#include "behaviour/houseindex.h"
#include "store/sensor.h"
#include "util/words.h"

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
    QString kind() const override
    {
        return m_who == Who::PersonRoom    ? QStringLiteral("person_in")
               : m_who == Who::PersonPlace ? QStringLiteral("person_at")
                                           : QStringLiteral("robot_at");
    }
    QString subject(const HouseIndex&) const override
    {
        return m_who == Who::RobotPlace ? words::Conditions::tr("the robot") : words::Conditions::tr("the person");
    }
    QString complement(const HouseIndex& house) const override
    {
        const QString name = house.locationName(int(m_value));
        if (m_who == Who::PersonRoom)
            return words::Conditions::tr("in the %1").arg(name);
        // Places named "In the Kitchen" read as they are.
        if (name.startsWith(QStringLiteral("In "), Qt::CaseInsensitive))
            return name.left(1).toLower() + name.mid(1);
        return words::Conditions::tr("at the %1").arg(name);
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
    QString kind() const override { return QStringLiteral("tray"); }
    QString subject(const HouseIndex&) const override { return words::Conditions::tr("the robot's tray"); }
    QString complement(const HouseIndex&) const override
    {
        switch (m_state) {
        case State::Raised: return words::Conditions::tr("raised", "the tray");
        case State::Lowered: return words::Conditions::tr("lowered", "the tray");
        case State::Full: return words::Conditions::tr("full", "the tray");
        case State::Empty: break;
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
    f.registerKind(QStringLiteral("person_in"), whereParser(WhereCondition::Who::PersonRoom));
    f.registerKind(QStringLiteral("person_at"), whereParser(WhereCondition::Who::PersonPlace));
    f.registerKind(QStringLiteral("robot_at"), whereParser(WhereCondition::Who::RobotPlace));
    f.registerKind(QStringLiteral("tray"), parseTray);
}

} // namespace ts
