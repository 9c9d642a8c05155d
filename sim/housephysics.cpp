#include "sim/housephysics.h"

#include "core/house/housefile.h"

#include <algorithm>
#include <cmath>

namespace ts::sim {

namespace {

constexpr float kSeatRadius = 0.2f; // a seat cushion's pressure mat
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

b2Vec2 vec(const QPointF& p)
{
    return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}

} // namespace

HousePhysics::HousePhysics(const HouseModel& house) : m_world(std::make_unique<b2World>(b2Vec2(0.f, 0.f)))
{
    m_world->SetContactListener(this);
    b2BodyDef def; // static
    b2Body* walls = m_world->CreateBody(&def);
    ++m_staticBodies;
    for (const HouseWall& w : house.walls) {
        const QPointF d = w.to - w.from;
        const double len = std::hypot(d.x(), d.y());
        if (len < 1e-6)
            continue;
        b2PolygonShape box;
        const QPointF mid = (w.from + w.to) / 2;
        box.SetAsBox(static_cast<float>(len / 2), static_cast<float>(w.thickness / 2), vec(mid),
                     static_cast<float>(std::atan2(d.y(), d.x())));
        b2FixtureDef fd;
        fd.shape = &box;
        fd.filter.categoryBits = category::kWall;
        fd.filter.maskBits = category::kRobot | category::kPerson | category::kClutter;
        walls->CreateFixture(&fd);
    }
    for (const HouseFurniture& f : house.furniture) {
        if (!f.solid)
            continue;
        b2Body* body = m_world->CreateBody(&def);
        ++m_staticBodies;
        addStaticBox(body, f.x0, f.y0, f.x1, f.y1, category::kFurniture, category::kRobot, false, 0);
    }
    for (const HouseSensor& s : house.sensors) {
        const auto defaults = housefile::typeDefaults(s.type);
        if (!defaults || !defaults->pressedByPerson)
            continue;
        b2Body* body = m_world->CreateBody(&def);
        ++m_staticBodies;
        const HouseFurniture* f = house.furnitureByKey(s.furniture);
        if (f && f->kind == QLatin1String("bed")) {
            // The whole mattress presses the bed contact, not only its middle.
            addStaticBox(body, f->x0 + 0.1, f->y0 + 0.1, f->x1 - 0.1, f->y1 - 0.1, category::kPressure,
                         category::kPerson, true, static_cast<uintptr_t>(s.id));
        } else {
            b2CircleShape c;
            c.m_p = vec(QPointF(s.x, s.y));
            c.m_radius = kSeatRadius;
            b2FixtureDef fd;
            fd.shape = &c;
            fd.isSensor = true;
            fd.filter.categoryBits = category::kPressure;
            fd.filter.maskBits = category::kPerson;
            fd.userData.pointer = static_cast<uintptr_t>(s.id);
            body->CreateFixture(&fd);
        }
        m_pressureIds.append(s.id);
    }
    std::sort(m_pressureIds.begin(), m_pressureIds.end());
}

HousePhysics::~HousePhysics()
{
    m_world->SetContactListener(nullptr);
}

void HousePhysics::addStaticBox(b2Body* body, double x0, double y0, double x1, double y1, uint16 cat,
                                uint16 mask, bool sensor, uintptr_t tag)
{
    b2PolygonShape box;
    const QPointF c((x0 + x1) / 2, (y0 + y1) / 2);
    box.SetAsBox(static_cast<float>(std::abs(x1 - x0) / 2), static_cast<float>(std::abs(y1 - y0) / 2), vec(c),
                 0.f);
    b2FixtureDef fd;
    fd.shape = &box;
    fd.isSensor = sensor;
    fd.filter.categoryBits = cat;
    fd.filter.maskBits = mask;
    fd.userData.pointer = tag;
    body->CreateFixture(&fd);
}

b2Body* HousePhysics::createRobot(const QPointF& at, double headingRad, double radius)
{
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = vec(at);
    def.angle = static_cast<float>(headingRad);
    def.fixedRotation = true; // the base turns on command only, never from a glancing contact
    def.bullet = false;
    b2Body* body = m_world->CreateBody(&def);
    b2CircleShape c;
    c.m_radius = static_cast<float>(radius);
    b2FixtureDef fd;
    fd.shape = &c;
    fd.density = 20.f;
    fd.friction = 0.1f;
    fd.filter.categoryBits = category::kRobot;
    fd.filter.maskBits = category::kWall | category::kFurniture | category::kPerson;
    body->CreateFixture(&fd);
    return body;
}

b2Body* HousePhysics::createPerson(const QPointF& at, double radius)
{
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = vec(at);
    def.fixedRotation = true;
    b2Body* body = m_world->CreateBody(&def);
    b2CircleShape c;
    c.m_radius = static_cast<float>(radius);
    b2FixtureDef fd;
    fd.shape = &c;
    fd.density = 400.f; // the robot cannot shove a person aside
    fd.friction = 0.1f;
    fd.filter.categoryBits = category::kPerson;
    fd.filter.maskBits = category::kWall | category::kRobot | category::kPressure;
    body->CreateFixture(&fd);
    return body;
}

b2Body* HousePhysics::createClutter(const QPointF& at, double radius, const QPointF& velocity)
{
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = vec(at);
    def.linearVelocity = vec(velocity);
    b2Body* body = m_world->CreateBody(&def);
    b2CircleShape c;
    c.m_radius = static_cast<float>(radius);
    b2FixtureDef fd;
    fd.shape = &c;
    fd.density = 1.f;
    fd.restitution = 1.f;
    fd.friction = 0.f;
    fd.filter.categoryBits = category::kClutter;
    fd.filter.maskBits = category::kWall | category::kClutter;
    body->CreateFixture(&fd);
    return body;
}

void HousePhysics::step(double dt)
{
    m_world->Step(static_cast<float>(dt), kVelocityIterations, kPositionIterations);
}

int HousePhysics::pressureTag(b2Contact* contact) const
{
    b2Fixture* a = contact->GetFixtureA();
    b2Fixture* b = contact->GetFixtureB();
    b2Fixture* pad = a->GetFilterData().categoryBits == category::kPressure   ? a
                     : b->GetFilterData().categoryBits == category::kPressure ? b
                                                                              : nullptr;
    b2Fixture* other = pad == a ? b : a;
    if (!pad || other->GetFilterData().categoryBits != category::kPerson)
        return 0;
    return static_cast<int>(pad->GetUserData().pointer);
}

void HousePhysics::BeginContact(b2Contact* contact)
{
    if (const int id = pressureTag(contact))
        ++m_pressed[id];
}

void HousePhysics::EndContact(b2Contact* contact)
{
    if (const int id = pressureTag(contact))
        m_pressed[id] = std::max(0, m_pressed.value(id) - 1);
}

} // namespace ts::sim
