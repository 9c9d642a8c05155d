#pragma once
// The worlds `teachshow simulate` can run against, by name: "sim" is the Box2D robot house (the
// default), "scripted" is core's house without physics (instant, plausible durations).

#include "core/scenario/world.h"
#include "core/util/result.h"

#include <QStringList>
#include <memory>

namespace ts {
class Clock;
class SensorStore;
struct HouseModel;
} // namespace ts

namespace ts::app {

QStringList worldNames();
Result<std::unique_ptr<World>> makeWorld(const QString& name, SensorStore& sensors, const HouseModel& house,
                                         const Clock& clock);

} // namespace ts::app
