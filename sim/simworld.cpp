#include "sim/simworld.h"

#include "core/clock/clock.h"
#include "core/house/housefile.h"
#include "core/store/sensorstore.h"
#include "core/util/words.h"

#include <QDebug>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace ts::sim {

namespace {

constexpr double kPlaceRadius = 0.5; // "at a place": within this of its spot

double dist(const QPointF& a, const QPointF& b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

void mix(quint64& h, const void* data, size_t n)
{
    const auto* b = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) {
        h ^= b[i];
        h *= 0x100000001b3ull;
    }
}
template <typename T> void mixValue(quint64& h, T v)
{
    mix(h, &v, sizeof v);
}

} // namespace

SimWorld::SimWorld(const HouseModel& house, SensorStore& store, const Clock& clock, SimOptions options)
    : m_house(house), m_store(store), m_clock(clock), m_options(options)
{
    m_map = std::make_unique<ClearanceMap>(ClearanceMap::forHouse(house));
    m_planner = std::make_unique<PathPlanner>(*m_map);
    m_planner->setCaching(options.planCache);
    m_planner->setNaive(options.naivePlanner);
    m_physics = std::make_unique<HousePhysics>(house);
    m_person = std::make_unique<SimPerson>(*m_physics, *m_planner, house, options.seed);
    m_robot = std::make_unique<SimRobot>(*m_physics, *m_planner, house, clock, options.robot);
    m_robot->signalParts().setSensors(&store);
    m_appliances = std::make_unique<Appliances>(house, store);
    makeArm();
    m_pressure = m_physics->pressureSensors();
    for (int id : m_pressure) {
        const HouseSensor* s = house.sensor(id);
        double best = 0.3;
        for (const HousePlace& p : house.places)
            if (p.person && !p.robot && dist({p.x, p.y}, {s->x, s->y}) < best) {
                best = dist({p.x, p.y}, {s->x, s->y});
                m_seatPlace.insert(id, p.id);
            }
    }
    QList<int> driven = m_pressure;
    driven +=
        {sensorid::kRobotPlace,    sensorid::kRobotRoom,   sensorid::kTrayRaised, sensorid::kTrayFull,
         sensorid::kRobotSpeaking, sensorid::kRobotMoving, sensorid::kPersonRoom, sensorid::kPersonPlace};
    for (int id : driven)
        if (const auto v = store.value(id))
            m_published.insert(id, *v);
    // A full tray the objects do not explain is what a script or a real home said.
    if (const auto v = store.value(sensorid::kTrayFull))
        m_robot->setTrayFull(*v != 0 && m_arm->onTray().isEmpty());
    publish();
}

SimWorld::~SimWorld() = default;

Status SimWorld::apply(const ScriptEvent& e)
{
    Status result;
    auto placeTarget = [&](QPointF& to, QString& name) -> bool {
        if (e.point) {
            to = *e.point;
            return true;
        }
        const HousePlace* p = m_house.place(e.placeId);
        if (!p)
            return false;
        to = {p->x, p->y};
        name = QStringLiteral("\u201c%1\u201d").arg(p->name);
        return true;
    };
    switch (e.action) {
    case ScriptEvent::Action::Set:
    case ScriptEvent::Action::Press: {
        const double value = e.action == ScriptEvent::Action::Press ? 1.0 : e.value;
        if (m_appliances->device(e.sensorId)) {
            result = m_appliances->set(e.sensorId, value);
        } else if (m_published.contains(e.sensorId)) {
            result = fail(QStringLiteral("%1: sensor %2 follows the simulation (the person's and the robot's "
                                         "movements); use walk, sit, lie, stand or tray instead.")
                              .arg(e.source, QString::number(e.sensorId)));
        } else {
            auto r = m_store.set(e.sensorId, value);
            if (!r)
                result = fail(r.error());
        }
        break;
    }
    case ScriptEvent::Action::Walk:
    case ScriptEvent::Action::Sit:
    case ScriptEvent::Action::Lie: {
        QPointF to;
        QString name;
        if (!placeTarget(to, name)) {
            result = fail(QStringLiteral("%1: there is no place %2 in this house.")
                              .arg(e.source, QString::number(e.placeId)));
            break;
        }
        const auto then = e.action == ScriptEvent::Action::Sit   ? SimPerson::Posture::Sitting
                          : e.action == ScriptEvent::Action::Lie ? SimPerson::Posture::Lying
                                                                 : SimPerson::Posture::Standing;
        if (dist(m_person->position(), to) < 0.03 && !m_person->walking())
            m_person->settle(then);
        else
            result = m_person->walkTo(to, then, name);
        break;
    }
    case ScriptEvent::Action::Stand:
        m_person->stand();
        break;
    case ScriptEvent::Action::Tray:
        m_robot->setTrayFull(e.value != 0);
        break;
    case ScriptEvent::Action::Answer:
        if (Status s = m_robot->answer(int(e.value)); !s)
            result = fail(QStringLiteral("%1: %2").arg(e.source, s.error()));
        break;
    case ScriptEvent::Action::PickUp:
    case ScriptEvent::Action::PutDown:
        result = applyObject(e);
        break;
    }
    publish();
    return result;
}

