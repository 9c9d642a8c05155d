#pragma once
// Draft: what the person has taught so far in the Teach Me wizard, before it is saved. It is plain
// data (copied whole for undo), holding the WHAT steps as core actions and the WHEN conditions as
// the condition's stored JSON form plus how it is timed. toSpec() turns it into the TemplateSpec
// the engine saves; fromSpec() fills it from a saved one when a behaviour is edited.
//
// How the template is chosen, so the person never has to: a diary time makes a diary reminder;
// a condition "for more than" makes a duration behaviour; "the moment it happens" makes a
// "whenever" behaviour; otherwise the conditions are states that must all hold. Consecutive
// conditions joined by "or" form one any-of group.

#include "core/behaviour/action.h"
#include "core/behaviour/templatespec.h"
#include "core/util/result.h"

#include <QCoreApplication>
#include <QJsonObject>
#include <QList>
#include <QSet>
#include <QString>

namespace ts {
class HouseIndex;
}

namespace ts::gui {

struct DraftCondition
{
    enum class Timing {
        Now,     ///< holds now ("the TV is On")
        Happens, ///< the moment it becomes so ("the doorbell rings")
        For,     ///< has held for more than `duration`; again every `every` while it holds
    };
    enum class Type { Sensor, Diary };

    Type type = Type::Sensor;
    QJsonObject json; ///< Sensor: the condition's stored form (kind, sensor, value ...)
    Timing timing = Timing::Now;
    Millis duration = 0; ///< For
    Millis every = 0;    ///< For: remind again every; 0 = once
    bool orWithPrevious = false;

    // Diary (the paper's diary template)
    Millis time = 0;        ///< time of day
    QSet<int> weekdays;     ///< empty = every day
    Millis repeatAfter = 0; ///< say it again after this long unless answered

    static DraftCondition sensor(const QJsonObject& json, Timing timing = Timing::Now, Millis duration = 0,
                                 Millis every = 0);
    static DraftCondition diary(Millis time, const QSet<int>& weekdays = {}, Millis repeatAfter = 0);
    bool operator==(const DraftCondition& o) const;
};

struct Draft
{
    Q_DECLARE_TR_FUNCTIONS(ts::gui::Draft)
public:
    int editingId = 0; ///< the user behaviour being changed; 0 = a new one
    QString name;
    QList<ActionPtr> steps;
    QList<DraftCondition> conditions;
    bool onlyWhenAsked = false; ///< no conditions: the robot learns it as a skill

    bool operator==(const Draft& o) const;
    bool hasDiary() const;

    /// The spec to save; an error in plain words when the conditions cannot be combined.
    Result<TemplateSpec> toSpec(const HouseIndex& house) const;
    /// A draft that edits `spec` (of user behaviour `id`).
    static Result<Draft> fromSpec(const TemplateSpec& spec, int id, const HouseIndex& house);

    /// A name made from the steps ("Say “Lunch is coming”"), for when the person gives none.
    QString suggestedName(const HouseIndex& house) const;
};

/// How long after a momentary sensor (the doorbell) went off "the moment it happens" still holds.
constexpr Millis kMomentaryWindow = kMinute;
/// The condition a "the moment it happens" of `json` is asked as (momentary sensors: within the window).
QJsonObject momentaryEvent(const QJsonObject& json, const HouseIndex& house);

/// Plain words for one condition as it is timed ("the TV is On for more than 30 minutes").
QString conditionText(const DraftCondition& c, const HouseIndex& house);
/// Plain words for a step ("say “Hello”").
QString stepText(const ActionPtr& a, const HouseIndex& house);
/// The text of a say step, empty for other steps.
QString sayText(const ActionPtr& a);

} // namespace ts::gui
