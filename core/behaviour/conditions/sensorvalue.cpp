// The "sensor", "semantic" and "activity" kinds: a sensor's current value.
#include "core/behaviour/conditions/sensorvalue.h"

#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/conditions/kinds.h"
#include "core/behaviour/houseindex.h"
#include "core/store/sensorstore.h"
#include "core/util/words.h"

namespace ts {

QString SensorValueCondition::opName(Op op)
{
    switch (op) {
    case Op::Equal:
        return QStringLiteral("=");
    case Op::NotEqual:
        return QStringLiteral("!=");
    case Op::Above:
        return QStringLiteral(">");
    case Op::Below:
        return QStringLiteral("<");
    }
    return QStringLiteral("=");
}

std::optional<SensorValueCondition::Op> SensorValueCondition::opFromName(const QString& name)
{
    for (Op op : {Op::Equal, Op::NotEqual, Op::Above, Op::Below})
        if (opName(op) == name)
            return op;
    return std::nullopt;
}

bool SensorValueCondition::test(double v) const
{
    switch (m_op) {
    case Op::Equal:
        return v == m_value;
    case Op::NotEqual:
        return v != m_value;
    case Op::Above:
        return v > m_value;
    case Op::Below:
        return v < m_value;
    }
    return false;
}

CompiledSql SensorValueCondition::where() const
{
    return {QStringLiteral("id = ? AND value %1 ?").arg(opName(m_op)),
            {SqlParam::of(m_sensor), SqlParam::of(m_value)}};
}

QString SensorValueCondition::subject(const HouseIndex& house) const
{
    return words::Conditions::tr("the %1").arg(house.shownSensorName(m_sensor));
}

QString SensorValueCondition::complement(const HouseIndex& house) const
{
    const QString word = house.valueWord(m_sensor, m_value);
    switch (m_op) {
    case Op::Equal:
        return word;
    case Op::NotEqual:
        return words::Conditions::tr("not %1").arg(word);
    case Op::Above:
        return words::Conditions::tr("above %1").arg(word);
    case Op::Below:
        return words::Conditions::tr("below %1").arg(word);
    }
    return word;
}

QString SensorValueCondition::text(const HouseIndex& house) const
{
    return words::Conditions::tr("%1 is %2").arg(subject(house), complement(house));
}

CompiledSql SensorValueCondition::sql() const
{
    CompiledSql w = where();
    w.statement = QStringLiteral("SELECT 1 FROM sensors WHERE ") + w.statement;
    return w;
}

bool SensorValueCondition::evaluate(const EvalContext& ctx) const
{
    const SensorState* s = ctx.sensors.find(m_sensor);
    return s && test(s->value);
}

void SensorValueCondition::writeFields(QJsonObject& o, const HouseIndex* names) const
{
    o.insert(QStringLiteral("sensor"),
             names ? QJsonValue(names->sensorName(m_sensor)) : QJsonValue(m_sensor));
    o.insert(QStringLiteral("op"), opName(m_op));
    o.insert(QStringLiteral("value"), m_value);
}

QJsonObject SensorValueCondition::toJson(const HouseIndex* names) const
{
    QJsonObject o{{QStringLiteral("kind"), kind()}};
    writeFields(o, names);
    return o;
}

namespace {

// A semantic sensor's value: "“Reminded about the oven” is Yes".
class SemanticCondition : public SensorValueCondition
{
public:
    using SensorValueCondition::SensorValueCondition;
    static constexpr char kKind[] = "semantic";
    QString kind() const override { return QLatin1String(kKind); }
    QString subject(const HouseIndex& house) const override
    {
        return quoted(house.shownSensorName(m_sensor));
    }
};

// A learnt activity (Show Me sets its sensor to 1 while it is recognised): "the person is “Watching TV”".
class ActivityCondition : public SensorValueCondition
{
public:
    ActivityCondition(int sensor, bool recognised)
        : SensorValueCondition(sensor, recognised ? Op::Equal : Op::NotEqual, 1)
    {
    }
    static constexpr char kKind[] = "activity";
    QString kind() const override { return QLatin1String(kKind); }
    QString subject(const HouseIndex&) const override { return words::Conditions::tr("the person"); }
    QString complement(const HouseIndex& house) const override
    {
        return (m_op == Op::Equal ? QString() : words::Conditions::tr("not ")) +
               quoted(house.shownSensorName(m_sensor));
    }

protected:
    void writeFields(QJsonObject& o, const HouseIndex* names) const override
    {
        o.insert(QStringLiteral("activity"),
                 names ? QJsonValue(names->sensorName(m_sensor)) : QJsonValue(m_sensor));
        o.insert(QStringLiteral("value"), m_op == Op::Equal);
    }
};

Result<ConditionPtr> parseSensor(const QJsonObject& o, const HouseIndex& house, const QString& path,
                                 bool semantic)
{
    auto id = house.sensorRef(o.value(QStringLiteral("sensor")), path + QStringLiteral(".sensor"));
    if (!id)
        return fail(id.error());
    if (semantic && house.sensor(*id)->kind != SensorKind::Semantic)
        return fail(QStringLiteral("%1.sensor: %2 is not a semantic sensor")
                        .arg(path, quoted(house.sensorName(*id))));
    const QString opText = o.value(QStringLiteral("op")).toString(QStringLiteral("="));
    const auto op = SensorValueCondition::opFromName(opText);
    if (!op)
        return fail(
            QStringLiteral("%1.op: %2 is not a comparison (use =, !=, > or <)").arg(path, quoted(opText)));
    const QJsonValue raw =
        o.contains(QStringLiteral("value")) ? o.value(QStringLiteral("value")) : QJsonValue(1);
    auto v = house.valueRef(*id, raw, path + QStringLiteral(".value"));
    if (!v)
        return fail(v.error());
    if (semantic)
        return ConditionPtr(std::make_shared<SemanticCondition>(*id, *op, *v));
    return ConditionPtr(std::make_shared<SensorValueCondition>(*id, *op, *v));
}

Result<ConditionPtr> parseActivity(const QJsonObject& o, const HouseIndex& house, const QString& path)
{
    auto id = house.sensorRef(o.value(QStringLiteral("activity")), path + QStringLiteral(".activity"));
    if (!id)
        return fail(id.error());
    if (house.sensor(*id)->kind != SensorKind::Activity)
        return fail(QStringLiteral("%1.activity: %2 is not a learnt activity")
                        .arg(path, quoted(house.sensorName(*id))));
    return ConditionPtr(
        std::make_shared<ActivityCondition>(*id, o.value(QStringLiteral("value")).toBool(true)));
}

} // namespace

void registerSensorValueKinds(ConditionFactory& f)
{
    f.add<SensorValueCondition>([](const QJsonObject& o, const HouseIndex& h, const QString& p) {
        return parseSensor(o, h, p, false);
    });
    f.add<SemanticCondition>([](const QJsonObject& o, const HouseIndex& h, const QString& p) {
        return parseSensor(o, h, p, true);
    });
    f.add<ActivityCondition>(parseActivity);
}

QJsonObject conditionjson::sensor(int sensor, double value)
{
    return {{QStringLiteral("kind"), QLatin1String(SensorValueCondition::kKind)},
            {QStringLiteral("sensor"), sensor},
            {QStringLiteral("op"), QStringLiteral("=")},
            {QStringLiteral("value"), value}};
}

QJsonObject conditionjson::activity(int sensor, bool happening)
{
    return {{QStringLiteral("kind"), QLatin1String(ActivityCondition::kKind)},
            {QStringLiteral("activity"), sensor},
            {QStringLiteral("value"), happening}};
}

QJsonObject conditionjson::semantic(int sensor, double value)
{
    return {{QStringLiteral("kind"), QLatin1String(SemanticCondition::kKind)},
            {QStringLiteral("sensor"), sensor},
            {QStringLiteral("value"), value}};
}

QJsonObject conditionjson::semanticNot(int sensor, double value)
{
    QJsonObject o = semantic(sensor, value);
    o.insert(QStringLiteral("op"), QStringLiteral("!="));
    return o;
}

bool conditionjson::isActivity(const QJsonObject& json)
{
    return json.value(QStringLiteral("kind")).toString() == QLatin1String(ActivityCondition::kKind);
}

bool conditionjson::isSensor(const QJsonObject& json)
{
    return json.value(QStringLiteral("kind")).toString() == QLatin1String(SensorValueCondition::kKind);
}

} // namespace ts
