#include "core/behaviour/templatespec.h"

#include "core/behaviour/actionfactory.h"
#include "core/behaviour/conditionfactory.h"
#include "core/util/plaintext.h"

#include <QJsonArray>

namespace ts {

namespace {

struct KindName
{
    TemplateSpec::Kind kind;
    const char* name;
};
constexpr KindName kKinds[] = {{TemplateSpec::Kind::Diary, "diary"},
                               {TemplateSpec::Kind::Whenever, "whenever"},
                               {TemplateSpec::Kind::State, "state"},
                               {TemplateSpec::Kind::Duration, "duration"},
                               {TemplateSpec::Kind::RemindUntil, "remind_until"}};

QJsonArray conditionsJson(const QList<ConditionPtr>& list, const HouseIndex* names)
{
    QJsonArray a;
    for (const ConditionPtr& c : list)
        a.append(c->toJson(names));
    return a;
}

QString clockText(Millis t)
{
    return housetime::formatTimeOfDay(t).left(t % kMinute == 0 ? 5 : 8);
}

} // namespace

QString templateKindName(TemplateSpec::Kind kind)
{
    for (const KindName& k : kKinds)
        if (k.kind == kind)
            return QLatin1String(k.name);
    return {};
}

std::optional<TemplateSpec::Kind> templateKindFromName(const QString& name)
{
    for (const KindName& k : kKinds)
        if (name == QLatin1String(k.name))
            return k.kind;
    return std::nullopt;
}

QJsonObject TemplateSpec::toJson(const HouseIndex* names) const
{
    QJsonObject o{{QStringLiteral("template"), templateKindName(kind)}, {QStringLiteral("name"), name}};
    QJsonArray acts;
    for (const ActionPtr& a : actions)
        acts.append(a->toJson(names));
    o.insert(QStringLiteral("actions"), acts);
    if (priority != priority::kTaught)
        o.insert(QStringLiteral("priority"), priority);
    if (!interruptible)
        o.insert(QStringLiteral("interruptible"), false);
    switch (kind) {
    case Kind::Diary:
        if (time)
            o.insert(QStringLiteral("time"), clockText(*time));
        if (!weekdays.isEmpty())
            o.insert(QStringLiteral("days"), weekdaysToJson(weekdays));
        o.insert(QStringLiteral("text"), text);
        if (repeatAfter > 0)
            o.insert(QStringLiteral("repeat_after"), durationJson(repeatAfter));
        break;
    case Kind::Whenever:
        if (trigger)
            o.insert(QStringLiteral("trigger"), trigger->toJson(names));
        if (!also.isEmpty())
            o.insert(QStringLiteral("also"), conditionsJson(also, names));
        break;
    case Kind::State:
        o.insert(QStringLiteral("conditions"), conditionsJson(conditions, names));
        break;
    case Kind::Duration:
        o.insert(QStringLiteral("conditions"), conditionsJson(conditions, names));
        o.insert(QStringLiteral("for"), durationJson(duration));
        if (every > 0)
            o.insert(QStringLiteral("again_every"), durationJson(every));
        if (!also.isEmpty())
            o.insert(QStringLiteral("also"), conditionsJson(also, names));
        break;
    case Kind::RemindUntil:
        o.insert(QStringLiteral("conditions"), conditionsJson(conditions, names));
        o.insert(QStringLiteral("every"), durationJson(every));
        o.insert(QStringLiteral("until"), conditionsJson(until, names));
        break;
    }
    return o;
}

Result<TemplateSpec> TemplateSpec::fromJson(const QJsonObject& o, const HouseIndex& house,
                                            const QString& path)
{
    const QString at = path.isEmpty() ? QString() : path + QLatin1Char('.');
    TemplateSpec s;
    const QString kindName = o.value(QStringLiteral("template")).toString();
    const auto kind = templateKindFromName(kindName);
    if (!kind)
        return fail(QStringLiteral(
                        "%1template: %2 is not a template (diary, whenever, state, duration or remind_until)")
                        .arg(at, quoted(plaintext::shown(kindName))));
    s.kind = *kind;
    s.name = o.value(QStringLiteral("name")).toString().trimmed();
    auto prio = priorityFromJson(o, at);
    if (!prio)
        return fail(prio.error());
    s.priority = *prio;
    s.interruptible = o.value(QStringLiteral("interruptible")).toBool(true);
    const ConditionFactory& cf = ConditionFactory::instance();
    auto acts = ActionFactory::instance().createList(o.value(QStringLiteral("actions")).toArray(), house,
                                                     at + QStringLiteral("actions"));
    if (!acts)
        return fail(acts.error());
    s.actions = *acts;
    auto list = [&](const QString& key) -> Result<QList<ConditionPtr>> {
        const QJsonValue v = o.value(key);
        if (!v.isUndefined() && !v.isArray())
            return fail(QStringLiteral("%1%2: must be a list of conditions").arg(at, key));
        return cf.createList(v.toArray(), house, at + key);
    };
    auto duration = [&](const QString& key, Millis& out) -> Status {
        if (!o.contains(key))
            return {};
        auto d = parseDuration(o.value(key), at + key);
        if (!d)
            return fail(d.error());
        out = *d;
        return {};
    };
    switch (s.kind) {
    case Kind::Diary: {
        if (o.contains(QStringLiteral("time"))) {
            const QString t = o.value(QStringLiteral("time")).toString();
            auto tod = housetime::parseTimeOfDay(t);
            if (!tod)
                return fail(
                    QStringLiteral("%1time: %2 is not a time of day (write it like \"17:00\" or \"5pm\")")
                        .arg(at, quoted(plaintext::shown(t))));
            s.time = *tod;
        }
        if (o.contains(QStringLiteral("days"))) {
            auto days = weekdaysFromJson(o.value(QStringLiteral("days")), at + QStringLiteral("days"));
            if (!days)
                return fail(days.error());
            s.weekdays = *days;
        }
        s.text = o.value(QStringLiteral("text")).toString(); // exactly as typed
        if (Status d = duration(QStringLiteral("repeat_after"), s.repeatAfter); !d)
            return fail(d.error());
        break;
    }
    case Kind::Whenever: {
        if (o.contains(QStringLiteral("trigger")) && !o.value(QStringLiteral("trigger")).isObject())
            return fail(
                QStringLiteral("%1trigger: must be one condition (an object with a \"kind\"), not a list or "
                               "a value")
                    .arg(at));
        if (o.value(QStringLiteral("trigger")).isObject()) {
            auto t = cf.create(o.value(QStringLiteral("trigger")).toObject(), house,
                               at + QStringLiteral("trigger"));
            if (!t)
                return fail(t.error());
            s.trigger = *t;
        }
        auto a = list(QStringLiteral("also"));
        if (!a)
            return fail(a.error());
        s.also = *a;
        break;
    }
    case Kind::State:
    case Kind::Duration:
    case Kind::RemindUntil: {
        auto c = list(QStringLiteral("conditions"));
        if (!c)
            return fail(c.error());
        s.conditions = *c;
        auto a = list(QStringLiteral("also"));
        if (!a)
            return fail(a.error());
        s.also = *a;
        auto u = list(QStringLiteral("until"));
        if (!u)
            return fail(u.error());
        s.until = *u;
        if (Status d = duration(QStringLiteral("for"), s.duration); !d)
            return fail(d.error());
        if (Status d = duration(
                s.kind == Kind::Duration ? QStringLiteral("again_every") : QStringLiteral("every"), s.every);
            !d)
            return fail(d.error());
        break;
    }
    }
    return s;
}

} // namespace ts
