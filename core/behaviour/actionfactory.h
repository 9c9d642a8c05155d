#pragma once
// ActionFactory: builds actions from their JSON form; each kind registers one parser
// (registerBuiltInKinds in actionfactory.cpp).

#include "core/behaviour/action.h"
#include "core/planning/planner.h"
#include "core/robot/robot.h"

#include <QHash>
#include <QJsonArray>
#include <QStringList>
#include <functional>
#include <optional>

namespace ts {

class ActionFactory
{
public:
    using Parser = std::function<Result<ActionPtr>(const QJsonObject&, bool wait, const HouseIndex&,
                                                   const QString& path)>;

    static const ActionFactory& instance();

    void registerKind(const QString& kind, Parser parser);
    QStringList kinds() const;

    Result<ActionPtr> create(const QJsonObject& json, const HouseIndex& house, const QString& path) const;
    Result<QList<ActionPtr>> createList(const QJsonArray& json, const HouseIndex& house,
                                        const QString& path) const;

private:
    QHash<QString, Parser> m_parsers;
};

} // namespace ts

namespace ts {
// Building actions in code (templates, the GUI). Place ids are locations.id; sensor ids sensors.id.
ActionPtr makeMoveTo(int place, bool wait = true);
ActionPtr makeGoToPerson(bool wait = true);
ActionPtr makeTray(bool up, bool wait = true);
ActionPtr makeSay(const QString& text, bool wait = true);
/// Sets a (semantic) sensor: the behaviour's post-condition.
ActionPtr makeSet(int sensor, double value);
/// Adds one to a sensor's value (a counter that changes every time, so "unchanged for D" restarts).
ActionPtr makeCount(int sensor);
ActionPtr makeWait(Millis d);
ActionPtr makeTellCarer(const QString& contact, const QString& message);
ActionPtr makeSkill(const QString& name, bool wait = true);
/// The robot's signals: a light colour (lightColours()), a torso gesture, a question on its screen.
ActionPtr makeLight(const QString& colour, bool wait = true);
ActionPtr makeGesture(Gesture g, bool wait = true);
ActionPtr makeAsk(const RobotQuestion& q, bool wait = true);
/// Fetch and carry through the task planner (issue 15): kind "bring" (object), "take" and "serve" (object,
/// place), "clear" (place, destination); nullptr for another kind.
ActionPtr makePlanned(const QString& kind, const HouseIndex& house, int object, int place = 0,
                      int destination = 0);

/// A planned action's task and arguments (object, place, destination as its kind takes them).
struct PlannedTask
{
    QString kind; ///< "bring", "take", "serve", "clear"
    int object = 0;
    int place = 0;
    int destination = 0;
};
/// The task of an action made by makePlanned (or read from "bring" ... JSON); nullopt for other actions.
std::optional<PlannedTask> plannedTask(const ActionPtr& a);
/// The plan a planned action would make if it started now in `house` (its domains, its sensors' values):
/// the robot's steps, or found == false with the reason a carer reads. nullopt for other actions.
std::optional<planning::PlanResult> planNow(const ActionPtr& a, const HouseIndex& house);
} // namespace ts
