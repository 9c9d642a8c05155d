#pragma once
// World: the sensor source the house runtime (core/runtime) runs against: the Box2D simulation (sim/),
// core's scripted house, a replayed log, later a bridge to a real home. The runtime advances the
// clock, then asks the world to catch up by dt, applies the script's events at their times, and ticks
// the engine; the world reports everything it changes through the sensor store and hands over its
// robot. docs/extending.md says how to add one.
// Headless, a world at rest tells when it would next change by itself, so time can be jumped to then.

#include "core/robot/robot.h"
#include "core/scenario/script.h"
#include "core/util/result.h"

#include <limits>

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

    // Headless jumping (HouseRuntimeOptions::jumping). A world that cannot tell keeps the defaults and is
    // always stepped.
    /// The earliest house time at which a step could change something by itself (a sensor, a pulse
    /// falling back, a robot command ending): kNever at rest; a time not after now while anything
    /// moves or animates, so the world must be stepped.
    virtual Millis nextChange() const { return std::numeric_limits<Millis>::min(); }
    /// Advances by dt while nothing changes (nextChange() is after the clock's now, which is already
    /// dt on): the same as step(dt), without the work.
    virtual void skip(Millis dt) { step(dt); }
};

/// The name the design uses for it (DESIGN.md section 2).
using SensorSource = World;

} // namespace ts
