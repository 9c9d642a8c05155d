#pragma once
// The planner's view of the running house (issue 15): the PlanWorld and PlanState that core/planning
// plans over, made from the HouseIndex and the sensor store, the house's domains (the shipped ones,
// checked against this house), and the robot command for each planned step. The one place where the
// behaviour engine and the planner meet.

#include "planning/planner.h"
#include "robot/robot.h"
#include "util/result.h"

namespace ts {

class HouseIndex;
class SensorStore;

namespace planbridge {

/// Places (with their rooms), objects and sensors of the house as the planner sees them.
planning::PlanWorld world(const HouseIndex& house);
/// Where the robot, the person and every object are now, and every sensor's value.
planning::PlanState state(const planning::PlanWorld& world, const SensorStore& sensors);
/// The shipped domains (resources/planning), read and checked against this house.
Result<planning::Domain> domain(const planning::PlanWorld& world);
/// The robot's command for a planned step.
RobotCommand command(const planning::PlanStep& step);

} // namespace planbridge
} // namespace ts
