#pragma once
// ScenarioRunner: runs a World and the Scheduler together (DESIGN.md section 2). Headless it advances
// a stepped clock as fast as the machine allows: at each step it applies the script's events that are
// due, steps the world by its step size and ticks the scheduler every 500 ms of house time. With a
// clock that runs by itself (the GUI) catchUp() does the same up to clock.now().

#include "behaviour/scheduler.h"
#include "scenario/script.h"
#include "scenario/world.h"

#include <QList>
#include <QStringList>
#include <functional>

namespace ts {

class Clock;

class ScenarioRunner
{
public:
    ScenarioRunner(World& world, Scheduler& scheduler, Clock& clock);

    /// The events to apply (absolute times, in order: Script::expand()).
    void setEvents(const QList<ScriptEvent>& events);
    /// The same, made a day at a time as the run reaches them (a long run of a large script).
    void setEvents(ScriptStream events);
    /// Called after each event is applied (for printing), with its result.
    void onEvent(std::function<void(const ScriptEvent&, const Status&)> f) { m_onEvent = std::move(f); }

    /// Stepped or simulated clock: advances it to `end`.
    void runUntil(Millis end);
    /// A clock that moves by itself: brings world, events and scheduler up to clock.now().
    void catchUp();

    /// Messages of events that could not be applied.
    const QStringList& problems() const { return m_problems; }
    qint64 ticks() const { return m_ticks; }

private:
    void applyDue(Millis now);
    void tickDue(Millis now);

    World& m_world;
    Scheduler& m_scheduler;
    Clock& m_clock;
    ScriptStream m_events;
    Millis m_nextTick;
    Millis m_worldTime;
    QStringList m_problems;
    qint64 m_ticks = 0;
    std::function<void(const ScriptEvent&, const Status&)> m_onEvent;
};

} // namespace ts
