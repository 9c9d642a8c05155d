#pragma once
// Executor: carries out one behaviour's actions through the Robot, one step per poll, without ever
// blocking. Skills push their actions on a stack of frames (a skill whose guards are false is
// skipped). The executor remembers which sensors the behaviour wrote: those are its post-conditions,
// and the scheduler does not stop a behaviour because its own post-condition changed a precondition
// (the diary reminder sets "not yet reminded" to false and must still finish its sentence).

#include "core/behaviour/behaviour.h"
#include "core/behaviour/history.h"

#include <QSet>
#include <functional>

namespace ts {

class Executor
{
public:
    enum class State { Idle, Running, Completed, Failed };
    using SkillLookup = std::function<const Behaviour*(const QString& name)>;
    using Recorder = std::function<void(HistoryEntry::Event, const QString& detail, const QString& reason)>;

    Executor(ActionContext ctx, SkillLookup skills, Recorder record);

    void start(const Behaviour& b);
    /// Advances as far as it can at ctx.now; returns the state after.
    State poll(Millis now);
    /// Cancels whatever the robot is doing for this behaviour.
    void cancel();

    /// When a poll could next move on by itself: the end of a wait; kNever while a robot command is
    /// awaited (the robot's world knows when it ends); now + 1 when it is not waiting.
    Millis nextWake(Millis now) const;

    State state() const { return m_state; }
    const QString& failure() const { return m_failure; }
    const QSet<int>& written() const { return m_written; }

private:
    struct Frame
    {
        QList<ActionPtr> actions; ///< a shared copy: behaviours may be reloaded meanwhile
        int next = 0;
        QString skill;
    };
    bool startNext();
    /// Starts the current ActionSteps' next command; false when the behaviour cannot go on at once.
    bool nextStep(const QString& failure);
    void fail(const QString& reason);

    ActionContext m_ctx;
    SkillLookup m_skills;
    Recorder m_record;
    QList<Frame> m_frames;
    ActionStart m_current;
    ActionPtr m_currentAction;
    std::shared_ptr<ActionSteps> m_steps; ///< the current action's steps, while it unfolds
    QList<quint64> m_commands;            ///< robot commands started (waited for or not)
    QSet<int> m_written;
    State m_state = State::Idle;
    QString m_failure;
};

} // namespace ts
