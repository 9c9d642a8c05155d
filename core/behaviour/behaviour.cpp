#include "core/behaviour/behaviour.h"

#include "core/store/sensorstore.h"

namespace ts {

QString Behaviour::conditionsText(const HouseIndex& house) const
{
    QStringList parts;
    for (const ConditionPtr& c : preconditions)
        parts << c->text(house);
    return parts.isEmpty() ? QStringLiteral("always") : parts.join(QStringLiteral(" and "));
}

QString Behaviour::holdingText(const HouseIndex& house, const SensorStore& sensors, Millis now) const
{
    const EvalContext ctx = EvalContext::at(sensors, now);
    QStringList parts;
    for (const ConditionPtr& c : preconditions)
        if (c->evaluate(ctx))
            parts << c->text(house);
    return parts.join(QStringLiteral("; "));
}

bool Behaviour::tellsCarer() const
{
    for (const ActionPtr& a : actions)
        if (a && a->kind() == QLatin1String("tell_carer"))
            return true;
    return false;
}

} // namespace ts
