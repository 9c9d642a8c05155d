#include "core/behaviour/planbridge.h"

#include "core/behaviour/houseindex.h"
#include "core/house/houseobjects.h"
#include "core/store/sensorstore.h"

#include <QDir>
#include <QFileInfo>

namespace ts::planbridge {

planning::PlanWorld world(const HouseIndex& house)
{
    planning::PlanWorld w;
    for (const Location& r : house.rooms())
        w.places.append({r.id, r.name, r.id, r.robot, house.shownLocationName(r.id)});
    for (const Location& p : house.places())
        w.places.append({p.id, p.name, house.roomOf(p.id), p.robot, house.shownLocationName(p.id)});
    for (const HouseObject& o : house.objects())
        if (house.sensor(o.id))
            w.objects.append({o.id, o.name, o.graspable, shownName(o.labels, o.name)});
    for (const SensorState& s : house.sensors().all())
        w.sensors.append({s.id, s.name, s.activeWord, s.inactiveWord, house.shownSensorName(s.id)});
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

Result<Domains> domains(const planning::PlanWorld& world, const QString& folder)
{
    QStringList accepted = planning::shippedDomainFiles();
    auto shipped = planning::loadDomainFiles(accepted, world);
    if (!shipped)
        return fail(shipped.error());
    Domains out{std::move(*shipped), {}};
    if (folder.isEmpty())
        return out;
    const QDir dir(folder);
    for (const QString& f :
         dir.entryList({QStringLiteral("*.json")}, QDir::Files | QDir::Readable, QDir::Name)) {
        // Each file is checked with those accepted before it, so it may use their tasks; one named as a
        // shipped file (fetch.json) stands in for it. A bad one leaves the rest as they were.
        QStringList withIt = accepted;
        const QString shippedOne = QStringLiteral(":/planning/") + f;
        if (const qsizetype i = withIt.indexOf(shippedOne); i >= 0)
            withIt[i] = dir.filePath(f);
        else
            withIt << dir.filePath(f);
        auto d = planning::loadDomainFiles(withIt, world);
        if (!d) {
            out.refused << d.error();
            continue;
        }
        accepted = withIt;
        out.domain = std::move(*d);
    }
    return out;
}

Result<planning::Domain> domain(const HouseIndex& house, const planning::PlanWorld& world)
{
    auto d = domains(world, house.planningFolder());
    if (!d)
        return fail(d.error());
    return std::move(d->domain);
}

QString folderBeside(const QString& databasePath)
{
    if (databasePath.isEmpty() || databasePath == QLatin1String(":memory:"))
        return {};
    return QFileInfo(databasePath).absoluteDir().filePath(QStringLiteral("planning"));
}

RobotCommand command(const planning::PlanStep& step)
{
    using planning::Op;
    switch (step.op) {
    case Op::MoveTo:
        return RobotCommand::moveTo(step.arg);
    case Op::GoToPerson:
        return RobotCommand::moveToPerson();
    case Op::Grasp:
        return RobotCommand::handle(RobotCommand::Kind::Grasp, step.arg);
    case Op::Put:
        return RobotCommand::handle(RobotCommand::Kind::Put, step.arg);
    case Op::Offer:
        return RobotCommand::handle(RobotCommand::Kind::HandOver, step.arg);
    case Op::Receive:
        return RobotCommand::handle(RobotCommand::Kind::Receive, step.arg);
    }
    return RobotCommand::moveToPerson();
}

} // namespace ts::planbridge
