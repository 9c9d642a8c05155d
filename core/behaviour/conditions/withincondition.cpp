// "within": the sensor had the value at some moment within the last D. For an active value the row's
// last active value and time answer it (a doorbell that rang for a second still counts); for any
// other value the sensor log does (value when the window opened, or a change to it inside). Nothing
// stamped after now counts: a house started at an earlier time than it was left ignores those events.
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/conditions/kinds.h"
#include "core/behaviour/conditions/timedconditions.h"
#include "core/behaviour/houseindex.h"
#include "core/store/sensorstore.h"
#include "core/util/words.h"

namespace ts {

QString WithinCondition::text(const HouseIndex& house) const
{
    return words::Conditions::tr("%1 was %2 within the last %3")
        .arg(m_inner->subject(house), m_inner->complement(house), housetime::formatDuration(m_within));
}

CompiledSql WithinCondition::sql() const
{
    const int id = m_inner->sensor();
    const double v = m_inner->value();
    if (v != 0)
        return {
            QStringLiteral("SELECT 1 FROM sensors WHERE id = ? AND ((value = ? AND changed_at <= ?) OR"
                           " (last_active_value = ? AND last_active_at + ? >= ? AND last_active_at <= ?))"),
            {SqlParam::of(id), SqlParam::of(v), SqlParam::now(), SqlParam::of(v), SqlParam::of(m_within),
             SqlParam::now(), SqlParam::now()}};
    return {
        QStringLiteral(
            "SELECT 1 FROM sensors WHERE id = ? AND ((value = ? AND changed_at <= ?)"
            " OR EXISTS (SELECT 1 FROM sensor_log WHERE sensor_id = ? AND at > ? - ? AND at <= ? AND value = "
            "?)"
            " OR (SELECT value FROM sensor_log WHERE sensor_id = ? AND at <= ? - ? ORDER BY at DESC, id DESC"
            " LIMIT 1) = ?)"),
        {SqlParam::of(id), SqlParam::of(v), SqlParam::now(), SqlParam::of(id), SqlParam::now(),
         SqlParam::of(m_within), SqlParam::now(), SqlParam::of(v), SqlParam::of(id), SqlParam::now(),
         SqlParam::of(m_within), SqlParam::of(v)}};
}

bool WithinCondition::evaluate(const EvalContext& ctx) const
{
    const SensorState* s = ctx.sensors.find(m_inner->sensor());
    if (!s)
        return false;
    const double v = m_inner->value();
    if (s->value == v && s->changedAt <= ctx.now)
        return true;
    if (v != 0)
        return s->lastActiveValue && *s->lastActiveValue == v && s->lastActiveAt &&
               *s->lastActiveAt + m_within >= ctx.now && *s->lastActiveAt <= ctx.now;
    return ctx.sensors.hadValueWithin(s->id, v, m_within);
}

Millis WithinCondition::nextChange(const EvalContext& ctx) const
{
    const SensorState* s = ctx.sensors.find(m_inner->sensor());
    const double v = m_inner->value();
    // Stamped after now (a house started earlier than it was left): it counts once now reaches it.
    if (s && (s->changedAt > ctx.now || (s->lastActiveAt && *s->lastActiveAt > ctx.now)))
        return ctx.now + 1;
    // V now: true until a change. False: the window only loses the past, so it stays false.
    if (!s || s->value == v || !evaluate(ctx))
        return kNever;
    if (v != 0)
        return *s->lastActiveAt + m_within + 1; // true up to and including last active + D
    // From the log: V ended when the current value came. Known exactly when V was the value before it;
    // otherwise V ended earlier than that and the condition cannot tell when.
    if (s->previousValue == v && s->changedAt + m_within > ctx.now)
        return s->changedAt + m_within;
    return ctx.now + 1;
}

QJsonObject WithinCondition::toJson(const HouseIndex* names) const
{
    return {{QStringLiteral("kind"), kind()},
            {QStringLiteral("within"), durationJson(m_within)},
            {QStringLiteral("condition"), m_inner->toJson(names)}};
}

void registerWithinKind(ConditionFactory& f)
{
    f.add<WithinCondition>(
        [](const QJsonObject& o, const HouseIndex& house, const QString& path) -> Result<ConditionPtr> {
            auto d = parseDuration(o.value(QStringLiteral("within")), path + QStringLiteral(".within"));
            if (!d)
                return fail(d.error());
            auto inner = parseTimedInner(o, house, path);
            if (!inner)
                return fail(inner.error());
            if ((*inner)->op() != SensorValueCondition::Op::Equal)
                return fail(QStringLiteral("%1.op: “within” needs a value to equal").arg(path));
            return ConditionPtr(std::make_shared<WithinCondition>(*inner, *d));
        });
}

QJsonObject conditionjson::within(Millis d, const QJsonObject& inner)
{
    return {{QStringLiteral("kind"), QLatin1String(WithinCondition::kKind)},
            {QStringLiteral("within"), durationJson(d)},
            {QStringLiteral("condition"), inner}};
}

bool conditionjson::isWithin(const QJsonObject& json)
{
    return json.value(QStringLiteral("kind")).toString() == QLatin1String(WithinCondition::kKind);
}

QJsonObject conditionjson::inner(const QJsonObject& timed)
{
    return timed.value(QStringLiteral("condition")).toObject();
}

} // namespace ts
