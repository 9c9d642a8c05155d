#pragma once
// SimWorld: the simulated robot house. It owns the Box2D world (walls, furniture, pressure pads),
// the robot, the person and the appliances, advances them in fixed steps of 1/30 s of house time,
// and reports every change (appliances, pressure, where the robot and the person are, tray, speech,
// movement) to the sensor store at the clock's time. It is the scenario World the engine's
// `teachshow simulate` runs against, and what the window shows and clicks on.
//
// Determinism: nothing here reads the wall clock or an unseeded random source, and drawing only reads
// state, so the same house, script and seed give the same trajectory (stateHash() proves it).

#include "core/scenario/world.h"
#include "sim/appliances.h"
#include "sim/clearancemap.h"
#include "sim/housephysics.h"
#include "sim/pathplanner.h"
#include "sim/simperson.h"
#include "sim/simrobot.h"

#include <QHash>
#include <memory>

namespace ts {
class Clock;
class SensorStore;
struct SensorUpdate;
} // namespace ts

namespace ts::sim {

struct SimOptions
{
    quint64 seed = 1;
    bool planCache = true;     ///< reuse plans between the same cells (benchmarks turn it off)
    bool naivePlanner = false; ///< benchmarks' baseline: no precomputed clearance map
    RobotConfig robot;
    /// False in a real home (docs/mqtt.md): the person is not simulated, not drawn, and the seats, bed and
    /// the person's room and place come from the house's own sensors.
    bool simulatePerson = true;
    /// False in a real home: the things' states are the house's own sensors, shown and never written
    /// (a click on one is refused in words), and a momentary one falls back when its sensor says so.
    bool simulateDevices = true;
    /// False with a real robot (--robot mqtt): the drawn robot stands where the robot's place sensor
    /// says, and its own sensors (place, room, tray, speech) are the real robot's, never written here.
    bool simulateRobot = true;
};

/// What is at a point of the house (for clicks and tool tips).
struct Hit
{
    enum class Kind { Nothing, Device, Seat, Person, Robot, Object, Surface };
    Kind kind = Kind::Nothing;
    int sensorId = 0; ///< Device: its sensor; Seat: the pressure sensor; Object: the object's sensor
    int placeId = 0;  ///< Seat: the place of that seat or bed, if any; Surface: where a thing put there lies
    QString label;    ///< "Kettle (Off)", "Sofa Seatplace 1", "Resident"
};

class SimWorld : public World
{
public:
    SimWorld(const HouseModel& house, SensorStore& store, const Clock& clock, SimOptions options = {});
    ~SimWorld() override;

    // World
    Robot& robot() override { return *m_robot; }
    Status apply(const ScriptEvent& event) override;
    void step(Millis dt) override;
    Millis stepSize() const override { return 33; }
    /// At rest (every body asleep in Box2D, nobody walking, the robot not driving, the tray still): the
    /// end of the robot's speech or of a momentary device's pulse, else kNever.
    Millis nextChange() const override;
    /// At rest a fixed step changes nothing: counts the steps dt holds, as step(dt) would.
    void skip(Millis dt) override;

    /// One fixed step of 1/30 s (the clock is not touched).
    void tick();
    quint64 ticks() const { return m_ticks; }
    static constexpr double kTick = 1.0 / 30.0;

    /// What is at p (world metres), looking `tolerance` metres around it.
    Hit hitTest(const QPointF& p, double tolerance = 0.15) const;
    /// Acts on what is at p: toggles a device, has the person sit on the seat / lie on the bed, pick up
    /// an object (also from the robot's tray) or put the one they hold on the surface clicked.
    Status click(const QPointF& p, double tolerance = 0.15);
    /// Switches a device over (or presses a momentary one), as a click on its picture does.
    Status toggle(int sensorId);
    /// Sends the person walking to p (a click on the floor).
    Status walkPersonTo(const QPointF& p);
    /// The user drags the person: moved to p at once (false, and not moved, inside a wall).
    bool dragPerson(const QPointF& p);
    /// The user lets go: over a seat the person sits down on it, over the bed they lie down.
    void dropPerson();

    const HouseModel& house() const { return m_house; }
    const SensorStore& store() const { return m_store; }
    const Clock& clock() const { return m_clock; }
    SimRobot& simRobot() { return *m_robot; }
    const SimRobot& simRobot() const { return *m_robot; }
    SimPerson& person() { return *m_person; }
    const SimPerson& person() const { return *m_person; }
    Appliances& appliances() { return *m_appliances; }
    const Appliances& appliances() const { return *m_appliances; }
    HousePhysics& physics() { return *m_physics; }
    PathPlanner& planner() { return *m_planner; }
    const ClearanceMap& map() const { return *m_map; }

    /// Whether the pressure sensor is pressed now (the person sits or lies on it).
    bool pressed(int sensorId) const;
    const SimOptions& options() const { return m_options; }
    /// The named place nearest to p within 0.5 m that the robot (or the person) can be at; 0 if none.
    int placeNear(const QPointF& p, bool forRobot) const;
    /// The arm and tray for objects (simobjects.cpp): the robot's grasp, put, offer and receive.
    Manipulator& arm() { return *m_arm; }
    const Manipulator& arm() const { return *m_arm; }
    /// Where an object is drawn now: on its surface, on the robot's tray or in the person's hands.
    QPointF objectPoint(int objectId) const;
    /// The object under p (within `tolerance`), 0 when none.
    int objectAt(const QPointF& p, double tolerance = 0.15) const;
    /// The person puts the object they hold down on the surface at p (a table, the worktop ...).
    Status putDownAt(const QPointF& p);
    /// A hash of the physical state and every sensor the simulation drives.
    quint64 stateHash() const;

private:
    void publish();
    void makeArm();
    Status applyObject(const ScriptEvent& e);
    Hit objectHit(const QPointF& p, double tolerance) const;
    /// The place a thing put on surface `key` lies at (the robot place nearest it in its room).
    int placeForSurface(const HouseFurniture& f) const;
    /// What publish() would tell the store now.
    QList<SensorUpdate> unpublished() const;
    void followPerson(); ///< a real home: the unseen person stands where the house's sensors say
    void followRobot();  ///< a real robot: drawn at the place its sensor says

    const HouseModel& m_house;
    SensorStore& m_store;
    const Clock& m_clock;
    SimOptions m_options;
    std::unique_ptr<ClearanceMap> m_map;
    std::unique_ptr<PathPlanner> m_planner;
    std::unique_ptr<HousePhysics> m_physics;
    std::unique_ptr<SimPerson> m_person;
    std::unique_ptr<SimRobot> m_robot;
    std::unique_ptr<Appliances> m_appliances;
    std::unique_ptr<Manipulator> m_arm;
    QHash<int, QString> m_surfaceOf; // object -> surface it was put on by a click (drawing only)
    QList<int> m_pressure;           // pressure sensor ids
    QHash<int, int> m_seatPlace;     // pressure sensor -> place at it
    QHash<int, double> m_published;  // what we last told the store, per sensor we drive
    QString m_publishedSpeech;
    qint64 m_accumulated = 0; // house time not yet stepped, in ms * 30
    quint64 m_ticks = 0;
};

} // namespace ts::sim
