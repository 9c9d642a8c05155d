#pragma once
// TemplateSpec: a behaviour as the person taught it (paper III-C1), before it becomes behaviours.
// One struct serves every template; each kind reads the fields it needs:
//
//  Diary        time, weekdays, text, repeatAfter, actions  (the paper's diary template)
//  Whenever     trigger, also, actions                      ("whenever X happens": once per occurrence)
//  State        conditions, actions                         ("if X and Y": once per time it becomes true)
//  Duration     conditions, duration, every, also, actions  ("X for more than D, again every R while X")
//  RemindUntil  conditions, every, until, actions           ("remind every R until C")
//
// Its JSON form is the "user behaviour" of docs/behaviour-format.md and is stored as it is.

#include "core/behaviour/action.h"
#include "core/behaviour/behaviour.h"
#include "core/behaviour/condition.h"

#include <QJsonObject>
#include <QList>
#include <QSet>
#include <QString>
#include <optional>

namespace ts {

struct TemplateSpec
{
    enum class Kind { Diary, Whenever, State, Duration, RemindUntil };
    Kind kind = Kind::Diary;
    QString name;             ///< what the person calls it ("Medicine at noon")
    QList<ActionPtr> actions; ///< what the robot does (Diary: the other actions, before the text)
    int priority = priority::kTaught;
    bool interruptible = true;

    // Diary
    std::optional<Millis> time; ///< time of day
    QSet<int> weekdays;         ///< 1 = Monday ... 7 = Sunday; empty = every day
    QString text;               ///< what the robot says
    Millis repeatAfter = 0;     ///< say it again after this long unless answered; 0 = never

    // Whenever
    ConditionPtr trigger;     ///< the event
    QList<ConditionPtr> also; ///< further conditions at the moment of the event / not timed (Duration)

    // State, Duration, RemindUntil
    QList<ConditionPtr> conditions;
    Millis duration = 0;       ///< Duration: how long the conditions must have held
    Millis every = 0;          ///< Duration, RemindUntil: repeat interval (Duration: 0 = once)
    QList<ConditionPtr> until; ///< RemindUntil: stop reminding when all of these hold

    QJsonObject toJson(const HouseIndex* names = nullptr) const;
    /// Reads the JSON form; errors name the field: "trigger.sensor: there is no sensor called “Micro”".
    static Result<TemplateSpec> fromJson(const QJsonObject& json, const HouseIndex& house,
                                         const QString& path = {});
};

QString templateKindName(TemplateSpec::Kind kind);
std::optional<TemplateSpec::Kind> templateKindFromName(const QString& name);

} // namespace ts
