#pragma once
// Explainer: "why didn't it do it?" (paper III-B1, the robot's memory). For a behaviour the person
// taught and a moment T in house time, it rebuilds the sensors as they were at T from the sensor log
// (value, time of the last change, last active value) and judges each precondition there, timed ones
// ("for more than", "within the last") at T and not now. It answers per condition with its sentence
// and whether it held, and a one-line verdict:
//   "At 12:00 it did not run because: the person was not in the Living Room."
// The template's own bookkeeping (its "armed", "happened" and counter sensors) is told in plain words
// ("it had already done it for this occasion"), never by the sensors' names.

#include "core/behaviour/behaviour.h"

#include <QList>
#include <QString>

namespace ts {

class BehaviourService;
class HouseIndex;
class SensorStore;

struct ConditionCheck
{
    QString text; ///< "the person is in the Living Room"
    bool held = false;
    bool bookkeeping = false; ///< the template's own memory, told in plain words
};

struct Explanation
{
    Millis at = 0;
    QString behaviourName;
    QList<ConditionCheck> checks;
    bool allHeld = false;
    QString verdict;
};

class Explainer
{
public:
    Explainer(BehaviourService& service, const SensorStore& sensors, const HouseIndex& house);

    /// Why user behaviour `userBehaviourId` did (or did not) run at house time `at`.
    Result<Explanation> explain(int userBehaviourId, Millis at) const;
    /// The same for any behaviour; conditions reading only `ownSensors` count as bookkeeping.
    Result<Explanation> explainBehaviour(const Behaviour& b, Millis at,
                                         const QList<int>& ownSensors = {}) const;
    /// Whether each condition held at house time `at`, judged on the sensors as the log has them then.
    Result<QList<bool>> heldAt(const QList<ConditionPtr>& conditions, Millis at) const;

    /// "the TV is On" -> "the TV was not On" (for the verdict).
    static QString notHeldSentence(const QString& text);

private:
    BehaviourService& m_service;
    const SensorStore& m_sensors;
    const HouseIndex& m_house;
};

} // namespace ts
