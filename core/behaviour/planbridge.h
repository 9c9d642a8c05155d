#pragma once
// The planner's view of the running house (issue 15): the PlanWorld and PlanState that core/planning
// plans over, made from the HouseIndex and the sensor store, the house's domains (the shipped ones,
// checked against this house), and the robot command for each planned step. The one place where the
// behaviour engine and the planner meet.

#include "core/planning/planner.h"
#include "core/robot/robot.h"
#include "core/util/result.h"

namespace ts {

class HouseIndex;
class SensorStore;

namespace planbridge {

/// Places (with their rooms), objects and sensors of the house as the planner sees them.
planning::PlanWorld world(const HouseIndex& house);
/// Where the robot, the person and every object are now, and every sensor's value.
planning::PlanState state(const planning::PlanWorld& world, const SensorStore& sensors);
/// The domains a house plans with: the shipped ones and the technician's.
struct Domains
{
    planning::Domain domain;
    QStringList refused; ///< one line per technician's file left out, naming it, the field and why
};
/// The shipped domains (resources/planning) and every *.json in `folder` (in name order; none when empty
/// or missing), each read and checked against this house; a file named as a shipped one (fetch.json)
/// stands in for it. A technician's file that does not check (or names a task again) is left out with
/// its reason and the others (the shipped one it would replace) still plan; fails only when the shipped
/// ones do.
Result<Domains> domains(const planning::PlanWorld& world, const QString& folder);
/// The domains of `house` (its planning folder, HouseIndex::planningFolder()), refused files left out.
Result<planning::Domain> domain(const HouseIndex& house, const planning::PlanWorld& world);
/// The folder of technicians' domains beside a database file ("planning" next to it); empty in memory.
QString folderBeside(const QString& databasePath);
/// The robot's command for a planned step.
RobotCommand command(const planning::PlanStep& step);

} // namespace planbridge
} // namespace ts
