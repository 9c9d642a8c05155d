#include "behaviour/planbridge.h"

#include "behaviour/houseindex.h"
#include "house/houseobjects.h"
#include "store/sensorstore.h"

namespace ts::planbridge {

planning::PlanWorld world(const HouseIndex& house)
{
    planning::PlanWorld w;
    for (const Location& r : house.rooms())
        w.places.append({r.id, r.name, r.id, r.robot});
    for (const Location& p : house.places())
        w.places.append({p.id, p.name, house.roomOf(p.id), p.robot});
    for (const HouseObject& o : house.objects())
        if (house.sensor(o.id))
            w.objects.append({o.id, o.name, o.graspable});
    for (const SensorState& s : house.sensors().all())
        w.sensors.append({s.id, s.name, s.activeWord, s.inactiveWord});
    w.trayCapacity = houseobjects::kTrayCapacity;
    w.index();
    return w;
}

planning::PlanState state(const planning::PlanWorld& world, const SensorStore& sensors)
{
    planning::PlanState s;
    s.robotPlace = int(sensors.value(sensorid::kRobotPlace).value_or(0));
    s.personPlace = int(sensors.value(sensorid::kPersonPlace).value_or(0));
    s.personRoom = int(sensors.value(sensorid::kPersonRoom).value_or(0));
    for (const planning::PlanObject& o : world.objects)
        s.where.insert(o.id, int(sensors.value(o.id).value_or(0)));
    for (const planning::PlanSensor& ps : world.sensors)
        s.sensors.insert(ps.id, sensors.value(ps.id).value_or(0));
    return s;
}

Result<planning::Domain> domain(const planning::PlanWorld& world)
{
    return planning::loadDomainFiles(planning::shippedDomainFiles(), world);
}

RobotCommand command(const planning::PlanStep& step)
{
    using planning::Op;
    switch (step.op) {
    case Op::MoveTo: return RobotCommand::moveTo(step.arg);
    case Op::GoToPerson: return RobotCommand::moveToPerson();
    case Op::Grasp: return RobotCommand::handle(RobotCommand::Kind::Grasp, step.arg);
    case Op::Put: return RobotCommand::handle(RobotCommand::Kind::Put, step.arg);
    case Op::Offer: return RobotCommand::handle(RobotCommand::Kind::HandOver, step.arg);
    case Op::Receive: return RobotCommand::handle(RobotCommand::Kind::Receive, step.arg);
    }
    return RobotCommand::moveToPerson();
}

} // namespace ts::planbridge
