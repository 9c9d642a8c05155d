// "held": the sensor has had the value continuously for more than D (value = V AND changed_at + D <= now).
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/conditions/kinds.h"
#include "core/behaviour/conditions/timedconditions.h"
#include "core/behaviour/houseindex.h"
#include "core/store/sensorstore.h"
#include "core/util/words.h"

namespace ts {

Result<ConditionPtr> SensorValueCondition::heldFor(Millis d) const
{
    auto self = std::static_pointer_cast<const SensorValueCondition>(shared_from_this());
    return ConditionPtr(std::make_shared<HeldCondition>(self, d));
}

QString HeldCondition::text(const HouseIndex& house) const
{
    return words::Conditions::tr("%1 has been %2 for more than %3")
        .arg(m_inner->subject(house), m_inner->complement(house), housetime::formatDuration(m_for));
}

CompiledSql HeldCondition::sql() const
{
    CompiledSql w = m_inner->where();
    w.statement = QStringLiteral("SELECT 1 FROM sensors WHERE %1 AND changed_at + ? <= ?").arg(w.statement);
    w.params << SqlParam::of(m_for) << SqlParam::now();
    return w;
}

bool HeldCondition::evaluate(const EvalContext& ctx) const
{
    const SensorState* s = ctx.sensors.find(m_inner->sensor());
    return s && m_inner->test(s->value) && s->changedAt + m_for <= ctx.now;
}

Millis HeldCondition::nextChange(const EvalContext& ctx) const
{
    // Not V: only a change makes it V. V for D already: stays so until a change.
    const SensorState* s = ctx.sensors.find(m_inner->sensor());
    if (!s || !m_inner->test(s->value))
        return kNever;
    const Millis due = s->changedAt + m_for;
    return due > ctx.now ? due : kNever;
}

QJsonObject HeldCondition::toJson(const HouseIndex* names) const
{
    return {{QStringLiteral("kind"), kind()},
            {QStringLiteral("for"), durationJson(m_for)},
            {QStringLiteral("condition"), m_inner->toJson(names)}};
}

Result<std::shared_ptr<const SensorValueCondition>>
parseTimedInner(const QJsonObject& o, const HouseIndex& house, const QString& path)
{
    QJsonObject inner;
    QString innerPath = path;
    if (o.contains(QStringLiteral("condition"))) {
        inner = o.value(QStringLiteral("condition")).toObject();
        innerPath = path + QStringLiteral(".condition");
    } else {
        inner = o;
        inner.insert(QStringLiteral("kind"), QLatin1String(SensorValueCondition::kKind));
    }
    auto c = ConditionFactory::instance().create(inner, house, innerPath);
    if (!c)
        return fail(c.error());
    auto value = std::dynamic_pointer_cast<const SensorValueCondition>(*c);
    if (!value)
        return fail(
            QStringLiteral("%1: only a sensor's value, a place or the tray can be timed").arg(innerPath));
    return value;
}

void registerHeldKind(ConditionFactory& f)
{
    f.add<HeldCondition>(
        [](const QJsonObject& o, const HouseIndex& house, const QString& path) -> Result<ConditionPtr> {
            auto d = parseDuration(o.value(QStringLiteral("for")), path + QStringLiteral(".for"));
            if (!d)
                return fail(d.error());
            auto inner = parseTimedInner(o, house, path);
            if (!inner)
                return fail(inner.error());
            return ConditionPtr(std::make_shared<HeldCondition>(*inner, *d));
        });
}

QJsonObject conditionjson::held(Millis d, const QJsonObject& inner)
{
    return {{QStringLiteral("kind"), QLatin1String(HeldCondition::kKind)},
            {QStringLiteral("for"), durationJson(d)},
            {QStringLiteral("condition"), inner}};
}

} // namespace ts
