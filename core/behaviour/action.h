#pragma once
// Action: one step of a behaviour (paper III-B4, DESIGN.md section 4): move to a place, come to the
// person, raise or lower the tray, say a text, set a semantic sensor, wait, tell a carer, run a skill.
//
// An action is immutable. The executor calls begin() once; the result says whether the step is done
// at once (setting a sensor), runs until a robot command finishes or a time passes, runs a skill, or
// failed with a reason. An action with wait() false is started and the behaviour goes on at once
// (the original's `base,0,[x:y:theta],999` without `wait`). Kinds register in ActionFactory.

#include "core/util/result.h"
#include "core/util/timeutil.h"

#include <QJsonObject>
#include <QList>
#include <QString>
#include <memory>

namespace ts {

class HouseIndex;
class Robot;
class SensorStore;
class Outbox;
class Action;
using ActionPtr = std::shared_ptr<const Action>;

/// What an action may use while it runs.
struct ActionContext
{
    Robot& robot;
    SensorStore& sensors;
    const HouseIndex& house;
    Outbox* outbox = nullptr;
    QString behaviourName;
    Millis now = 0;
};

/// An action that unfolds into several robot commands decided one at a time, each from the house as it
/// is then (the planner's fetch-and-carry, core/behaviour/actions/planaction.cpp). The executor starts
/// each command next() gives, asks holds() while it runs, and calls next() again when it ends.
class ActionSteps
{
public:
    struct Next
    {
        enum class Kind { Command, Done, Failed };
        Kind kind = Kind::Done;
        quint64 command = 0; ///< Command: the robot's command id, started
        QString text;        ///< Command: the step, for the history ("go to the Kitchen Worktop")
        QString why;         ///< Command: why it was chosen ("because the cup was at the Kitchen Worktop")
        QString note;        ///< a plan made or made again, for the history before the step (may be empty)
        QString reason;      ///< Failed: why, in plain words
    };
    virtual ~ActionSteps() = default;
    /// The next step; `failure` is why the last command failed (empty when it succeeded or at the start).
    virtual Next next(ActionContext& ctx, const QString& failure) = 0;
    /// Whether the rest of the plan still holds while the current command runs (false: cancel, re-plan).
    virtual bool holds(ActionContext& ctx) = 0;
};

struct ActionStart
{
    enum class State { Done, RobotCommand, Until, RunSkill, Failed, Steps };
    State state = State::Done;
    quint64 command = 0; ///< RobotCommand: the robot's command id
    Millis until = 0;    ///< Until: house time the step ends
    QString skill;       ///< RunSkill: the skill's name
    QString reason;      ///< Failed: why, in plain words
    QString note;        ///< Done: what the step did instead, for the history ("not sent again ...")
    std::shared_ptr<ActionSteps> steps = nullptr; ///< Steps: the commands it unfolds into

    static ActionStart done() { return {}; }
    static ActionStart robot(quint64 id) { return {State::RobotCommand, id, 0, {}, {}, {}}; }
    static ActionStart wait(Millis until) { return {State::Until, 0, until, {}, {}, {}}; }
    static ActionStart runSkill(const QString& name) { return {State::RunSkill, 0, 0, name, {}, {}}; }
    static ActionStart failed(const QString& why) { return {State::Failed, 0, 0, {}, why, {}}; }
    static ActionStart stepped(std::shared_ptr<ActionSteps> s)
    {
        return {State::Steps, 0, 0, {}, {}, {}, std::move(s)};
    }
};

class Action
{
public:
    explicit Action(bool wait = true) : m_wait(wait) {}
    virtual ~Action() = default;

    virtual QString kind() const = 0;
    /// Plain English, imperative, no full stop: "go to the Kitchen Entrance", "say “Hello”".
    virtual QString text(const HouseIndex& house) const = 0;
    /// The structured form; with `names` sensors and places are written by name.
    virtual QJsonObject toJson(const HouseIndex* names = nullptr) const = 0;
    virtual ActionStart begin(ActionContext& ctx) const = 0;

    /// Whether the behaviour waits for this step to finish before the next.
    bool waits() const { return m_wait; }
    /// The sensors this action writes (post-conditions).
    virtual QList<int> sensorsWritten() const { return {}; }
    /// The skill it runs, if it runs one.
    virtual QString skillName() const { return {}; }

protected:
    /// Adds the common fields (kind, wait) to a kind's JSON.
    QJsonObject baseJson() const;

private:
    bool m_wait = true;
};

/// A skill's name as the window shows it: the built-in skills' names translated, taught ones as typed.
QString skillDisplayName(const QString& name);

} // namespace ts
