// "whenever X happens" (an event: once per occurrence, re-armed when X is over) and "if X and Y"
// (a state: once per time it becomes true, re-armed when it stops being true).
#include "core/behaviour/houseindex.h"
#include "core/behaviour/templates/templatekind.h"
#include "core/util/words.h"

namespace ts {

namespace {

class WheneverTemplate : public TemplateKind
{
public:
    TemplateSpec::Kind kind() const override { return TemplateSpec::Kind::Whenever; }
    QStringList problems(const TemplateSpec& s, const HouseIndex&) const override
    {
        return s.trigger ? QStringList()
                         : QStringList{words::Behaviours::tr("there is no event to react to")};
    }
    QStringList render(const TemplateSpec& s, const HouseIndex& house) const override
    {
        QString when = s.trigger ? s.trigger->text(house) : words::Behaviours::tr("(no event)");
        if (!s.also.isEmpty())
            when += words::Behaviours::tr(" while ") + tmpl::conditionsText(s.also, house);
        return {words::Behaviours::tr("Whenever %1: %2.").arg(when, tmpl::actionsText(s.actions, house)),
                words::Behaviours::tr("Once each time it happens.")};
    }
    Result<QList<Behaviour>> generate(const TemplateSpec& s, GroupBuilder& g) const override
    {
        auto out = tmpl::latchedGroup(s, QList<ConditionPtr>{s.trigger} << s.also, negation(s.trigger), g);
        if (out)
            out.value()[2].description = render(s, g.house()).join(QLatin1Char(' '));
        return out;
    }
};

class StateTemplate : public TemplateKind
{
public:
    TemplateSpec::Kind kind() const override { return TemplateSpec::Kind::State; }
    QStringList problems(const TemplateSpec& s, const HouseIndex&) const override
    {
        return s.conditions.isEmpty()
                   ? QStringList{words::Behaviours::tr("there is no condition saying when")}
                   : QStringList();
    }
    QStringList render(const TemplateSpec& s, const HouseIndex& house) const override
    {
        return {words::Behaviours::tr("If %1: %2.")
                    .arg(tmpl::conditionsText(s.conditions, house), tmpl::actionsText(s.actions, house)),
                words::Behaviours::tr("Once each time this becomes true.")};
    }
    Result<QList<Behaviour>> generate(const TemplateSpec& s, GroupBuilder& g) const override
    {
        auto out = tmpl::armedGroup(s, s.conditions, tmpl::notAll(s.conditions), g);
        if (out)
            out.value()[1].description = render(s, g.house()).join(QLatin1Char(' '));
        return out;
    }
};

} // namespace

std::unique_ptr<TemplateKind> makeWheneverTemplate()
{
    return std::make_unique<WheneverTemplate>();
}

std::unique_ptr<TemplateKind> makeStateTemplate()
{
    return std::make_unique<StateTemplate>();
}

} // namespace ts
