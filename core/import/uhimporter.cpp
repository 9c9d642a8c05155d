#include "core/import/uhimporter.h"

#include "core/behaviour/actionfactory.h"
#include "core/behaviour/behaviourstore.h"
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/houseindex.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"

namespace ts::uh {

namespace {

Result<Behaviour> build(const Planned& p, const HouseIndex& house)
{
    const QString path = quoted(p.name);
    auto conds =
        ConditionFactory::instance().createList(p.conditions, house, path + QStringLiteral(".conditions"));
    if (!conds)
        return fail(conds.error());
    auto acts = ActionFactory::instance().createList(p.actions, house, path + QStringLiteral(".actions"));
    if (!acts)
        return fail(acts.error());
    Behaviour b;
    b.name = p.name;
    b.isSkill = p.skill;
    b.priority = p.priority;
    b.interruptible = p.interruptible;
    b.enabled = p.enabled;
    b.description = p.description;
    b.preconditions = *conds;
    b.actions = *acts;
    return b;
}

QString reading(const Behaviour& b, const HouseIndex& house)
{
    QStringList steps;
    for (const ActionPtr& a : b.actions)
        steps << a->text(house) + (a->waits() ? QString() : QStringLiteral(" (without waiting)"));
    return QStringLiteral("if %1: %2").arg(b.conditionsText(house), steps.join(QStringLiteral(", ")));
}

// Builds every behaviour (its sensors exist by now) and saves it.
Result<ImportResult> buildAll(const Mapping& mapping, const HouseIndex& house, BehaviourStore* store)
{
    ImportResult r;
    for (const MappedSequence& m : mapping.sequences) {
        QString ours;
        for (const Planned& p : m.behaviours) {
            auto b = build(p, house);
            if (!b)
                return fail(b.error());
            if (ours.isEmpty() || !p.skill)
                if (!p.name.contains(QStringLiteral(": answered ")))
                    ours = reading(*b, house);
            if (store->idByName(p.name))
                return fail(QStringLiteral("there is already a behaviour called %1 (were the original "
                                           "behaviours imported before?)")
                                .arg(quoted(p.name)));
            auto id = store->insert(*b);
            if (!id)
                return fail(id.error());
            (p.skill ? r.skills : r.behaviours) += 1;
        }
        r.ours << ours;
    }
    return r;
}

} // namespace

Result<ImportResult> save(const Mapping& mapping, Database& db, SensorStore& sensors, const HouseIndex& house)
{
    Result<ImportResult> result = fail(QString());
    const Status saved = sensors.changeTogether([&]() -> Status {
        if (Status s = sensors.defineMany(mapping.sensors); !s)
            return s;
        BehaviourStore store(db, house);
        result = buildAll(mapping, house, &store);
        if (!result)
            return fail(result.error());
        result->sensors = int(mapping.sensors.size());
        return {};
    });
    if (!saved)
        return fail(saved.error());
    return result;
}

} // namespace ts::uh
