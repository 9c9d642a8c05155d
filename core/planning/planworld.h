#pragma once
// PlanWorld and PlanState: what the task planner knows about the house. PlanWorld is what does not change
// while a plan is made (the objects and whether the arm can grasp them, the places and their rooms, the
// sensors' names and words, the tray's size); PlanState is what the robot's actions change (where the
// robot, the person and every object are, the sensors' values). Both are plain data, made by the caller
// from the house (core/behaviour does it from its HouseIndex), so the planner depends on nothing else.
//
// Values are numbers: a place or a room is its location id, an object its sensor id; an object on the
// tray is kOnTray, one the person holds kWithPerson, and a robot that went to the person is kNearPerson.

#include <QHash>
#include <QList>
#include <QString>

namespace ts::planning {

constexpr int kOnTray = -1;
constexpr int kWithPerson = -2;
constexpr int kNearPerson = -3;

struct PlanObject
{
    int id = 0;   ///< the sensor that says where it is
    QString name; ///< "cup", as the house file names it
    bool graspable = true;
    QString shown; ///< what a person reads in a plan (the house file's label); empty: the name
};

struct PlanPlace
{
    int id = 0;
    QString name;
    int roomId = 0;    ///< the room it is in (a room: itself)
    bool robot = true; ///< the robot may be sent here
    QString shown;     ///< what a person reads in a plan (the house file's label); empty: the name
};

struct PlanSensor
{
    int id = 0;
    QString name;
    QString activeWord, inactiveWord;
    QString shown; ///< what a person reads; empty: the name
};

struct PlanWorld
{
    QList<PlanObject> objects;
    QList<PlanPlace> places;
    QList<PlanSensor> sensors;
    int trayCapacity = 2;

    /// Builds the lookups; call after filling the lists.
    void index();
    const PlanObject* object(int id) const;
    const PlanPlace* place(int id) const;
    /// By name, case-insensitive; 0 when there is none.
    int objectByName(const QString& name) const;
    int placeByName(const QString& name) const;
    int sensorByName(const QString& name) const;
    const PlanSensor* sensor(int id) const;
    /// The room of a place (itself for a room), 0 when unknown.
    int roomOf(int place) const;
    /// How a value reads in a sentence: "cup", "Kitchen worktop" (a label when given), "the tray", "you".
    QString nameOf(int value) const;

private:
    QHash<int, int> m_objectAt, m_placeAt, m_sensorAt;
    QHash<QString, int> m_objectByName, m_placeByName, m_sensorByName;
};

struct PlanState
{
    int robotPlace = 0;
    int personPlace = 0;
    int personRoom = 0;
    QHash<int, int> where;      ///< object id -> place id, kOnTray, kWithPerson (0: nowhere known)
    QHash<int, double> sensors; ///< sensor id -> value

    int placeOf(int object) const { return where.value(object, 0); }
    int onTray() const;
    bool operator==(const PlanState& o) const;
};

} // namespace ts::planning
