#pragma once
// Scheduler: Nilsson-style teleo-reactive scheduling (paper III-B11, DESIGN.md sections 4 and 8).
//
// Every tick (the original: every 500 ms) it evaluates the preconditions of every enabled behaviour.
//  - A running behaviour goes on while its preconditions hold (its own post-conditions excepted) and
//    is stopped when one fails.
//  - It is pre-empted by an eligible behaviour of strictly higher priority, unless it is
//    non-interruptible.
//  - With nothing running, the highest-priority eligible behaviour starts; ties are broken at random
//    with a seeded generator, so a run with the same seed is the same run.
//  - A behaviour marked once per occasion that ran to the end is not eligible again until a tick at
//    which its preconditions do not hold (the occasion is over).
// Every start, stop, pre-emption, completion, action and failure goes to the ActionHistory with the
// reason. Evaluation is on the in-memory sensor rows; Evaluation::Sql runs each precondition's
// SQL instead (the paper's method: the definition, and the benchmark's baseline).

#include "core/behaviour/behaviour.h"
#include "core/behaviour/executor.h"
#include "core/behaviour/history.h"

#include <QHash>
#include <QObject>
#include <QSet>
#include <memory>
#include <random>

namespace ts {

class Robot;
class SensorStore;
class HouseIndex;
class Outbox;
struct SchedulerSql;

class Scheduler : public QObject
{
    Q_OBJECT
public:
    enum class Evaluation { Fast, Sql };
    static constexpr Millis kTickPeriod = 500;

    Scheduler(SensorStore& sensors, const HouseIndex& house, Robot& robot, quint64 seed = 1,
              QObject* parent = nullptr);
    ~Scheduler() override;

    /// Replaces the behaviours (and skills); a running behaviour that is gone or disabled is stopped.
    void setBehaviours(const QList<Behaviour>& behaviours);
    /// Loads the behaviours from the database (BehaviourStore).
    Status reload();
    void setHistory(ActionHistory* history) { m_history = history; }
    void setOutbox(Outbox* outbox) { m_outbox = outbox; }
    void setEvaluation(Evaluation e) { m_evaluation = e; }
    void setSeed(quint64 seed) { m_rng.seed(seed); }

    /// One scheduling step at the clock's now.
    void tick();
    /// Whether all of b's preconditions hold now.
    bool isEligible(const Behaviour& b) const;
    /// The eligible behaviours of the last tick (ids).
    const QList<int>& eligible() const { return m_eligible; }
    const Behaviour* running() const;
    const QList<Behaviour>& behaviours() const { return m_behaviours; }
    /// The skill called `name`, regardless of case (skillKey); null when there is none.
    const Behaviour* skill(const QString& name) const;
    /// Stops whatever runs (recorded as stopped with `reason`).
    void stop(const QString& reason);
    /// The earliest house time after the last tick at which a tick could do anything but repeat it,
    /// if no sensor changes meanwhile: when a condition can flip by time alone, a back-off ends or a
    /// wait is over (not rounded to the tick grid). Right after a tick that changed something, after
    /// a sensor changed, and before the first tick: the last tick's time + 1. Earlier is always safe.
    Millis nextWake() const;

signals:
    void recorded(const ts::HistoryEntry& entry);

private:
    bool holds(const Condition& c, const EvalContext& ctx) const;
    bool eligibleAt(const Behaviour& b, const EvalContext& ctx) const;
    /// The first precondition of the running behaviour that fails (its own post-conditions excepted).
    const Condition* failing(const Behaviour& b, const EvalContext& ctx) const;
    void startBehaviour(int index);
    void endRunning(HistoryEntry::Event event, const QString& reason);
    void record(const Behaviour& b, HistoryEntry::Event event, const QString& detail, const QString& reason);

    SensorStore& m_sensors;
    const HouseIndex& m_house;
    Robot& m_robot;
    ActionHistory* m_history = nullptr;
    Outbox* m_outbox = nullptr;
    Evaluation m_evaluation = Evaluation::Fast;
    std::mt19937_64 m_rng;
    QList<Behaviour> m_behaviours;
    QList<int> m_eligible;
    int m_running = -1; ///< index into m_behaviours
    std::unique_ptr<Executor> m_executor;
    std::unique_ptr<SchedulerSql> m_sql;
    QHash<QString, int> m_skillIndex;
    Millis m_now = 0;
    // For nextWake(): what the last tick saw, and whether anything happened since it began.
    bool m_ticked = false;
    quint64 m_records = 0;
    quint64 m_recordsAtTick = 0;
    quint64 m_revisionAtTick = 0;
    /// After a failure a behaviour waits before it may start again (1 minute, doubling up to 30),
    /// so an unreachable place is not tried every tick; a completed run forgets the failures.
    struct Retry
    {
        Millis notBefore = 0;
        int failures = 0;
    };
    QHash<int, Retry> m_retry;    ///< by behaviour id
    QSet<int> m_doneThisOccasion; ///< once-per-occasion behaviours (ids) that ran while their conditions held
};

} // namespace ts
