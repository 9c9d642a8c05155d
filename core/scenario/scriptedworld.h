#pragma once
// ScriptedWorld: core's house without physics, for `teachshow simulate` and tests. The person
// "teleports" to the places a script names; sitting or lying presses the pressure sensor nearest the
// place, standing up releases it; a pressed momentary sensor (the doorbell) falls back after its
// pulse. The person's room and place sensors (110, 111) follow. The robot is a ScriptedRobot.

#include "core/robot/scriptedrobot.h"
#include "core/scenario/world.h"

#include <QList>
#include <QPointF>

namespace ts {

class ScriptedWorld : public World
{
public:
    static constexpr Millis kStep = 100;

    ScriptedWorld(SensorStore& sensors, const HouseModel& house, const Clock& clock);

    Robot& robot() override { return m_robot; }
    ScriptedRobot& scriptedRobot() { return m_robot; }
    Status apply(const ScriptEvent& event) override;
    void step(Millis dt) override;
    Millis stepSize() const override { return kStep; }
    /// The next pulse to fall back or robot command to end (the person teleports: never moving).
    Millis nextChange() const override;

    QPointF personPosition() const { return m_person; }
    /// The seat or bed sensor the person is pressing, 0 when standing.
    int seatSensor() const { return m_seat; }

private:
    Status moveTo(const ScriptEvent& e);
    Status standUp();
    int seatSensorNear(const QPointF& p) const;

    SensorStore& m_sensors;
    const HouseModel& m_house;
    const Clock& m_clock;
    ScriptedRobot m_robot;
    QPointF m_person;
    int m_seat = 0;
    struct Release
    {
        int sensor;
        Millis at;
    };
    QList<Release> m_releases;
};

} // namespace ts
