#pragma once
// Planner: total-order forward decomposition of a task, as SHOP2 does (Nau et al. 2003): the tasks are
// expanded first to last against the state they will meet, the first method whose preconditions hold
// (with its variables bound by them) is tried first, and the planner backtracks over bindings and methods
// when a later step cannot be done. The result is the robot's actions in order, each with the sentence
// that says why it was chosen, or the reason a carer reads when there is no plan.
//
// Guarantees: deterministic (methods in file order, objects and places in the world's order); bounded
// (a domain that recurses without end stops after kMaxExpansions with a plain reason); the state given
// is not changed. apply() is the operators' meaning, shared by the planner and the check of a plan
// against a house that changed (holds()).

#include "core/planning/domain.h"

namespace ts::planning {

struct PlanStep
{
    Op op = Op::MoveTo;
    int arg = 0;     ///< the place (move_to) or the object; 0 for go_to_person
    QString task;    ///< the task whose method chose it ("fetch")
    QString method;  ///< that method's name
    QString because; ///< the method's reason, filled in ("the cup was on the Kitchen Worktop")
};

struct PlanResult
{
    bool found = false;
    QList<PlanStep> steps;
    QString reason;     ///< when not found: for a carer ("the cup is not anywhere I can reach")
    int expansions = 0; ///< tasks expanded, for the benchmark
};

class Planner
{
public:
    static constexpr int kMaxExpansions = 20000;
    static constexpr int kMaxDepth = 200;

    Planner(const Domain& domain, const PlanWorld& world) : m_domain(domain), m_world(world) {}

    /// Plans `task` with its arguments (object ids, place ids) from `state`.
    PlanResult plan(const QString& task, const QList<int>& args, const PlanState& state) const;

    /// Whether the step can be done in `state`, and if so its effect on it.
    static bool apply(const PlanStep& step, const PlanWorld& world, PlanState& state);
    /// Whether every step, in order, can still be done from `state`.
    static bool holds(const QList<PlanStep>& steps, const PlanWorld& world, PlanState state);

private:
    struct Search;
    bool seek(Search& s, int depth) const;

    const Domain& m_domain;
    const PlanWorld& m_world;
};

/// The step as a sentence for the history: "go to the Kitchen Worktop", "pick up the cup".
QString stepText(const PlanStep& step, const PlanWorld& world);

} // namespace ts::planning
