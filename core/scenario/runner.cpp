#include "scenario/runner.h"

#include "clock/clock.h"

#include <algorithm>

namespace ts {

ScenarioRunner::ScenarioRunner(World& world, Scheduler& scheduler, Clock& clock)
    : m_world(world), m_scheduler(scheduler), m_clock(clock), m_nextTick(clock.now()),
      m_worldTime(clock.now())
{
}

void ScenarioRunner::setEvents(const QList<ScriptEvent>& events)
{
    setEvents(ScriptStream(events));
}

void ScenarioRunner::setEvents(ScriptStream events)
{
    m_events = std::move(events);
    const Millis now = m_clock.now();
    while (const ScriptEvent* e = m_events.peek()) {
        if (e->at >= now)
            break;
        m_events.pop();
    }
}

void ScenarioRunner::applyDue(Millis now)
{
    while (const ScriptEvent* next = m_events.peek()) {
        if (next->at > now)
            break;
        const ScriptEvent e = *next;
        m_events.pop();
        const Status s = m_world.apply(e);
        if (!s)
            m_problems << s.error();
        if (m_onEvent)
            m_onEvent(e, s);
    }
}

void ScenarioRunner::tickDue(Millis now)
{
    if (now >= m_nextTick) {
        m_scheduler.tick();
        ++m_ticks;
        while (m_nextTick <= now)
            m_nextTick += Scheduler::kTickPeriod;
    }
}

void ScenarioRunner::runUntil(Millis end)
{
    const Millis step = std::max<Millis>(1, m_world.stepSize());
    applyDue(m_clock.now());
    tickDue(m_clock.now());
    while (m_clock.now() < end) {
        const Millis now = m_clock.now();
        Millis next = std::min({now + step, m_nextTick, end});
        if (const ScriptEvent* e = m_events.peek())
            next = std::min(next, std::max(now + 1, e->at));
        m_clock.advance(next - now);
        m_world.step(next - now);
        m_worldTime = next;
        applyDue(next);
        tickDue(next);
    }
}

void ScenarioRunner::catchUp()
{
    const Millis now = m_clock.now();
    const Millis step = std::max<Millis>(1, m_world.stepSize());
    while (m_worldTime < now) {
        const Millis dt = std::min(step, now - m_worldTime);
        m_world.step(dt);
        m_worldTime += dt;
    }
    applyDue(now);
    tickDue(now);
}

} // namespace ts
