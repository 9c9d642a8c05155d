#pragma once
// TemplateKind: one teaching template (paper III-C1). It checks a spec in plain words, renders it as
// sentences, and generates its group: semantic sensors (through the GroupBuilder, inside the
// caller's transaction) and behaviours. Every generated group fires once per occasion and re-arms
// with a reset behaviour of priority 80. Adding a template: one new file and one line in templates.cpp.

#include "core/behaviour/behaviour.h"
#include "core/behaviour/templatespec.h"

#include <QStringList>

namespace ts {

class HouseIndex;

class GroupBuilder
{
public:
    virtual ~GroupBuilder() = default;
    /// Makes a semantic sensor for the group now; `counter` sensors count reminders (no on/off words).
    virtual Result<int> semantic(const QString& name, double initial, bool counter) = 0;
    virtual const HouseIndex& house() const = 0;
    virtual Millis now() const = 0;
};

class TemplateKind
{
public:
    virtual ~TemplateKind() = default;
    virtual TemplateSpec::Kind kind() const = 0;
    /// What stops the spec from being saved, beyond what every template checks.
    virtual QStringList problems(const TemplateSpec& spec, const HouseIndex& house) const = 0;
    virtual QStringList render(const TemplateSpec& spec, const HouseIndex& house) const = 0;
    virtual Result<QList<Behaviour>> generate(const TemplateSpec& spec, GroupBuilder& builder) const = 0;
};

/// The template for a kind (never null for a valid kind).
const TemplateKind* templateKind(TemplateSpec::Kind kind);

namespace tmpl {
/// A condition from its JSON form with ids (generated forms are known to be valid).
ConditionPtr make(const QJsonObject& json, const HouseIndex& house);
ConditionPtr semanticIs(int sensor, double v, const HouseIndex& house);
/// The counter sensor has not changed (and is not 0) for more than d.
ConditionPtr unchangedFor(int sensor, Millis d, const HouseIndex& house);
/// NOT (all of list): an any-of group of the negations.
ConditionPtr notAll(const QList<ConditionPtr>& list);
/// "go to the Hall Entrance and say “Hello”".
QString actionsText(const QList<ActionPtr>& actions, const HouseIndex& house);
QString conditionsText(const QList<ConditionPtr>& list, const HouseIndex& house);
Behaviour behaviour(const TemplateSpec& spec, const QString& name, int priority);
QString capitalised(const QString& s);
} // namespace tmpl

} // namespace ts

namespace ts::tmpl {
/// Once per occasion: an "armed" sensor; X fires when `fire` all hold and it is armed (then disarms);
/// X-reset (80) re-arms when `rearm` holds. Armed starts true unless `fire` holds already.
Result<QList<Behaviour>> armedGroup(const TemplateSpec& spec, const QList<ConditionPtr>& fire,
                                    const ConditionPtr& rearm, GroupBuilder& g);
/// An event, latched: X-noticed (80) sees `fire` hold while armed, disarms and sets "happened";
/// X runs on "happened" alone and clears it when done, so it finishes even when the event was
/// over in a moment (a two-second doorbell ring); X-reset (80) re-arms when `rearm` holds.
Result<QList<Behaviour>> latchedGroup(const TemplateSpec& spec, const QList<ConditionPtr>& fire,
                                      const ConditionPtr& rearm, GroupBuilder& g);
/// A first reminder and repeats: a counter sensor (times reminded). X fires when `first` hold and
/// the count is 0; X-again when `again` hold and the count has not changed for `every`; both count
/// one more. X-reset (80) sets the count to 0 when all of `reset` hold.
Result<QList<Behaviour>> repeatGroup(const TemplateSpec& spec, const QList<ConditionPtr>& first,
                                     const QList<ConditionPtr>& again, Millis every,
                                     const QList<ConditionPtr>& reset, GroupBuilder& g);
} // namespace ts::tmpl
