#include "core/behaviour/actionfactory.h"
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/houseindex.h"
#include "core/behaviour/templates/templatekind.h"
#include "core/util/words.h"

#include <memory>
#include <vector>

namespace ts {

std::unique_ptr<TemplateKind> makeDiaryTemplate();
std::unique_ptr<TemplateKind> makeWheneverTemplate();
std::unique_ptr<TemplateKind> makeStateTemplate();
std::unique_ptr<TemplateKind> makeDurationTemplate();
std::unique_ptr<TemplateKind> makeRemindUntilTemplate();

const TemplateKind* templateKind(TemplateSpec::Kind kind)
{
    static const std::vector<std::unique_ptr<TemplateKind>> all = [] {
        std::vector<std::unique_ptr<TemplateKind>> v;
        v.push_back(makeDiaryTemplate());
        v.push_back(makeWheneverTemplate());
        v.push_back(makeStateTemplate());
        v.push_back(makeDurationTemplate());
        v.push_back(makeRemindUntilTemplate());
        return v;
    }();
    for (const auto& t : all)
        if (t->kind() == kind)
            return t.get();
    return nullptr;
}

namespace tmpl {

ConditionPtr make(const QJsonObject& json, const HouseIndex& house)
{
    auto c = ConditionFactory::instance().create(json, house, QStringLiteral("generated"));
    Q_ASSERT(c.ok());
    return c.ok() ? *c : ConditionPtr();
}

ConditionPtr semanticIs(int sensor, double v, const HouseIndex& house)
{
    return make(conditionjson::semantic(sensor, v), house);
}

ConditionPtr unchangedFor(int sensor, Millis d, const HouseIndex& house)
{
    return make(conditionjson::held(d, conditionjson::semanticNot(sensor, 0)), house);
}

ConditionPtr notAll(const QList<ConditionPtr>& list)
{
    QList<ConditionPtr> negated;
    for (const ConditionPtr& c : list)
        negated << negation(c);
    return anyOf(negated);
}

static QString joinAnd(QStringList parts)
{
    if (parts.size() <= 1)
        return parts.join(QString());
    const QString last = parts.takeLast();
    return parts.join(QStringLiteral(", ")) + words::Behaviours::tr(" and ") + last;
}

QString actionsText(const QList<ActionPtr>& actions, const HouseIndex& house)
{
    QStringList parts;
    for (const ActionPtr& a : actions)
        parts << a->text(house);
    return joinAnd(parts);
}

QString conditionsText(const QList<ConditionPtr>& list, const HouseIndex& house)
{
    QStringList parts;
    for (const ConditionPtr& c : list)
        parts << c->text(house);
    return joinAnd(parts);
}

Behaviour behaviour(const TemplateSpec& spec, const QString& name, int priority)
{
    Behaviour b;
    b.name = name;
    b.priority = priority;
    b.interruptible = priority == priority::kReset ? true : spec.interruptible;
    return b;
}

QString capitalised(const QString& s)
{
    return s.isEmpty() ? s : s.left(1).toUpper() + s.mid(1);
}

} // namespace tmpl
} // namespace ts
