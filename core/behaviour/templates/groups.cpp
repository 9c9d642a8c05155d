// The two shapes every event template generates: once per occasion (armed / re-armed), and a first
// reminder with repeats (a counter of reminders). Both fire once per occasion and never loop: the
// main behaviour's last step changes a sensor its own preconditions read.
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/houseindex.h"
#include "core/behaviour/templates/templatekind.h"
#include "core/store/sensorstore.h"
#include "core/util/words.h"

namespace ts::tmpl {

namespace {

/// The "armed" sensor of a once-per-occasion group: disarmed from the start when `fire` holds
/// already, so a behaviour taught while its event is on waits for the next occasion (decision 7).
Result<int> armedSensor(const TemplateSpec& spec, const QList<ConditionPtr>& fire, GroupBuilder& g)
{
    const EvalContext now = EvalContext::at(g.house().sensors(), g.now());
    bool holdsNow = true;
    for (const ConditionPtr& c : fire)
        holdsNow = holdsNow && c->evaluate(now);
    return g.semantic(spec.name + QStringLiteral(": armed"), holdsNow ? 0 : 1, false);
}

} // namespace

Result<QList<Behaviour>> armedGroup(const TemplateSpec& spec, const QList<ConditionPtr>& fire,
                                    const ConditionPtr& rearm, GroupBuilder& g)
{
    const HouseIndex& house = g.house();
    auto armed = armedSensor(spec, fire, g);
    if (!armed)
        return fail(armed.error());

    Behaviour main = behaviour(spec, spec.name, spec.priority);
    main.preconditions << fire << semanticIs(*armed, 1, house);
    main.actions << spec.actions << makeSet(*armed, 0);

    Behaviour reset = behaviour(spec, spec.name + QStringLiteral("-reset"), priority::kReset);
    reset.description = words::Behaviours::tr("Re-arms %1 once it is over.").arg(quoted(spec.name));
    reset.preconditions << rearm << semanticIs(*armed, 0, house);
    reset.actions << makeSet(*armed, 1);
    return QList<Behaviour>{reset, main};
}

Result<QList<Behaviour>> latchedGroup(const TemplateSpec& spec, const QList<ConditionPtr>& fire,
                                      const ConditionPtr& rearm, GroupBuilder& g)
{
    const HouseIndex& house = g.house();
    auto armed = armedSensor(spec, fire, g);
    if (!armed)
        return fail(armed.error());
    auto happened = g.semantic(spec.name + QStringLiteral(": happened"), 0, false);
    if (!happened)
        return fail(happened.error());

    Behaviour notice = behaviour(spec, spec.name + QStringLiteral("-noticed"), priority::kReset);
    notice.description =
        words::Behaviours::tr("Notices each time it happens, for %1.").arg(quoted(spec.name));
    notice.preconditions << fire << semanticIs(*armed, 1, house);
    notice.actions << makeSet(*armed, 0) << makeSet(*happened, 1);

    Behaviour main = behaviour(spec, spec.name, spec.priority);
    main.preconditions << semanticIs(*happened, 1, house);
    main.actions << spec.actions << makeSet(*happened, 0);

    Behaviour reset = behaviour(spec, spec.name + QStringLiteral("-reset"), priority::kReset);
    reset.description = words::Behaviours::tr("Re-arms %1 once it is over.").arg(quoted(spec.name));
    reset.preconditions << rearm << semanticIs(*armed, 0, house);
    reset.actions << makeSet(*armed, 1);
    return QList<Behaviour>{reset, notice, main};
}

Result<QList<Behaviour>> repeatGroup(const TemplateSpec& spec, const QList<ConditionPtr>& first,
                                     const QList<ConditionPtr>& again, Millis every,
                                     const QList<ConditionPtr>& reset, GroupBuilder& g)
{
    const HouseIndex& house = g.house();
    auto count = g.semantic(spec.name + QStringLiteral(": times reminded"), 0, true);
    if (!count)
        return fail(count.error());

    Behaviour main = behaviour(spec, spec.name, spec.priority);
    main.preconditions << first << semanticIs(*count, 0, house);
    main.actions << spec.actions << makeCount(*count);
    QList<Behaviour> out;

    Behaviour r = behaviour(spec, spec.name + QStringLiteral("-reset"), priority::kReset);
    r.description = words::Behaviours::tr("Re-arms %1 once it is over.").arg(quoted(spec.name));
    r.preconditions << reset << make(conditionjson::semanticNot(*count, 0), house);
    r.actions << makeSet(*count, 0);
    out << r << main;

    if (every > 0) {
        Behaviour rep = behaviour(spec, spec.name + QStringLiteral("-again"), spec.priority);
        rep.description = words::Behaviours::tr("Repeats %1 every %2.")
                              .arg(quoted(spec.name), housetime::formatDuration(every));
        rep.preconditions << again << unchangedFor(*count, every, house);
        rep.actions << spec.actions << makeCount(*count);
        out << rep;
    }
    return out;
}

} // namespace ts::tmpl