void SimWorld::step(Millis dt)
{
    if (dt <= 0)
        return;
    m_accumulated += dt * 30;
    while (m_accumulated >= 1000) {
        tick();
        m_accumulated -= 1000;
    }
}

Millis SimWorld::nextChange() const
{
    constexpr Millis kNow = std::numeric_limits<Millis>::min();
    // Walking, or something the last step did not report yet (a command started since).
    if (m_person->walking() || !unpublished().isEmpty())
        return kNow;
    for (const b2Body* b = m_physics->world().GetBodyList(); b; b = b->GetNext())
        if (b->GetType() != b2_staticBody && b->IsAwake())
            return kNow;
    Millis next = m_robot->nextChange();
    if (const Millis pulse = m_appliances->nextExpiry())
        next = std::min(next, pulse);
    return next;
}

void SimWorld::skip(Millis dt)
{
    if (dt <= 0)
        return;
    m_accumulated += dt * 30;
    m_ticks += quint64(m_accumulated / 1000);
    m_accumulated %= 1000;
}

void SimWorld::tick()
{
    if (m_options.simulateDevices)
        m_appliances->update();
    else
        m_appliances->follow();
    if (!m_options.simulatePerson)
        followPerson();
    m_person->update(kTick);
    if (m_options.simulateRobot)
        m_robot->update(kTick, *m_person);
    else
        followRobot();
    m_arm->update();
    m_physics->step(kTick);
    publish();
    ++m_ticks;
}

void SimWorld::followPerson()
{
    // Invisible, but where the house's sensors put the person, so that "come to me" drives there.
    const HousePlace* at = m_house.place(int(m_store.value(sensorid::kPersonPlace).value_or(0)));
    if (at && dist(m_person->position(), {at->x, at->y}) > 0.03)
        m_person->dragTo({at->x, at->y});
}

void SimWorld::followRobot()
{
    const HousePlace* at = m_house.place(int(m_store.value(sensorid::kRobotPlace).value_or(0)));
    if (at && dist(m_robot->position(), {at->x, at->y}) > 0.03)
        m_robot->teleport({at->x, at->y}, m_robot->heading());
}

int SimWorld::placeNear(const QPointF& p, bool forRobot) const
{
    int best = 0;
    double bestDistance = kPlaceRadius * kPlaceRadius;
    for (const HousePlace& place : m_house.places) {
        if (forRobot ? !place.robot : !place.person)
            continue;
        const double dx = p.x() - place.x, dy = p.y() - place.y;
        const double d = dx * dx + dy * dy; // squared: this runs twice every step
        if (d <= bestDistance) {
            bestDistance = d;
            best = place.id;
        }
    }
    return best;
}

bool SimWorld::pressed(int sensorId) const
{
    const double v =
        m_options.simulatePerson ? m_published.value(sensorId, 0) : m_store.value(sensorId).value_or(0);
    return v != 0 && m_pressure.contains(sensorId);
}

void SimWorld::publish()
{
    const QList<SensorUpdate> updates = unpublished();
    for (const SensorUpdate& u : updates)
        m_published.insert(u.id, u.value);
    m_publishedSpeech = m_robot->speaking() ? m_robot->speech() : QString();
    if (updates.isEmpty())
        return;
    if (Status s = m_store.setMany(updates); !s)
        qWarning().noquote() << "simulation: could not record sensor changes:" << s.error();
}

