#include "core/behaviour/executor.h"

#include "core/robot/robot.h"
#include "core/store/sensorstore.h"
#include "core/util/words.h"

#include <algorithm>

namespace ts {

namespace {
constexpr int kMaxSkillDepth = kMaxSkillChain + 1; // the behaviour itself and its chain of skills
}

Executor::Executor(ActionContext ctx, SkillLookup skills, Recorder record)
    : m_ctx(ctx), m_skills(std::move(skills)), m_record(std::move(record))
{
}

void Executor::start(const Behaviour& b)
{
    m_frames = {Frame{b.actions, 0, {}}};
    m_ctx.behaviourName = b.name;
    m_current = ActionStart::done();
    m_currentAction.reset();
    m_steps.reset();
    m_commands.clear();
    m_written.clear();
    m_failure.clear();
    m_state = State::Running;
}

void Executor::fail(const QString& reason)
{
    m_failure = reason;
    m_state = State::Failed;
    cancel();
}

void Executor::cancel()
{
    for (quint64 id : m_commands)
        if (!m_ctx.robot.status(id).finished())
            m_ctx.robot.cancel(id);
    m_commands.clear();
}

Executor::State Executor::poll(Millis now)
{
    m_ctx.now = now;
    while (m_state == State::Running) {
        // The step in progress.
        if (m_current.state == ActionStart::State::RobotCommand) {
            const CommandStatus st = m_ctx.robot.status(m_current.command);
            if (m_steps && !st.finished() && !m_steps->holds(m_ctx)) {
                // The house changed under the plan: stop this step and plan again.
                m_ctx.robot.cancel(m_current.command);
                m_current = ActionStart::done();
                if (!nextStep({}))
                    return m_state;
                continue;
            }
            if (!st.finished())
                return m_state;
            if (m_steps) {
                m_current = ActionStart::done();
                const bool ok = st.state == CommandStatus::State::Succeeded;
                if (!nextStep(ok                    ? QString()
                              : st.reason.isEmpty() ? words::Behaviours::tr("it failed")
                                                    : st.reason))
                    return m_state;
                continue;
            }
            if (st.state != CommandStatus::State::Succeeded) {
                const QString what = m_currentAction ? m_currentAction->text(m_ctx.house)
                                                     : words::Behaviours::tr("the action");
                fail(st.reason.isEmpty() ? words::Behaviours::tr("could not %1").arg(what)
                                         : words::Behaviours::tr("could not %1: %2").arg(what, st.reason));
                return m_state;
            }
        } else if (m_current.state == ActionStart::State::Until) {
            if (now < m_current.until)
                return m_state;
        }
        m_current = ActionStart::done();
        if (!startNext())
            return m_state;
    }
    return m_state;
}

Millis Executor::nextWake(Millis now) const
{
    if (m_state != State::Running)
        return now + 1;
    switch (m_current.state) {
    case ActionStart::State::Until:
        return std::max(m_current.until, now + 1);
    case ActionStart::State::RobotCommand:
        return kNever;
    default:
        return now + 1;
    }
}

// Starts the next action; false when there is nothing to continue with at once.
bool Executor::startNext()
{
    while (!m_frames.isEmpty() && m_frames.last().next >= m_frames.last().actions.size())
        m_frames.removeLast();
    if (m_frames.isEmpty()) {
        m_state = State::Completed;
        return false;
    }
    Frame& frame = m_frames.last();
    m_currentAction = frame.actions.at(frame.next++);
    const Action& action = *m_currentAction;
    m_record(HistoryEntry::Event::Action, action.text(m_ctx.house),
             frame.skill.isEmpty() ? QString()
                                   : words::Behaviours::tr("part of %1").arg(quoted(frame.skill)));
    ActionStart r = action.begin(m_ctx);
    switch (r.state) {
    case ActionStart::State::Done:
        if (!r.note.isEmpty())
            m_record(HistoryEntry::Event::Action, r.note, {});
        for (int id : action.sensorsWritten())
            m_written.insert(id);
        return true;
    case ActionStart::State::RobotCommand:
        // What the robot reports for this step (a question's "asking" sensor) is the behaviour's own.
        for (int id : action.sensorsWritten())
            m_written.insert(id);
        m_commands.append(r.command);
        if (action.waits())
            m_current = r;
        return true;
    case ActionStart::State::Until:
        m_current = r;
        return true;
    case ActionStart::State::RunSkill: {
        const Behaviour* skill = m_skills ? m_skills(r.skill) : nullptr;
        if (!skill) {
            fail(words::Behaviours::tr("there is no skill called %1").arg(quoted(r.skill)));
            return false;
        }
        if (m_frames.size() >= kMaxSkillDepth) {
            fail(words::Behaviours::tr("skills run each other too deeply (at %1)").arg(quoted(r.skill)));
            return false;
        }
        // A skill's preconditions are guards: when one does not hold, the skill is skipped.
        const EvalContext ctx = EvalContext::at(m_ctx.sensors, m_ctx.now);
        for (const ConditionPtr& c : skill->preconditions)
            if (!c->evaluate(ctx)) {
                m_record(HistoryEntry::Event::Action,
                         words::Behaviours::tr("skip %1").arg(quoted(skill->name)),
                         words::Behaviours::tr("%1 does not hold").arg(c->text(m_ctx.house)));
                return true;
            }
        m_frames.append(Frame{skill->actions, 0, skill->name});
        return true;
    }
    case ActionStart::State::Failed:
        fail(words::Behaviours::tr("could not %1: %2").arg(action.text(m_ctx.house), r.reason));
        return false;
    case ActionStart::State::Steps:
        for (int id : action.sensorsWritten())
            m_written.insert(id);
        m_steps = r.steps;
        return nextStep({});
    }
    return true;
}

bool Executor::nextStep(const QString& failure)
{
    const ActionSteps::Next n = m_steps->next(m_ctx, failure);
    if (!n.note.isEmpty())
        m_record(HistoryEntry::Event::Action, n.note, {});
    switch (n.kind) {
    case ActionSteps::Next::Kind::Command:
        m_record(HistoryEntry::Event::Action, n.text, n.why);
        m_commands.append(n.command);
        m_current = ActionStart::robot(n.command);
        return true;
    case ActionSteps::Next::Kind::Done:
        m_steps.reset();
        return true;
    case ActionSteps::Next::Kind::Failed:
        m_steps.reset();
        fail(words::Behaviours::tr("could not %1: %2")
                 .arg(m_currentAction ? m_currentAction->text(m_ctx.house)
                                      : words::Behaviours::tr("the action"),
                      n.reason));
        return false;
    }
    return true;
}

} // namespace ts
