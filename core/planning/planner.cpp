#include "core/planning/planner.h"

#include "core/util/words.h"

#include <QVarLengthArray>
#include <climits>
#include <functional>
#include <vector>

namespace ts::planning {

namespace {

constexpr int kUnbound = INT_MIN;
using Binding = QVarLengthArray<int, 8>;

/// A task waiting on the agenda, with the method (and its binding) that put it there: its "why".
struct Ground
{
    const SubTask* sub = nullptr; ///< nullptr: the top-level task
    int task = -1;
    QVarLengthArray<int, 3> args;
    int reason = -1; ///< index in Search::reasons
};

struct Reason
{
    const TaskDef* task = nullptr;
    const Method* method = nullptr;
    QList<int> values;
};

int value(const Term& t, const Binding& b)
{
    return t.variable ? b[t.value] : t.value;
}

} // namespace

struct Planner::Search
{
    PlanState state;
    std::vector<Ground> agenda; ///< back() is the next task
    std::vector<PlanStep> steps;
    std::vector<Reason> reasons;
    int expansions = 0;
    bool exhausted = false;
    int failDepth = -1;
    QString failReason;
};

namespace {

class Matcher
{
public:
    Matcher(const PlanWorld& w, const PlanState& s) : m_w(w), m_s(s) {}

    /// Calls k for each binding that makes pre[i..] hold; stops (returning true) when k returns true.
    bool satisfy(const QList<Literal>& pre, int i, Binding& b, const std::function<bool(Binding&)>& k) const
    {
        if (i == pre.size())
            return k(b);
        const Literal& l = pre[i];
        const auto next = [&](Binding& nb) { return satisfy(pre, i + 1, nb, k); };
        return one(l, b, next);
    }

private:
    // Tries value v for term t: binds it if unbound, compares otherwise.
    template <typename F> static bool with(const Term& t, int v, Binding& b, F&& k)
    {
        if (!t.variable)
            return t.value == v ? k(b) : false;
        if (b[t.value] != kUnbound)
            return b[t.value] == v ? k(b) : false;
        b[t.value] = v;
        const bool stop = k(b);
        b[t.value] = kUnbound;
        return stop;
    }

    bool one(const Literal& l, Binding& b, const std::function<bool(Binding&)>& k) const
    {
        const auto& a = l.args;
        switch (l.pred) {
        case Pred::At:
            for (const PlanObject& o : m_w.objects) {
                const int where = m_s.placeOf(o.id);
                if (where <= 0)
                    continue;
                if (with(a[0], o.id, b, [&](Binding& nb) { return with(a[1], where, nb, k); }))
                    return true;
            }
            return false;
        case Pred::RobotAt:
            return m_s.robotPlace > 0 && with(a[0], m_s.robotPlace, b, k);
        case Pred::OnTray:
        case Pred::WithPerson:
        case Pred::Graspable:
        case Pred::Object: {
            for (const PlanObject& o : m_w.objects) {
                const int where = m_s.placeOf(o.id);
                const bool yes = l.pred == Pred::OnTray       ? where == kOnTray
                                 : l.pred == Pred::WithPerson ? where == kWithPerson
                                 : l.pred == Pred::Graspable  ? o.graspable
                                                              : true;
                if (yes && with(a[0], o.id, b, k))
                    return true;
            }
            return false;
        }
        case Pred::TrayFree:
            return m_s.onTray() < m_w.trayCapacity && k(b);
        case Pred::Reachable:
            for (const PlanPlace& p : m_w.places)
                if (p.robot && with(a[0], p.id, b, k))
                    return true;
            return false;
        case Pred::InRoom:
            for (const PlanPlace& p : m_w.places)
                if (with(a[0], p.id, b, [&](Binding& nb) { return with(a[1], p.roomId, nb, k); }))
                    return true;
            return false;
        case Pred::SameRoom:
            for (const PlanPlace& p : m_w.places)
                if (with(a[0], p.id, b, [&](Binding& nb) {
                        for (const PlanPlace& q : m_w.places)
                            if (q.roomId == p.roomId && with(a[1], q.id, nb, k))
                                return true;
                        return false;
                    }))
                    return true;
            return false;
        case Pred::PersonAt:
            return m_s.personPlace > 0 && with(a[0], m_s.personPlace, b, k);
        case Pred::PersonIn:
            return m_s.personRoom > 0 && with(a[0], m_s.personRoom, b, k);
        case Pred::NearPerson:
            return (m_s.robotPlace == kNearPerson ||
                    (m_s.personPlace > 0 && m_s.robotPlace == m_s.personPlace)) &&
                   k(b);
        case Pred::Sensor:
            return m_s.sensors.value(a[0].value, 0) == l.number && k(b);
        case Pred::Eq:
            return with(a[1], value(a[0], b), b, k);
        case Pred::Not: {
            Binding inner = b;
            const bool some = satisfy(l.inner, 0, inner, [](Binding&) { return true; });
            return !some && k(b);
        }
        }
        return false;
    }