QList<SensorUpdate> SimWorld::unpublished() const
{
    QList<SensorUpdate> updates;
    auto put = [&](int id, double v) {
        auto it = m_published.find(id);
        if (it != m_published.end() && *it == v)
            return;
        updates.append(SensorUpdate{id, v, std::nullopt});
    };
    if (m_options.simulatePerson) {
        const auto posture = m_person->posture();
        const bool resting = posture == SimPerson::Posture::Sitting || posture == SimPerson::Posture::Lying;
        for (int id : m_pressure)
            put(id, resting && m_physics->personOn(id) ? 1 : 0);
        const QPointF pp = m_person->position();
        put(sensorid::kPersonRoom, m_house.roomAt(pp));
        put(sensorid::kPersonPlace, placeNear(pp, false));
    }
    if (!m_options.simulateRobot) // a real robot's sensors are its own
        return updates;
    // The robot is "at" a place once it stands there, not while it drives past one on its way.
    const QPointF rp = m_robot->position();
    const HousePlace* arrived = m_house.place(m_robot->arrivedAt());
    const int robotPlace = m_robot->moving() ? 0
                           : arrived && dist(rp, {arrived->x, arrived->y}) <= kPlaceRadius
                               ? arrived->id
                               : placeNear(rp, true);
    put(sensorid::kRobotPlace, robotPlace);
    put(sensorid::kRobotRoom, m_house.roomAt(rp));
    put(sensorid::kTrayRaised, m_robot->trayRaised() ? 1 : 0);
    put(sensorid::kTrayFull, m_robot->trayFull() ? 1 : 0);
    put(sensorid::kRobotMoving, m_robot->moving() ? 1 : 0);
    const bool speaking = m_robot->speaking();
    if (speaking && m_robot->speech() != m_publishedSpeech)
        updates.append(SensorUpdate{sensorid::kRobotSpeaking, 1, m_robot->speech()});
    else if (!speaking)
        put(sensorid::kRobotSpeaking, 0);
    return updates;
}

Hit SimWorld::hitTest(const QPointF& p, double tolerance) const
{
    Hit hit = objectHit(p, tolerance);
    // A thing's own spot wins over an object that lies near it (the cup beside the cupboard door).
    if (hit.kind == Hit::Kind::Object) {
        const int device = m_appliances->deviceAt(p, tolerance);
        const Device* d = device ? m_appliances->device(device) : nullptr;
        if (!d || dist(p, objectPoint(hit.sensorId)) <= dist(p, d->at))
            return hit;
        hit = Hit{};
    } else if (hit.kind != Hit::Kind::Nothing) {
        return hit;
    }
    if (dist(p, m_robot->position()) <= m_robot->radius()) {
        hit.kind = Hit::Kind::Robot;
        hit.label = m_house.robot.name;
        return hit;
    }
    if (dist(p, m_person->position()) <= m_person->radius()) {
        hit.kind = Hit::Kind::Person;
        hit.label = m_house.person.name;
        return hit;
    }
    if (const int id = m_appliances->deviceAt(p, tolerance)) {
        hit.kind = Hit::Kind::Device;
        hit.sensorId = id;
        const SensorState* s = m_store.find(id);
        hit.label = s ? QStringLiteral("%1 (%2)").arg(m_house.sensorLabel(id), s->valueWord())
                      : m_house.sensorLabel(id);
        return hit;
    }
    for (int id : m_pressure) {
        const HouseSensor* s = m_house.sensor(id);
        const HouseFurniture* f = m_house.furnitureByKey(s->furniture);
        const bool onBed = f && f->kind == QLatin1String("bed") && p.x() >= std::min(f->x0, f->x1) &&
                           p.x() <= std::max(f->x0, f->x1) && p.y() >= std::min(f->y0, f->y1) &&
                           p.y() <= std::max(f->y0, f->y1);
        if (onBed || dist(p, {s->x, s->y}) <= 0.25) {
            hit.kind = Hit::Kind::Seat;
            hit.sensorId = id;
            hit.placeId = m_seatPlace.value(id, 0);
            hit.label = m_house.sensorLabel(id);
            return hit;
        }
    }
    // Anywhere on a sofa or a chair: its nearest seat (a cushion is smaller than a finger).
    double nearest = 1e9;
    for (int id : m_pressure) {
        const HouseSensor* s = m_house.sensor(id);
        const HouseFurniture* f = m_house.furnitureByKey(s->furniture);
        if (!f || (f->kind != QLatin1String("sofa") && f->kind != QLatin1String("chair")))
            continue;
        const QRectF r = QRectF(QPointF(f->x0, f->y0), QPointF(f->x1, f->y1)).normalized();
        if (r.contains(p) && dist(p, {s->x, s->y}) < nearest) {
            nearest = dist(p, {s->x, s->y});
            hit.kind = Hit::Kind::Seat;
            hit.sensorId = id;
            hit.placeId = m_seatPlace.value(id, 0);
            hit.label = m_house.sensorLabel(id);
        }
    }
    return hit;
}

