#pragma once
// World: what a scenario runs against, the Box2D simulation (sim/) or core's scripted house. The
// runner advances the clock, then asks the world to catch up by dt, applies the script's events at
// their times, and ticks the engine; the world reports everything it changes through the sensor store.

#include "robot/robot.h"
#include "scenario/script.h"
#include "util/result.h"

namespace ts {

class World
{
public:
    virtual ~World() = default;

    virtual Robot& robot() = 0;
    /// Carries out one script event now (the clock is already at the event's time).
    virtual Status apply(const ScriptEvent& event) = 0;
    /// Advances the world by dt of house time (the caller has advanced the clock).
    virtual void step(Millis dt) = 0;
    /// The fixed step the world prefers (the simulation: 1/30 s).
    virtual Millis stepSize() const = 0;
};

} // namespace ts
