// The objects of the simulated house (issue 15): the arm the robot uses for them, where each is drawn,
// and the person's clicks and scripts that pick them up and put them down. Part of SimWorld.
#include "core/house/houseobjects.h"
#include "core/store/sensorstore.h"
#include "core/util/words.h"
#include "sim/simworld.h"

#include <cmath>

namespace ts::sim {

namespace {

double dist(const QPointF& a, const QPointF& b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

bool inside(const HouseFurniture& f, const QPointF& p)
{
    return p.x() >= f.x0 && p.x() <= f.x1 && p.y() >= f.y0 && p.y() <= f.y1;
}

} // namespace

void SimWorld::makeArm()
{
    m_arm = std::make_unique<Manipulator>(m_store, m_house, m_clock);
    Manipulator::Body body;
    body.place = [this] { return int(m_store.value(sensorid::kRobotPlace).value_or(0)); };
    body.position = [this] { return m_robot->position(); };
    body.person = [this]() -> std::optional<QPointF> {
        if (!m_options.simulatePerson)
            return std::nullopt;
        return m_person->position();
    };
    body.tray = [this](bool up) { m_robot->moveTray(up); };
    body.say = [this](const QString& words) { m_robot->start(RobotCommand::say(words)); };
    m_arm->setBody(body);
    m_robot->setArm(m_arm.get());
}

Status SimWorld::applyObject(const ScriptEvent& e)
{
    m_surfaceOf.remove(e.sensorId);
    const Status s = e.action == ScriptEvent::Action::PickUp ? m_arm->pickUp(e.sensorId)
                                                             : m_arm->putDown(e.sensorId, e.placeId);
    if (!s)
        return fail(QStringLiteral("%1: %2").arg(e.source, s.error()));
    return {};
}

QPointF SimWorld::objectPoint(int objectId) const
{
    const double where = m_arm->where(objectId);
    // Objects sharing a spot sit side by side, in the house file's order.
    int index = 0;
    for (const HouseObject& o : m_house.objects) {
        if (o.id == objectId)
            break;
        index += m_arm->where(o.id) == where ? 1 : 0;
    }
    const double spread = (index % 2 == 0 ? 1 : -1) * 0.14 * ((index + 1) / 2);
    if (where == houseobjects::kOnTray) {
        // The tray is at the robot's front.
        const double h = m_robot->heading();
        const QPointF front =
            m_robot->position() + QPointF(std::cos(h), std::sin(h)) * (m_robot->radius() * 0.55);
        return front + QPointF(-std::sin(h), std::cos(h)) * spread;
    }
    if (where == houseobjects::kWithPerson)
        return m_person->position() + QPointF(0.18 + spread, -0.12);
    const HouseObject* o = m_house.object(objectId);
    const int place = int(where);
    QString surface = m_surfaceOf.value(objectId);
    if (surface.isEmpty() && o && place == o->placeId)
        surface = o->surface;
    return houseobjects::restingPoint(m_house, place, surface) + QPointF(spread, 0);
}

int SimWorld::objectAt(const QPointF& p, double tolerance) const
{
    int best = 0;
    double bestDistance = std::max(0.1, tolerance);
    for (const HouseObject& o : m_house.objects) {
        const double d = dist(p, objectPoint(o.id));
        if (d <= bestDistance)
            best = o.id, bestDistance = d;
    }
    return best;
}

Hit SimWorld::objectHit(const QPointF& p, double tolerance) const
{
    Hit hit;
    if (const int id = objectAt(p, std::min(tolerance, 0.15))) {
        hit.kind = Hit::Kind::Object;
        hit.sensorId = id;
        hit.label = m_house.object(id)->name;
        return hit;
    }
    // With something in hand, a table or worktop is where it can be put down.
    bool holding = false;
    for (const HouseObject& o : m_house.objects)
        holding = holding || m_arm->where(o.id) == houseobjects::kWithPerson;
    if (!holding)
        return hit;
    if (dist(p, m_robot->position()) <= m_robot->radius()) {
        hit.kind = Hit::Kind::Surface;
        hit.placeId = int(houseobjects::kOnTray);
        hit.label = m_house.robot.name;
        return hit;
    }
    for (const HouseFurniture& f : m_house.furniture)
        if (houseobjects::isSurface(f) && inside(f, p)) {
            hit.kind = Hit::Kind::Surface;
            hit.placeId = placeForSurface(f);
            hit.label = f.name;
            return hit;
        }
    return hit;
}

int SimWorld::placeForSurface(const HouseFurniture& f) const
{
    const QPointF centre((f.x0 + f.x1) / 2, (f.y0 + f.y1) / 2);
    int best = 0;
    double bestDistance = 1e300;
    for (const HousePlace& p : m_house.places) {
        if (!p.robot || (f.roomId != 0 && p.roomId != f.roomId))
            continue;
        // Places that face this surface first, then the nearest.
        const double d =
            dist(centre, {p.x, p.y}) - (houseobjects::surfaceAt(m_house, p.id) == f.key ? 100 : 0);
        if (d < bestDistance)
            best = p.id, bestDistance = d;
    }
    return best;
}

Status SimWorld::putDownAt(const QPointF& p)
{
    int held = 0;
    for (const HouseObject& o : m_house.objects)
        if (m_arm->where(o.id) == houseobjects::kWithPerson)
            held = o.id;
    if (!held)
        return fail(ts::words::Simulation::tr("%1 is not holding anything.").arg(m_house.person.name));
    if (dist(p, m_robot->position()) <= m_robot->radius()) {
        const Status s = m_arm->putDown(held, int(houseobjects::kOnTray));
        publish();
        return s;
    }
    for (const HouseFurniture& f : m_house.furniture)
        if (houseobjects::isSurface(f) && inside(f, p)) {
            const int place = placeForSurface(f);
            if (!place)
                break;
            const Status s = m_arm->putDown(held, place);
            if (s)
                m_surfaceOf.insert(held, f.key);
            return s;
        }
    return fail(
        ts::words::Simulation::tr("Things can be put down on a table, a worktop, a desk or a shelf."));
}

} // namespace ts::sim