Status SimWorld::toggle(int sensorId)
{
    if (!m_options.simulateDevices)
        return fail(
            ts::words::Simulation::tr("This is the real house: I only show its things. Switch the "
                                      "%1 itself.")
                .arg(m_house.sensor(sensorId) ? m_house.sensor(sensorId)->name : QString::number(sensorId)));
    Status s = m_appliances->toggle(sensorId);
    publish();
    return s;
}

Status SimWorld::click(const QPointF& p, double tolerance)
{
    const Hit hit = hitTest(p, tolerance);
    switch (hit.kind) {
    case Hit::Kind::Device:
        return toggle(hit.sensorId);
    case Hit::Kind::Seat: {
        if (!m_options.simulatePerson)
            return fail(ts::words::Simulation::tr("This is the real house: the person is not simulated, so I "
                                                  "cannot sit them down."));
        const HouseSensor* s = m_house.sensor(hit.sensorId);
        const HouseFurniture* f = m_house.furnitureByKey(s->furniture);
        const auto then =
            f && f->kind == QLatin1String("bed") ? SimPerson::Posture::Lying : SimPerson::Posture::Sitting;
        const HousePlace* place = m_house.place(hit.placeId);
        const QPointF to = place ? QPointF(place->x, place->y) : QPointF(s->x, s->y);
        Status st = dist(m_person->position(), to) < 0.03
                        ? Status{}
                        : m_person->walkTo(to, then, m_house.sensorLabel(s->id));
        if (st && dist(m_person->position(), to) < 0.03)
            m_person->settle(then);
        return st;
    }
    case Hit::Kind::Object: {
        Status s = m_arm->pickUp(hit.sensorId);
        m_surfaceOf.remove(hit.sensorId);
        publish();
        return s;
    }
    case Hit::Kind::Surface:
        return putDownAt(p);
    default:
        return fail(ts::words::Simulation::tr("There is nothing to switch there."));
    }
}

Status SimWorld::walkPersonTo(const QPointF& p)
{
    if (!m_options.simulatePerson)
        return fail(ts::words::Simulation::tr("This is the real house: the person is not simulated, so I "
                                              "cannot walk them."));
    return m_person->walkTo(p);
}

bool SimWorld::dragPerson(const QPointF& p)
{
    if (!m_options.simulatePerson)
        return false;
    const bool moved = m_person->dragTo(p);
    publish();
    return moved;
}

void SimWorld::dropPerson()
{
    // Let go over a seat or the bed: they sit or lie down there, as the user meant.
    for (int id : m_pressure) {
        const HouseSensor* s = m_house.sensor(id);
        const HouseFurniture* f = m_house.furnitureByKey(s->furniture);
        const bool bed = f && f->kind == QLatin1String("bed");
        const QPointF at = m_person->position();
        const bool onBed = bed && at.x() >= std::min(f->x0, f->x1) && at.x() <= std::max(f->x0, f->x1) &&
                           at.y() >= std::min(f->y0, f->y1) && at.y() <= std::max(f->y0, f->y1);
        if (onBed || (!bed && dist(at, {s->x, s->y}) <= 0.25)) {
            const HousePlace* place = m_house.place(m_seatPlace.value(id, 0));
            if (!bed)
                m_person->dragTo(place ? QPointF(place->x, place->y) : QPointF(s->x, s->y));
            m_person->settle(bed ? SimPerson::Posture::Lying : SimPerson::Posture::Sitting);
            break;
        }
    }
    publish();
}

quint64 SimWorld::stateHash() const
{
    quint64 h = 0xcbf29ce484222325ull;
    mixValue(h, m_ticks);
    const b2Body* bodies[] = {m_robot->body(), m_person->body()};
    for (const b2Body* b : bodies) {
        const b2Vec2 p = b->GetPosition(), v = b->GetLinearVelocity();
        mixValue(h, p.x);
        mixValue(h, p.y);
        mixValue(h, b->GetAngle());
        mixValue(h, v.x);
        mixValue(h, v.y);
    }
    mixValue(h, static_cast<int>(m_person->posture()));
    mixValue(h, m_robot->trayLevel());
    QList<int> ids = m_published.keys();
    std::sort(ids.begin(), ids.end());
    for (int id : ids) {
        mixValue(h, id);
        mixValue(h, m_published.value(id));
    }
    for (double v : m_appliances->values())
        mixValue(h, v);
    for (const HouseObject& o : m_house.objects)
        mixValue(h, m_arm->where(o.id));
    return h;
}

} // namespace ts::sim
