#pragma once
// World: the sensor source the house runtime (core/runtime) runs against: the Box2D simulation (sim/),
// core's scripted house, a replayed log, later a bridge to a real home. The runtime advances the
// clock, then asks the world to catch up by dt, applies the script's events at their times, and ticks
// the engine; the world reports everything it changes through the sensor store and hands over its
// robot. docs/extending.md says how to add one.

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

/// The name the design uses for it (DESIGN.md section 2).
using SensorSource = World;

} // namespace ts
