#pragma once
// HouseRuntime: the running house (DESIGN.md section 2), the one object the window, `teachshow simulate`,
// `teachshow run`, the soak, the benchmarks and the tests drive. It owns the engine's parts (house index,
// behaviour service, scheduler, action history, outbox, activities and their recogniser, log retention)
// and is the only thing that moves the clock. What differs between them comes in from outside: the
// sensor source (a World: the Box2D house, the scripted house, a replayed log, later a real bridge),
// which also hands over the robot, and the options.
//
// One step: the clock advances, the sensor source steps by the same time (reporting its changes
// through the sensor store), the script's events that are due are applied; at every 500 ms of house
// time exactly (start, start + 500, ...) one tick follows: ticking() (Show Me's recorder samples), the
// recogniser sets the activity sensors, retention runs once a house day, the scheduler evaluates and
// acts. Steps never straddle a tick, so every entry point ticks at the same house times.
//
// Fast headless time (options.jumping, `teachshow simulate`): right after a tick that changed nothing,
// while the source is at rest, runUntil() goes straight to the next moment anything can change: the
// scheduler's next wake (a time condition, a "for more than" or "within the last" flipping, a back-off
// or a wait ending), retention's next house day, the recogniser's next change, each rounded up to the
// tick grid; the next script event; or the last grid tick before the source changes by itself (a
// speech, gesture or pulse ending). The ticks and steps left out would have repeated the last ones, so
// the history, the sensor log and every time in them are those of stepping (tests/app/test_fasttime).
//
// Guarantees: the same database, options, script and seed give the same run; the house time is
// saved in the database as it steps and when the runtime closes, so a reopened house resumes there.

#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/executor.h"
#include "core/behaviour/history.h"
#include "core/behaviour/houseindex.h"
#include "core/behaviour/outbox.h"
#include "core/behaviour/scheduler.h"
#include "core/learning/activitystore.h"
#include "core/learning/recogniser.h"
#include "core/scenario/world.h"
#include "core/store/logretention.h"

#include <QObject>
#include <QStringList>
#include <functional>
#include <limits>
#include <memory>

namespace ts {

class Clock;
class Database;
class SensorStore;

/// How a runtime is built (Box2D's b2WorldDef: start from defaultRuntimeOptions(), change what differs).
struct HouseRuntimeOptions
{
    quint64 seed = 1;      ///< breaks priority ties; the same seed gives the same run
    bool recognise = true; ///< run the learnt activities' recogniser every tick
    bool retention = true; ///< apply the stored log retention at open() and once a house day
    /// At open(), continue from the house time stored in the database (a house that was left and is
    /// started again). When false and the stored time is later than the clock, notices() says so and
    /// the events after now are ignored (no condition counts an event from the future).
    bool resume = true;
    Millis saveTimeEvery = kMinute; ///< how often (house time) the house time is written; 0: only at close
    Scheduler::Evaluation evaluation = Scheduler::Evaluation::Fast;
    DeliveryChannel* delivery = nullptr; ///< where carers' messages go; none: they stay queued
    /// runUntil() jumps over the time in which nothing can change (headless runs; see above). Only
    /// while nobody listens to ticking(), ticked() or recognised(), which would miss the ticks left out.
    bool jumping = false;
    /// Where the technician's planning domains are (docs/planning.md); empty: the folder "planning"
    /// beside the database file (none for a database in memory).
    QString planningFolder;
};

/// The options every entry point starts from.
HouseRuntimeOptions defaultRuntimeOptions();

class HouseRuntime : public QObject
{
    Q_OBJECT
public:
    /// `clock` must be stepped (only the runtime moves it) and be the one `store` reads; `source` gives
    /// the sensors and the robot. All must outlive the runtime.
    HouseRuntime(Database& db, SensorStore& store, Clock& clock, World& source,
                 const HouseRuntimeOptions& options = defaultRuntimeOptions(), QObject* parent = nullptr);
    ~HouseRuntime() override; ///< saves the house time (when the house ran)

    /// Builds the engine: resumes the clock, loads behaviours, skills and learnt activities, applies
    /// retention. A plain reason when it cannot (nothing is half-built then: do not step).
    Status open();

