#pragma once
// Clock: the only source of time for core and sim (DESIGN.md section 2).
//
// Three modes:
//  - Real: house time follows the machine's wall clock (local time, see util/timeutil.h).
//  - Simulated: starts at a chosen house time and runs at a factor of real time (1x, 10x, 60x,
//    600x); it can pause, resume and jump.
//  - Stepped: time moves only when advance() is called, so a headless run goes as fast as the
//    machine allows and is fully reproducible.
// now() is cheap and may be called many times per tick.

#include "core/util/timeutil.h"

#include <QElapsedTimer>

namespace ts {

class Clock
{
public:
    enum class Mode { Real, Simulated, Stepped };

    /// A real-time clock.
    Clock();
    static Clock simulated(Millis start, double factor = 1.0);
    static Clock stepped(Millis start);

    Mode mode() const { return m_mode; }
    Millis now() const;
    QDateTime dateTime() const { return housetime::toDateTime(now()); }
    /// 1 = Monday ... 7 = Sunday.
    int weekday() const { return housetime::weekday(now()); }
    Millis timeOfDay() const { return housetime::timeOfDay(now()); }

    double factor() const { return m_factor; }
    /// Simulated mode only; factors below or equal to zero are refused (returns false).
    bool setFactor(double factor);
    void pause();
    void resume();
    bool isPaused() const { return m_paused; }
    /// Simulated and stepped modes: continue from house time t. Ignored in real mode.
    void jumpTo(Millis t);
    /// Stepped mode: move time forward by dt (dt >= 0). In simulated mode this jumps ahead by dt.
    void advance(Millis dt);

private:
    Clock(Mode mode, Millis start, double factor);
    void rebase();

    Mode m_mode;
    Millis m_base = 0; // house time at the last rebase
    double m_factor = 1.0;
    bool m_paused = false;
    QElapsedTimer m_timer; // real time since the last rebase (simulated mode)
};

} // namespace ts
