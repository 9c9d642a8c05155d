#include "gui/teach/draft.h"

#include "core/behaviour/actionfactory.h"
#include "core/behaviour/condition.h"
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/houseindex.h"

#include <QCoreApplication>
#include <QJsonArray>

namespace ts::gui {

namespace {

QString clock(Millis t)
{
    return housetime::formatTimeOfDay(t).left(5);
}

Result<ConditionPtr> build(const QJsonObject& json, const HouseIndex& house)
{
    return ConditionFactory::instance().create(json, house, QStringLiteral("condition"));
}

QString firstUpper(QString s)
{
    if (!s.isEmpty())
        s[0] = s[0].toUpper();
    return s;
}

} // namespace

QJsonObject momentaryEvent(const QJsonObject& json, const HouseIndex& house)
{
    // A doorbell rings for a moment; the robot needs longer than that to do something about it,
    // and a behaviour stops when its conditions end. So "the moment the doorbell rings" is asked
    // as "it rang within the last minute" (decision 8 in docs/decisions.md).
    if (!conditionjson::isSensor(json))
        return json;
    const SensorState* s = house.sensor(json.value(QStringLiteral("sensor")).toInt());
    if (!s || !s->momentary)
        return json;
    return conditionjson::within(kMomentaryWindow, json);
}

DraftCondition DraftCondition::sensor(const QJsonObject& json, Timing timing, Millis duration, Millis every)
{
    DraftCondition c;
    c.type = Type::Sensor;
    c.json = json;
    c.timing = timing;
    c.duration = timing == Timing::For ? duration : 0;
    c.every = timing == Timing::For ? every : 0;
    return c;
}

DraftCondition DraftCondition::diary(Millis time, const QSet<int>& weekdays, Millis repeatAfter)
{
    DraftCondition c;
    c.type = Type::Diary;
    c.time = time;
    c.weekdays = weekdays;
    c.repeatAfter = repeatAfter;
    return c;
}

bool DraftCondition::operator==(const DraftCondition& o) const
{
    return type == o.type && json == o.json && timing == o.timing && duration == o.duration &&
           every == o.every && orWithPrevious == o.orWithPrevious && time == o.time &&
           weekdays == o.weekdays && repeatAfter == o.repeatAfter;
}

bool Draft::operator==(const Draft& o) const
{
    if (editingId != o.editingId || name != o.name || conditions != o.conditions ||
        onlyWhenAsked != o.onlyWhenAsked || steps.size() != o.steps.size())
        return false;
    for (qsizetype i = 0; i < steps.size(); ++i)
        if (steps[i]->toJson() != o.steps[i]->toJson())
            return false;
    return true;
}

bool Draft::hasDiary() const
{
    return std::any_of(conditions.begin(), conditions.end(),
                       [](const DraftCondition& c) { return c.type == DraftCondition::Type::Diary; });
}

QString sayText(const ActionPtr& a)
{
    if (!a || a->kind() != QLatin1String("say"))
        return {};
    return a->toJson().value(QStringLiteral("text")).toString();
}

QString stepText(const ActionPtr& a, const HouseIndex& house)
{
    return a ? a->text(house) : QString();
}

QString conditionText(const DraftCondition& c, const HouseIndex& house)
{
    if (c.type == DraftCondition::Type::Diary) {
        QString s = c.weekdays.isEmpty()
                        ? Draft::tr("every day at %1").arg(clock(c.time))
                        : Draft::tr("on %1 at %2").arg(weekdaysText(c.weekdays), clock(c.time));
        if (c.repeatAfter > 0)
            s += Draft::tr(", and again after %1 if I have not answered")
                     .arg(housetime::formatDuration(c.repeatAfter));
        return s;
    }
    auto cond = build(c.json, house);
    if (!cond)
        return cond.error();
    switch (c.timing) {
    case DraftCondition::Timing::Now:
        return (*cond)->text(house);
    case DraftCondition::Timing::Happens:
        return Draft::tr("the moment %1").arg((*cond)->text(house));
    case DraftCondition::Timing::For: {
        auto held = (*cond)->heldFor(c.duration);
        QString s = held ? (*held)->text(house)
                         : Draft::tr("%1 for more than %2")
                               .arg((*cond)->text(house), housetime::formatDuration(c.duration));
        if (c.every > 0)
            s += Draft::tr(", and again every %1 while it lasts").arg(housetime::formatDuration(c.every));
        return s;
    }
    }
    return {};
}

QString Draft::suggestedName(const HouseIndex& house) const
{
    for (const ActionPtr& a : steps)
        if (const QString t = sayText(a); !t.isEmpty())
            return Draft::tr("Say: %1").arg(t.size() > 40 ? t.left(38) + QStringLiteral("…") : t);
    return steps.isEmpty() ? Draft::tr("New behaviour") : firstUpper(stepText(steps.first(), house));
}

Result<TemplateSpec> Draft::toSpec(const HouseIndex& house) const
{
    TemplateSpec spec;
    spec.name = name.trimmed().isEmpty() ? suggestedName(house) : name.trimmed();
    if (steps.isEmpty())
        return fail(Draft::tr("Teach me at least one thing to do first."));
    if (conditions.isEmpty())
        return fail(Draft::tr("Tell me when to do it, or choose “Only when I tell you”."));

    if (hasDiary()) {
        if (conditions.size() > 1)
            return fail(Draft::tr("A reminder at a time of day cannot be combined with other conditions yet. "
                                  "Remove the other conditions, or teach them as a separate behaviour."));
        qsizetype say = -1;
        for (qsizetype i = 0; i < steps.size(); ++i)
            if (!sayText(steps[i]).isEmpty())
                say = i;
        if (say < 0)
            return fail(Draft::tr("A reminder needs words to say. Go back and add a “Say something” step."));
        if (say != steps.size() - 1)
            return fail(
                Draft::tr("In a reminder I say the words last. Go back and move the “say” step to the end."));
        const DraftCondition& d = conditions.first();
        spec.kind = TemplateSpec::Kind::Diary;
        spec.time = d.time;
        spec.weekdays = d.weekdays;
        spec.repeatAfter = d.repeatAfter;
        spec.text = sayText(steps[say]);
        spec.actions = steps.mid(0, say);
        return spec;
    }

    // Group "or" conditions, then decide the template from how the groups are timed.
    struct Group
    {
        QList<ConditionPtr> of;
        DraftCondition::Timing timing = DraftCondition::Timing::Now;
        Millis duration = 0, every = 0;
    };
    QList<Group> groups;
    for (const DraftCondition& c : conditions) {
        auto cond = build(
            c.timing == DraftCondition::Timing::Happens ? momentaryEvent(c.json, house) : c.json, house);
        if (!cond)
            return fail(cond.error());
        if (groups.isEmpty() || !c.orWithPrevious)
            groups.append(Group{});
        Group& g = groups.last();
        if (c.timing != DraftCondition::Timing::Now) {
            if (g.timing != DraftCondition::Timing::Now &&
                (g.timing != c.timing || g.duration != c.duration || g.every != c.every))
                return fail(Draft::tr("Conditions joined by “or” must be timed the same way."));
            g.timing = c.timing;
            g.duration = c.duration;
            g.every = c.every;
        }
        g.of.append(*cond);
    }
    QList<ConditionPtr> now, timed;
    int happens = 0, held = 0;
    Millis duration = 0, every = 0;
    for (const Group& g : groups) {
        const ConditionPtr c = anyOf(g.of);
        if (g.timing == DraftCondition::Timing::Now) {
            now.append(c);
            continue;
        }
        if (g.timing == DraftCondition::Timing::Happens) {
            ++happens;
        } else {
            if (held > 0 && (g.duration != duration || g.every != every))
                return fail(Draft::tr("Only one length of time can be used in a behaviour. "
                                      "Give every “for more than” the same time."));
            ++held;
            duration = g.duration;
            every = g.every;
        }
        timed.append(c);
    }
    if (happens > 1)
        return fail(
            Draft::tr("Only one thing can be “the moment it happens”. The others can be “while it is so”."));
    if (happens && held)
        return fail(Draft::tr("“The moment it happens” and “for more than” cannot be used together."));

    spec.actions = steps;
    if (happens) {
        spec.kind = TemplateSpec::Kind::Whenever;
        spec.trigger = timed.first();
        spec.also = now;
    } else if (held) {
        spec.kind = TemplateSpec::Kind::Duration;
        spec.conditions = timed;
        spec.duration = duration;
        spec.every = every;
        spec.also = now;
    } else {
        spec.kind = TemplateSpec::Kind::State;
        spec.conditions = now;
    }
    return spec;
}

Result<Draft> Draft::fromSpec(const TemplateSpec& spec, int id, const HouseIndex& house)
{
    Draft d;
    d.editingId = id;
    d.name = spec.name;
    d.steps = spec.actions;
    auto add = [&d, &house](const ConditionPtr& c, DraftCondition::Timing timing, Millis duration,
                            Millis every) {
        if (!c)
            return;
        const QJsonObject json = c->toJson();
        if (conditionjson::isAny(json)) {
            const QJsonArray of = json.value(QStringLiteral("of")).toArray();
            for (qsizetype i = 0; i < of.size(); ++i) {
                DraftCondition dc = DraftCondition::sensor(of[i].toObject(), timing, duration, every);
                dc.orWithPrevious = i > 0;
                d.conditions.append(dc);
            }
            return;
        }
        QJsonObject plain = json;
        if (timing == DraftCondition::Timing::Happens && conditionjson::isWithin(json) &&
            momentaryEvent(conditionjson::inner(json), house) == json)
            plain = conditionjson::inner(json); // undo momentaryEvent()
        d.conditions.append(DraftCondition::sensor(plain, timing, duration, every));
    };
    switch (spec.kind) {
    case TemplateSpec::Kind::Diary:
        d.steps.append(makeSay(spec.text));
        d.conditions.append(DraftCondition::diary(spec.time.value_or(0), spec.weekdays, spec.repeatAfter));
        break;
    case TemplateSpec::Kind::Whenever:
        add(spec.trigger, DraftCondition::Timing::Happens, 0, 0);
        for (const ConditionPtr& c : spec.also)
            add(c, DraftCondition::Timing::Now, 0, 0);
        break;
    case TemplateSpec::Kind::State:
        for (const ConditionPtr& c : spec.conditions)
            add(c, DraftCondition::Timing::Now, 0, 0);
        break;
    case TemplateSpec::Kind::Duration:
        for (const ConditionPtr& c : spec.conditions)
            add(c, DraftCondition::Timing::For, spec.duration, spec.every);
        for (const ConditionPtr& c : spec.also)
            add(c, DraftCondition::Timing::Now, 0, 0);
        break;
    case TemplateSpec::Kind::RemindUntil:
        return fail(Draft::tr("This behaviour was written in the technical view; it can be changed there."));
    }
    return d;
}

} // namespace ts::gui