    Database& database() { return m_db; }
    SensorStore& sensors() { return m_store; }
    Clock& clock() { return m_clock; }
    World& source() { return m_source; }
    HouseIndex& houseIndex() { return *m_index; }
    BehaviourService& behaviours() { return *m_service; }
    ActionHistory& history() { return *m_history; }
    Outbox& outbox() { return *m_outbox; }
    Scheduler& scheduler() { return *m_scheduler; }
    learn::ActivityStore& activities() { return *m_activities; }
    learn::Recogniser& recogniser() { return *m_recogniser; }
    LogRetention& retention() { return *m_retention; }
    const HouseRuntimeOptions& options() const { return m_options; }

    /// Script events to apply at their times (absolute, any order); those before now are skipped.
    void setEvents(const QList<ScriptEvent>& events);
    /// The same, made a day at a time as the run reaches them (a long run of a large script).
    void setEvents(ScriptStream events);
    /// Called after each event is applied, with its result (for printing).
    void onEvent(std::function<void(const ScriptEvent&, const Status&)> f) { m_onEvent = std::move(f); }

    /// Runs the house up to house time `end` as fast as the machine allows.
    void runUntil(Millis end);
    /// One step (of the source's step size, shortened to the next tick or event).
    void step();
    /// Moves the clock to t without running the time between (the house keeps its state, so "for
    /// more than" sees the time that passed), then takes one step. False when t is not later than now.
    bool jumpTo(Millis t);

    /// "Test it": does b's steps now, whatever its conditions say, instead of the scheduler (which is
    /// stopped first) until they end. `reason` is what the history says.
    void tryOut(const Behaviour& b, const QString& reason);
    bool isTryingOut() const { return m_tryOut != nullptr; }

    /// Writes the house time now (also done as it steps and at destruction).
    Status saveTime();

    /// Messages of script events that could not be applied.
    const QStringList& problems() const { return m_problems; }
    /// Things a person should know about the start (time moved backwards ...), in plain words.
    const QStringList& notices() const { return m_notices; }
    /// Ticks done, and ticks left out by jumps (each would have repeated the one before it).
    qint64 ticks() const { return m_ticks; }
    qint64 skippedTicks() const { return m_skippedTicks; }
    /// Steps of the source taken, and jumps made.
    qint64 steps() const { return m_steps; }
    qint64 jumps() const { return m_jumps; }

signals:
    /// Every tick, before the recogniser and the behaviours (Show Me's recorder samples here).
    void ticking(ts::Millis now);
    /// The recogniser classified the live house (ticks with at least one learnt activity).
    void recognised();
    /// After every tick.
    void ticked(ts::Millis now);

private:
    /// The house time of the next step after now (never past `end`): now + the source's step,
    /// shortened to the next tick and the next event.
    Millis nextStepTime(Millis now, Millis end) const;
    /// With jumping: how far runUntil(end) may go at once from now without a step (now: take a step).
    Millis jumpTarget(Millis end) const;
    /// Something listens to every tick.
    bool ticksWatched() const;
    void advanceTo(Millis next);
    void skipTo(Millis target);
    void applyDue(Millis now);
    void tickDue(Millis now);
    void tick(Millis now);
    void resumeTime();
    void checkDomains();

    Database& m_db;
    SensorStore& m_store;
    Clock& m_clock;
    World& m_source;
    HouseRuntimeOptions m_options;
    std::unique_ptr<HouseIndex> m_index;
    std::unique_ptr<BehaviourService> m_service;
    std::unique_ptr<ActionHistory> m_history;
    std::unique_ptr<Outbox> m_outbox;
    std::unique_ptr<Scheduler> m_scheduler;
    std::unique_ptr<learn::ActivityStore> m_activities;
    std::unique_ptr<learn::Recogniser> m_recogniser;
    std::unique_ptr<LogRetention> m_retention;
    std::unique_ptr<Executor> m_tryOut;
    Behaviour m_tryOutBehaviour;

    mutable ScriptStream m_events; ///< mutable: peeking makes the next day's events
    Millis m_nextTick = 0;
    Millis m_nextSave = 0;
    bool m_open = false;
    bool m_stepped = false; ///< only a house that ran has a time worth keeping
    QStringList m_problems;
    QStringList m_notices;
    qint64 m_ticks = 0;
    qint64 m_skippedTicks = 0;
    qint64 m_steps = 0;
    qint64 m_jumps = 0;
    Millis m_lastTick = std::numeric_limits<Millis>::min();
    bool m_tickChanged = true; ///< the last tick changed a sensor (the recogniser, an action)
    std::function<void(const ScriptEvent&, const Status&)> m_onEvent;
};

} // namespace ts
