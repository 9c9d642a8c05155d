#include "sim/simrunner.h"

#include "core/clock/clock.h"
#include "sim/simworld.h"

#include <algorithm>

namespace ts::sim {

SimRunner::SimRunner(SimWorld& world, Clock& clock, QList<ScriptEvent> events)
    : m_world(world), m_clock(clock), m_start(clock.now())
{
    addEvents(events);
}

void SimRunner::addEvents(const QList<ScriptEvent>& events)
{
    m_events = m_events.mid(m_nextEvent) + events;
    m_nextEvent = 0;
    std::stable_sort(m_events.begin(), m_events.end(),
                     [](const ScriptEvent& a, const ScriptEvent& b) { return a.at < b.at; });
}

void SimRunner::stepOnce()
{
    const Millis next = m_start + (m_tick + 1) * 1000 / 30;
    while (m_nextEvent < m_events.size() && m_events[m_nextEvent].at <= next) {
        const ScriptEvent& e = m_events[m_nextEvent++];
        if (e.at > m_clock.now())
            m_clock.jumpTo(e.at);
        if (Status s = m_world.apply(e); !s)
            m_problems.append(QStringLiteral("%1: %2").arg(housetime::format(m_clock.now()), s.error()));
    }
    const Millis before = m_start + m_tick * 1000 / 30;
    m_clock.jumpTo(next);
    ++m_tick;
    m_world.step(next - before);
}

void SimRunner::runUntil(Millis until)
{
    while (m_start + (m_tick + 1) * 1000 / 30 <= until)
        stepOnce();
}

bool SimRunner::runWhile(const std::function<bool()>& notDone, Millis limit)
{
    const Millis end = m_clock.now() + limit;
    while (notDone()) {
        if (m_clock.now() >= end)
            return false;
        stepOnce();
    }
    return true;
}

} // namespace ts::sim