    const PlanWorld& m_w;
    const PlanState& m_s;
};

} // namespace

bool Planner::apply(const PlanStep& step, const PlanWorld& world, PlanState& s)
{
    switch (step.op) {
    case Op::MoveTo: {
        const PlanPlace* p = world.place(step.arg);
        if (!p || !p->robot)
            return false;
        s.robotPlace = step.arg;
        return true;
    }
    case Op::GoToPerson:
        s.robotPlace = s.personPlace > 0 && world.place(s.personPlace) && world.place(s.personPlace)->robot
                           ? s.personPlace
                           : kNearPerson;
        return true;
    case Op::Grasp: {
        const PlanObject* o = world.object(step.arg);
        if (!o || !o->graspable || s.robotPlace <= 0 || s.placeOf(o->id) != s.robotPlace ||
            s.onTray() >= world.trayCapacity)
            return false;
        s.where[o->id] = kOnTray;
        return true;
    }
    case Op::Put:
        if (s.placeOf(step.arg) != kOnTray || s.robotPlace <= 0)
            return false;
        s.where[step.arg] = s.robotPlace;
        return true;
    case Op::Offer:
        if (s.placeOf(step.arg) != kOnTray)
            return false;
        s.where[step.arg] = kWithPerson;
        return true;
    case Op::Receive: {
        // The person puts it on the tray: they hold it, or it lies in the room the robot is in.
        const int where = s.placeOf(step.arg);
        const int room = s.robotPlace > 0 ? world.roomOf(s.robotPlace) : s.personRoom;
        const bool near = where == kWithPerson || (where > 0 && room != 0 && world.roomOf(where) == room);
        if (!world.object(step.arg) || !near || s.onTray() >= world.trayCapacity)
            return false;
        s.where[step.arg] = kOnTray;
        return true;
    }
    }
    return false;
}

bool Planner::holds(const QList<PlanStep>& steps, const PlanWorld& world, PlanState state)
{
    for (const PlanStep& st : steps)
        if (!apply(st, world, state))
            return false;
    return true;
}

PlanResult Planner::plan(const QString& task, const QList<int>& args, const PlanState& state) const
{
    PlanResult r;
    const int t = m_domain.task(task);
    if (t < 0 || m_domain.tasks[t].params.size() != args.size()) {
        r.reason = words::Actions::tr("I do not know how to %1").arg(task);
        return r;
    }
    Search s;
    s.state = state;
    Ground top;
    top.task = t;
    for (int a : args)
        top.args.append(a);
    s.agenda.push_back(top);
    r.found = seek(s, 0);
    r.expansions = s.expansions;
    if (!r.found) {
        if (s.exhausted)
            r.reason =
                words::Actions::tr("I could not work out how to %1: the plan would be too long").arg(task);
        else if (!s.failReason.isEmpty())
            r.reason = s.failReason;
        else
            r.reason = words::Actions::tr("there is no way I can %1 now").arg(task);
        return r;
    }
    for (const PlanStep& st : s.steps)
        r.steps.append(st);
    return r;
}

bool Planner::seek(Search& s, int depth) const
{
    if (s.agenda.empty())
        return true;
    if (++s.expansions > kMaxExpansions || depth > kMaxDepth) {
        s.exhausted = true;
        return false;
    }
    const Ground g = s.agenda.back();
    s.agenda.pop_back();
    if (g.sub && g.sub->primitive) {
        PlanStep step;
        step.op = g.sub->op;
        step.arg = g.args.isEmpty() ? 0 : g.args[0];
        const PlanState saved = s.state;
        if (apply(step, m_world, s.state)) {
            if (g.reason >= 0) {
                const Reason& why = s.reasons[g.reason];
                step.task = why.task->name;
                step.method = why.method->name;
                step.because = fillIn(why.method->because, why.method->variables, why.values, m_world);
            }
            s.steps.push_back(step);
            if (seek(s, depth + 1))
                return true;
            s.steps.pop_back();
        }
        s.state = saved;
        s.agenda.push_back(g);
        return false;
    }
    const TaskDef& task = m_domain.tasks[g.task];
    const Matcher match(m_world, s.state);
    for (const Method& m : task.methods) {
        Binding b(m.variables.size(), kUnbound);
        for (int i = 0; i < g.args.size(); ++i)
            b[i] = g.args[i];
        const bool done = match.satisfy(m.pre, 0, b, [&](Binding& bound) {
            if (s.exhausted)
                return true;
            Reason why{&task, &m, {}};
            for (int v : bound)
                why.values.append(v);
            const int reason = static_cast<int>(s.reasons.size());
            s.reasons.push_back(why);
            const std::size_t before = s.agenda.size();
            for (auto it = m.subtasks.crbegin(); it != m.subtasks.crend(); ++it) {
                Ground sub;
                sub.sub = &*it;
                sub.task = it->task;
                for (const Term& t : it->args)
                    sub.args.append(value(t, bound));
                sub.reason = reason;
                s.agenda.push_back(sub);
            }
            // The state the matcher reads may change below; it is restored before the next binding.
            if (seek(s, depth + 1))
                return true;
            s.agenda.resize(before);
            s.reasons.pop_back();
            return false;
        });
        if (done)
            return !s.exhausted;
    }
    if (!task.noPlan.isEmpty() && depth > s.failDepth) {
        QList<int> values;
        for (int a : g.args)
            values.append(a);
        s.failDepth = depth;
        s.failReason = fillIn(task.noPlan, task.params, values, m_world);
    }
    s.agenda.push_back(g);
    return false;
}

QString stepText(const PlanStep& step, const PlanWorld& world)
{
    const QString name = world.nameOf(step.arg);
    switch (step.op) {
    case Op::MoveTo:
        // "In the Kitchen", the middle of a room: "go into the Kitchen", in the room's shown name.
        if (const PlanPlace* p = world.place(step.arg);
            p && p->name.startsWith(QStringLiteral("In the "), Qt::CaseInsensitive) && p->roomId &&
            p->roomId != p->id)
            return words::Actions::tr("go into the %1").arg(world.nameOf(p->roomId));
        return words::Actions::tr("go to the %1").arg(name);
    case Op::GoToPerson:
        return words::Actions::tr("go to where I am");
    case Op::Grasp:
        return words::Actions::tr("pick up the %1 onto the tray").arg(name);
    case Op::Put:
        return words::Actions::tr("put the %1 down here").arg(name);
    case Op::Offer:
        return words::Actions::tr("offer the %1 on the tray").arg(name);
    case Op::Receive:
        return words::Actions::tr("ask for the %1 to be put on the tray").arg(name);
    }
    return {};
}

} // namespace ts::planning
