// "X for more than D, then again every R while still X" and "remind every R until C".
#include "core/behaviour/houseindex.h"
#include "core/behaviour/templates/templatekind.h"
#include "core/util/words.h"

namespace ts {

namespace {

class DurationTemplate : public TemplateKind
{
public:
    TemplateSpec::Kind kind() const override { return TemplateSpec::Kind::Duration; }
    QStringList problems(const TemplateSpec& s, const HouseIndex&) const override
    {
        QStringList p;
        if (s.conditions.isEmpty())
            p << words::Behaviours::tr("there is no condition saying what must last");
        if (s.duration <= 0)
            p << words::Behaviours::tr("how long it must last is missing");
        else if (s.duration > kMaxDuration)
            p << words::Behaviours::tr("how long it must last can be at most a year");
        if (s.every < 0)
            p << words::Behaviours::tr("how often to repeat cannot be negative");
        else if (s.every > kMaxDuration)
            p << words::Behaviours::tr("how often to repeat can be at most once a year");
        for (const ConditionPtr& c : s.conditions)
            if (auto t = c->heldFor(s.duration > 0 ? s.duration : kMinute); !t)
                p << t.error();
        return p;
    }
    QStringList render(const TemplateSpec& s, const HouseIndex& house) const override
    {
        QString when =
            words::Behaviours::tr("%1 for more than %2")
                .arg(tmpl::conditionsText(s.conditions, house), housetime::formatDuration(s.duration));
        if (!s.also.isEmpty())
            when += words::Behaviours::tr(", and ") + tmpl::conditionsText(s.also, house);
        QStringList out{words::Behaviours::tr("When %1: %2.").arg(when, tmpl::actionsText(s.actions, house))};
        out << (s.every > 0 ? words::Behaviours::tr("Again every %1 while it is still so.")
                                  .arg(housetime::formatDuration(s.every))
                            : words::Behaviours::tr("Once each time."));
        return out;
    }
    Result<QList<Behaviour>> generate(const TemplateSpec& s, GroupBuilder& g) const override
    {
        QList<ConditionPtr> timed;
        for (const ConditionPtr& c : s.conditions) {
            auto t = c->heldFor(s.duration);
            if (!t)
                return fail(t.error());
            timed << *t;
        }
        auto out = tmpl::repeatGroup(s, timed + s.also, s.conditions + s.also, s.every,
                                     {tmpl::notAll(s.conditions)}, g);
        if (out)
            out.value()[1].description = render(s, g.house()).join(QLatin1Char(' '));
        return out;
    }
};

class RemindUntilTemplate : public TemplateKind
{
public:
    TemplateSpec::Kind kind() const override { return TemplateSpec::Kind::RemindUntil; }
    QStringList problems(const TemplateSpec& s, const HouseIndex&) const override
    {
        QStringList p;
        if (s.conditions.isEmpty())
            p << words::Behaviours::tr("there is no condition saying when to start reminding");
        if (s.until.isEmpty())
            p << words::Behaviours::tr("there is no condition saying when to stop reminding");
        if (s.every <= 0)
            p << words::Behaviours::tr("how often to remind is missing");
        else if (s.every > kMaxDuration)
            p << words::Behaviours::tr("how often to remind can be at most once a year");
        return p;
    }
    QStringList render(const TemplateSpec& s, const HouseIndex& house) const override
    {
        return {words::Behaviours::tr("When %1: %2.")
                    .arg(tmpl::conditionsText(s.conditions, house), tmpl::actionsText(s.actions, house)),
                words::Behaviours::tr("Again every %1 until %2.")
                    .arg(housetime::formatDuration(s.every), tmpl::conditionsText(s.until, house))};
    }
    Result<QList<Behaviour>> generate(const TemplateSpec& s, GroupBuilder& g) const override
    {
        const ConditionPtr notDone = tmpl::notAll(s.until);
        QList<ConditionPtr> first = s.conditions;
        first << notDone;
        auto out = tmpl::repeatGroup(s, first, {notDone}, s.every, s.until, g);
        if (out)
            out.value()[1].description = render(s, g.house()).join(QLatin1Char(' '));
        return out;
    }
};

} // namespace

std::unique_ptr<TemplateKind> makeDurationTemplate()
{
    return std::make_unique<DurationTemplate>();
}

std::unique_ptr<TemplateKind> makeRemindUntilTemplate()
{
    return std::make_unique<RemindUntilTemplate>();
}

} // namespace ts
