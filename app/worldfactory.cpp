#include "app/worldfactory.h"

#include "core/scenario/scriptedworld.h"
#include "sim/simworld.h"

namespace ts::app {

QStringList worldNames()
{
    return {QStringLiteral("sim"), QStringLiteral("scripted")};
}

Result<std::unique_ptr<World>> makeWorld(const QString& name, SensorStore& sensors, const HouseModel& house,
                                         const Clock& clock)
{
    if (name == QLatin1String("sim"))
        return std::unique_ptr<World>(std::make_unique<sim::SimWorld>(house, sensors, clock));
    if (name == QLatin1String("scripted"))
        return std::unique_ptr<World>(std::make_unique<ScriptedWorld>(sensors, house, clock));
    return fail(QStringLiteral("--world: %1 is not a world (one of: %2)")
                    .arg(name, worldNames().join(QStringLiteral(", "))));
}

} // namespace ts::app
