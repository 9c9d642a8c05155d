#pragma once
// Headless runs: drives a SimWorld on a stepped clock, one fixed step at a time, applying the
// script's events at their times, as fast as the machine allows (tests, `teachshow render
// --script`, benchmarks). Tick k ends at start + k * 1000 / 30 ms exactly, so no time drifts.

#include "core/scenario/script.h"
#include "core/util/result.h"

#include <QStringList>
#include <functional>

namespace ts {
class Clock;
}

namespace ts::sim {

class SimWorld;

class SimRunner
{
public:
    /// `clock` must be a stepped clock; its time now is the run's start.
    SimRunner(SimWorld& world, Clock& clock, QList<ScriptEvent> events = {});

    /// Runs until house time `until`. Events that cannot be carried out are noted in problems()
    /// and the run goes on (a person who cannot walk somewhere stays where they are).
    void runUntil(Millis until);
    /// Runs until `done` returns true (checked after every step) or `limit` of house time passed.
    /// Returns whether `done` became true.
    bool runWhile(const std::function<bool()>& notDone, Millis limit);
    void addEvents(const QList<ScriptEvent>& events);

    const QStringList& problems() const { return m_problems; }

private:
    void stepOnce();

    SimWorld& m_world;
    Clock& m_clock;
    QList<ScriptEvent> m_events;
    qsizetype m_nextEvent = 0;
    Millis m_start;
    qint64 m_tick = 0;
    QStringList m_problems;
};

} // namespace ts::sim
