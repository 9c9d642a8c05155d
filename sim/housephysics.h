#pragma once
// HousePhysics: the Box2D world of a house. Walls and solid furniture are static bodies; seat and
// bed pressure sensors are sensor fixtures that only the person's body touches; the robot and the
// person are dynamic round bodies. A contact listener counts, per pressure sensor, whether the
// person's body overlaps it. Collision filtering keeps the person out of walls but lets them step
// onto seats and the bed (they are moved there by plans, not pushed), and keeps the robot out of
// walls, solid furniture and the person.

#include "core/house/housemodel.h"

#include <QHash>
#include <QPointF>
#include <box2d/box2d.h>
#include <memory>

namespace ts::sim {

namespace category {
constexpr uint16 kWall = 0x0001;
constexpr uint16 kFurniture = 0x0002;
constexpr uint16 kRobot = 0x0004;
constexpr uint16 kPerson = 0x0008;
constexpr uint16 kPressure = 0x0010;
constexpr uint16 kClutter = 0x0020; ///< extra bodies for benchmarks: bounce off walls only
} // namespace category

class HousePhysics : public b2ContactListener
{
public:
    explicit HousePhysics(const HouseModel& house);
    ~HousePhysics() override;
    HousePhysics(const HousePhysics&) = delete;
    HousePhysics& operator=(const HousePhysics&) = delete;

    b2World& world() { return *m_world; }
    const b2World& world() const { return *m_world; }

    b2Body* createRobot(const QPointF& at, double headingRad, double radius);
    b2Body* createPerson(const QPointF& at, double radius);
    /// A free round body that bounces between the walls (benchmarks: cost per body).
    b2Body* createClutter(const QPointF& at, double radius, const QPointF& velocity);

    void step(double dt);

    /// Whether the person's body overlaps the pressure sensor's fixture.
    bool personOn(int sensorId) const { return m_pressed.value(sensorId, 0) > 0; }
    QList<int> pressureSensors() const { return m_pressureIds; }
    int staticBodyCount() const { return m_staticBodies; }

    void BeginContact(b2Contact* contact) override;
    void EndContact(b2Contact* contact) override;

private:
    void addStaticBox(b2Body* body, double x0, double y0, double x1, double y1, uint16 cat, uint16 mask,
                      bool sensor, uintptr_t tag);
    int pressureTag(b2Contact* contact) const;

    std::unique_ptr<b2World> m_world;
    QHash<int, int> m_pressed; // sensor id -> overlapping person fixtures
    QList<int> m_pressureIds;
    int m_staticBodies = 0;
};

} // namespace ts::sim
