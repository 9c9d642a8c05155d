#include "core/clock/clock.h"

#include <QDateTime>

namespace ts {

namespace {
Millis wallClockNow()
{
    return housetime::fromDateTime(QDateTime::currentDateTime());
}
} // namespace

Clock::Clock() : m_mode(Mode::Real) {}

Clock::Clock(Mode mode, Millis start, double factor) : m_mode(mode), m_base(start), m_factor(factor)
{
    m_timer.start();
}

Clock Clock::simulated(Millis start, double factor)
{
    return Clock(Mode::Simulated, start, factor > 0 ? factor : 1.0);
}

Clock Clock::stepped(Millis start)
{
    return Clock(Mode::Stepped, start, 1.0);
}

Millis Clock::now() const
{
    switch (m_mode) {
    case Mode::Real:
        return wallClockNow();
    case Mode::Stepped:
        return m_base;
    case Mode::Simulated:
        if (m_paused)
            return m_base;
        return m_base + static_cast<Millis>(static_cast<double>(m_timer.elapsed()) * m_factor);
    }
    return m_base;
}

void Clock::rebase()
{
    if (m_mode == Mode::Simulated) {
        m_base = now();
        m_timer.restart();
    }
}

bool Clock::setFactor(double factor)
{
    if (m_mode != Mode::Simulated || !(factor > 0))
        return false;
    rebase();
    m_factor = factor;
    return true;
}

void Clock::pause()
{
    if (m_paused)
        return;
    rebase();
    m_paused = true;
}

void Clock::resume()
{
    if (!m_paused)
        return;
    m_paused = false;
    m_timer.restart();
}

void Clock::jumpTo(Millis t)
{
    if (m_mode == Mode::Real)
        return;
    m_base = t;
    m_timer.restart();
}

void Clock::advance(Millis dt)
{
    if (dt <= 0 || m_mode == Mode::Real)
        return;
    if (m_mode == Mode::Simulated)
        rebase();
    m_base += dt;
}

} // namespace ts
