// The fetch-and-carry actions (issue 15): "bring" an object, "take" it to a place, "serve" it at a table
// (the paper's carrying of the meal), "clear" a table. Each calls the task planner when it starts, does
// the plan one robot command at a time, and after each (and while each runs) checks the rest of the plan
// against the house, planning again when it no longer holds (the paper's III-B10).
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/actions/kinds.h"
#include "core/behaviour/condition.h"
#include "core/behaviour/houseindex.h"
#include "core/behaviour/planbridge.h"
#include "core/house/houseobjects.h"
#include "core/robot/robot.h"
#include "core/store/sensorstore.h"
#include "core/util/words.h"

namespace ts {

namespace {

using words::Actions;

struct TaskSpec
{
    const char* kind;
    const char* task;
    bool object;      ///< takes "object"
    bool place;       ///< takes "place"
    bool destination; ///< takes "to"
};

const QList<TaskSpec>& tasks()
{
    static const QList<TaskSpec> t = {
        {"bring", "bring", true, false, false},
        {"take", "take", true, true, false},
        {"serve", "serve", true, true, false},
        {"clear", "clear", false, true, true},
    };
    return t;
}

/// One run of a planned action: its plan, made again whenever the house no longer fits it.
class PlanRun : public ActionSteps
{
public:
    static constexpr int kMaxReplans = 12;

    PlanRun(QString task, QList<int> args, QString what, planning::PlanWorld world, planning::Domain domain)
        : m_task(std::move(task)), m_args(std::move(args)), m_what(std::move(what)),
          m_world(std::move(world)), m_domain(std::move(domain))
    {
    }

    Next next(ActionContext& ctx, const QString& failure) override
    {
        const planning::PlanState now = planbridge::state(m_world, ctx.sensors);
        Next n;
        QString why;
        if (!failure.isEmpty())
            why = Actions::tr("the last step did not work (%1)").arg(failure);
        else if (m_started && !planning::Planner::holds(m_plan, m_world, now))
            why = Actions::tr("the house changed");
        if (!m_started || !why.isEmpty()) {
            if (m_started && ++m_replans > kMaxReplans)
                return failed(failure.isEmpty() ? Actions::tr("the house kept changing while I tried")
                                                : failure);
            const planning::PlanResult r = planning::Planner(m_domain, m_world).plan(m_task, m_args, now);
            if (!r.found)
                return failed(r.reason);
            const bool sameAgain = !failure.isEmpty() && !r.steps.isEmpty() && !m_last.task.isEmpty() &&
                                   r.steps.first().op == m_last.op && r.steps.first().arg == m_last.arg;
            if (sameAgain)
                return failed(failure); // trying the very step that just failed would fail again
            m_plan = r.steps;
            QStringList steps;
            for (const planning::PlanStep& s : m_plan)
                steps << planning::stepText(s, m_world);
            const QString list =
                steps.isEmpty() ? Actions::tr("nothing to do") : steps.join(QStringLiteral(", "));
            n.note = m_started ? Actions::tr("plan again to %1 (%2): %3").arg(m_what, why, list)
                               : Actions::tr("plan to %1: %2").arg(m_what, list);
            m_started = true;
        }
        if (m_plan.isEmpty()) {
            n.kind = Next::Kind::Done;
            return n;
        }
        m_last = m_plan.takeFirst();
        n.kind = Next::Kind::Command;
        n.command = ctx.robot.start(planbridge::command(m_last));
        n.text = planning::stepText(m_last, m_world);
        n.why = m_last.because.isEmpty() ? QString() : Actions::tr("because %1").arg(m_last.because);
        return n;
    }

    bool holds(ActionContext& ctx) override
    {
        QList<planning::PlanStep> rest = m_plan;
        rest.prepend(m_last);
        return planning::Planner::holds(rest, m_world, planbridge::state(m_world, ctx.sensors));
    }

private:
    Next failed(const QString& reason)
    {
        Next n;
        n.kind = Next::Kind::Failed;
        n.reason = reason;
        return n;
    }

