#pragma once
// ActionFactory: builds actions from their JSON form; each kind registers one parser
// (registerBuiltInKinds in actionfactory.cpp).

#include "behaviour/action.h"
#include "robot/robot.h"

#include <QHash>
#include <QJsonArray>
#include <QStringList>
#include <functional>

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
ActionPtr makePlanned(const QString& kind, const HouseIndex& house, int object, int place = 0, int destination = 0);
} // namespace ts
