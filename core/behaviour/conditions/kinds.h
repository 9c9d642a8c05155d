#pragma once
// The registrations of the built-in condition kinds, one function per file (conditionfactory.cpp
// calls each once).

namespace ts {

class ConditionFactory;

void registerSensorValueKinds(ConditionFactory& f);
void registerWhereKinds(ConditionFactory& f);
void registerHeldKind(ConditionFactory& f);
void registerWithinKind(ConditionFactory& f);
void registerTimeKinds(ConditionFactory& f);
void registerLogicKinds(ConditionFactory& f);

} // namespace ts