    QString m_task;
    QList<int> m_args;
    QString m_what;
    planning::PlanWorld m_world;
    planning::Domain m_domain;
    QList<planning::PlanStep> m_plan;
    planning::PlanStep m_last;
    bool m_started = false;
    int m_replans = 0;
};

class PlanAction : public Action
{
public:
    PlanAction(const TaskSpec& spec, int object, int place, int destination)
        : Action(true), m_spec(spec), m_object(object), m_place(place), m_destination(destination)
    {
    }
    QString kind() const override { return QString::fromLatin1(m_spec.kind); }
    QString text(const HouseIndex& house) const override
    {
        const QString object = m_object ? objectName(house, m_object) : QString();
        const QString place = house.shownLocationName(m_place);
        const QString kind = this->kind();
        if (kind == QLatin1String("bring"))
            return Actions::tr("bring me the %1").arg(object);
        if (kind == QLatin1String("take"))
            return Actions::tr("take the %1 to the %2").arg(object, place);
        if (kind == QLatin1String("serve"))
            return Actions::tr("carry the %1 to the %2").arg(object, place);
        return Actions::tr("clear the %1 (things go to the %2)")
            .arg(place, house.shownLocationName(m_destination));
    }
    QJsonObject toJson(const HouseIndex* names) const override
    {
        QJsonObject o = baseJson();
        if (m_spec.object)
            o.insert(QStringLiteral("object"), names && names->object(m_object)
                                                   ? QJsonValue(names->object(m_object)->name)
                                                   : QJsonValue(m_object));
        if (m_spec.place)
            o.insert(QStringLiteral("place"),
                     names ? QJsonValue(names->locationName(m_place)) : QJsonValue(m_place));
        if (m_spec.destination)
            o.insert(QStringLiteral("to"),
                     names ? QJsonValue(names->locationName(m_destination)) : QJsonValue(m_destination));
        return o;
    }
    ActionStart begin(ActionContext& ctx) const override
    {
        planning::PlanWorld world = planbridge::world(ctx.house);
        auto domain = planbridge::domain(ctx.house, world);
        if (!domain)
            return ActionStart::failed(
                Actions::tr("the plans for fetching and carrying could not be read: %1").arg(domain.error()));
        if (m_object && !world.object(m_object))
            return ActionStart::failed(Actions::tr("this house has no such object"));
        return ActionStart::stepped(std::make_shared<PlanRun>(taskName(), args(), text(ctx.house),
                                                              std::move(world), std::move(*domain)));
    }
    PlannedTask task() const { return {kind(), m_object, m_place, m_destination}; }
    QList<int> args() const
    {
        QList<int> args;
        if (m_spec.object)
            args << m_object;
        if (m_spec.place)
            args << m_place;
        if (m_spec.destination)
            args << m_destination;
        return args;
    }
    QString taskName() const { return QString::fromLatin1(m_spec.task); }
    /// What the plan moves is the behaviour's own doing, not a reason to stop it (executor.h).
    QList<int> sensorsWritten() const override { return m_written; }
    void setWritten(QList<int> ids) { m_written = std::move(ids); }

private:
    static QString objectName(const HouseIndex& house, int id)
    {
        const HouseObject* o = house.object(id);
        return o ? shownName(o->labels, o->name) : QStringLiteral("object %1").arg(id);
    }

    TaskSpec m_spec;
    int m_object = 0;
    int m_place = 0;
    int m_destination = 0;
    QList<int> m_written;
};

Result<int> robotPlace(const HouseIndex& house, const QJsonValue& v, const QString& field)
{
    if (v.isUndefined())
        return fail(QStringLiteral("%1: is missing (a place the robot can go to)").arg(field));
    auto id = house.locationRef(v, field, {});
    if (!id)
        return fail(id.error());
    if (!house.location(*id)->robot)
        return fail(QStringLiteral("%1: the robot cannot go to the %2").arg(field, house.locationName(*id)));
    return *id;
}

} // namespace

ActionPtr makePlanned(const QString& kind, const HouseIndex& house, int object, int place, int destination)
{
    for (const TaskSpec& spec : tasks())
        if (kind == QLatin1String(spec.kind)) {
            auto a = std::make_shared<PlanAction>(spec, object, place, destination);
            QList<int> written{sensorid::kTrayFull};
            for (const HouseObject& o : house.objects())
                if (!spec.object || o.id == object)
                    written << o.id;
            a->setWritten(written);
            return a;
        }
    return nullptr;
}

std::optional<PlannedTask> plannedTask(const ActionPtr& a)
{
    if (const auto* p = dynamic_cast<const PlanAction*>(a.get()))
        return p->task();
    return std::nullopt;
}

std::optional<planning::PlanResult> planNow(const ActionPtr& a, const HouseIndex& house)
{
    const auto* p = dynamic_cast<const PlanAction*>(a.get());
    if (!p)
        return std::nullopt;
    const planning::PlanWorld world = planbridge::world(house);
    planning::PlanResult r;
    auto domain = planbridge::domain(house, world);
    if (!domain) {
        r.reason =
            Actions::tr("the plans for fetching and carrying could not be read: %1").arg(domain.error());
        return r;
    }
    if (p->task().object && !world.object(p->task().object)) {
        r.reason = Actions::tr("this house has no such object");
        return r;
    }
    return planning::Planner(*domain, world)
        .plan(p->taskName(), p->args(), planbridge::state(world, house.sensors()));
}

void registerPlanActions(ActionFactory& f)
{
    for (const TaskSpec& spec : tasks()) {
        const QString kind = QString::fromLatin1(spec.kind);
        f.registerKind(
            kind,
            [spec, kind](const QJsonObject& o, bool, const HouseIndex& house,
                         const QString& path) -> Result<ActionPtr> {
                int object = 0, place = 0, destination = 0;
                if (spec.object) {
                    const QJsonValue v = o.value(QStringLiteral("object"));
                    if (v.isUndefined())
                        return fail(
                            QStringLiteral("%1.object: is missing (the object's name, such as \"cup\")")
                                .arg(path));
                    auto id = house.objectRef(v, path + QStringLiteral(".object"));
                    if (!id)
                        return fail(id.error());
                    object = *id;
                }
                if (spec.place) {
                    auto id =
                        robotPlace(house, o.value(QStringLiteral("place")), path + QStringLiteral(".place"));
                    if (!id)
                        return fail(id.error());
                    place = *id;
                }
                if (spec.destination) {
                    auto id = robotPlace(house, o.value(QStringLiteral("to")), path + QStringLiteral(".to"));
                    if (!id)
                        return fail(id.error());
                    destination = *id;
                }
                return makePlanned(kind, house, object, place, destination);
            });
    }
}

} // namespace ts
