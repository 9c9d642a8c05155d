#pragma once
// The registrations of the built-in action kinds (actionfactory.cpp calls each once).

namespace ts {

class ActionFactory;

void registerRobotActions(ActionFactory& f);
void registerSetAction(ActionFactory& f);
void registerWaitAction(ActionFactory& f);
void registerCarerAction(ActionFactory& f);
void registerSkillAction(ActionFactory& f);
void registerSignalActions(ActionFactory& f);
void registerPlanActions(ActionFactory& f);

} // namespace ts
