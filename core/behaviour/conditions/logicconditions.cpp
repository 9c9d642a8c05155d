// "any" (an any-of group inside the all-of list) and "not".
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/conditions/kinds.h"
#include "core/behaviour/conditions/sensorvalue.h"
#include "core/util/words.h"

#include <QJsonArray>
#include <algorithm>

namespace ts {

namespace {

class AnyCondition : public Condition
{
public:
    explicit AnyCondition(QList<ConditionPtr> of) : m_of(std::move(of)) {}
    static constexpr char kKind[] = "any";
    QString kind() const override { return QLatin1String(kKind); }
    QString text(const HouseIndex& house) const override
    {
        QStringList parts;
        for (const ConditionPtr& c : m_of)
            parts << c->text(house);
        if (parts.size() == 1)
            return parts.first();
        return words::Conditions::tr("either %1").arg(parts.join(words::Conditions::tr(", or ")));
    }
    CompiledSql sql() const override
    {
        CompiledSql s;
        QStringList parts;
        for (const ConditionPtr& c : m_of) {
            const CompiledSql inner = c->sql();
            parts << QStringLiteral("EXISTS (%1)").arg(inner.statement);
            s.params << inner.params;
        }
        s.statement = QStringLiteral("SELECT 1 WHERE ") + parts.join(QStringLiteral(" OR "));
        return s;
    }
    bool evaluate(const EvalContext& ctx) const override
    {
        for (const ConditionPtr& c : m_of)
            if (c->evaluate(ctx))
                return true;
        return false;
    }
    // A group can change only when one of its members can.
    Millis nextChange(const EvalContext& ctx) const override
    {
        Millis next = kNever;
        for (const ConditionPtr& c : m_of)
            next = std::min(next, c->nextChange(ctx));
        return next;
    }
    QJsonObject toJson(const HouseIndex* names) const override
    {
        QJsonArray a;
        for (const ConditionPtr& c : m_of)
            a.append(c->toJson(names));
        return {{QStringLiteral("kind"), kind()}, {QStringLiteral("of"), a}};
    }
    QList<int> sensorIds() const override
    {
        QList<int> ids;
        for (const ConditionPtr& c : m_of)
            ids << c->sensorIds();
        return ids;
    }
    Result<ConditionPtr> heldFor(Millis d) const override
    {
        QList<ConditionPtr> timed;
        for (const ConditionPtr& c : m_of) {
            auto t = c->heldFor(d);
            if (!t)
                return t;
            timed << *t;
        }
        return ConditionPtr(std::make_shared<AnyCondition>(timed));
    }

private:
    QList<ConditionPtr> m_of;
};

class NotCondition : public Condition
{
public:
    explicit NotCondition(ConditionPtr c) : m_c(std::move(c)) {}
    static constexpr char kKind[] = "not";
    QString kind() const override { return QLatin1String(kKind); }
    QString text(const HouseIndex& house) const override
    {
        // "the Microwave is not Off" reads better than "it is not so that the Microwave is Off".
        if (auto v = std::dynamic_pointer_cast<const SensorValueCondition>(m_c);
            v && v->op() == SensorValueCondition::Op::Equal)
            return words::Conditions::tr("%1 is not %2").arg(v->subject(house), v->complement(house));
        return words::Conditions::tr("it is not so that %1").arg(m_c->text(house));
    }
    CompiledSql sql() const override
    {
        const CompiledSql inner = m_c->sql();
        return {QStringLiteral("SELECT 1 WHERE NOT EXISTS (%1)").arg(inner.statement), inner.params};
    }
    bool evaluate(const EvalContext& ctx) const override { return !m_c->evaluate(ctx); }
    Millis nextChange(const EvalContext& ctx) const override { return m_c->nextChange(ctx); }
    QJsonObject toJson(const HouseIndex* names) const override
    {
        return {{QStringLiteral("kind"), kind()}, {QStringLiteral("condition"), m_c->toJson(names)}};
    }
    QList<int> sensorIds() const override { return m_c->sensorIds(); }

private:
    ConditionPtr m_c;
};

} // namespace

ConditionPtr anyOf(const QList<ConditionPtr>& of)
{
    return of.size() == 1 ? of.first() : std::make_shared<AnyCondition>(of);
}

ConditionPtr negation(const ConditionPtr& c)
{
    return std::make_shared<NotCondition>(c);
}

void registerLogicKinds(ConditionFactory& f)
{
    f.add<AnyCondition>(
        [](const QJsonObject& o, const HouseIndex& house, const QString& path) -> Result<ConditionPtr> {
            const QJsonArray of = o.value(QStringLiteral("of")).toArray();
            if (of.isEmpty())
                return fail(QStringLiteral("%1.of: an “any” group needs at least one condition").arg(path));
            auto list = ConditionFactory::instance().createList(of, house, path + QStringLiteral(".of"));
            if (!list)
                return fail(list.error());
            return ConditionPtr(std::make_shared<AnyCondition>(*list));
        });
    f.add<NotCondition>(
        [](const QJsonObject& o, const HouseIndex& house, const QString& path) -> Result<ConditionPtr> {
            if (!o.value(QStringLiteral("condition")).isObject())
                return fail(QStringLiteral("%1.condition: “not” needs one condition").arg(path));
            auto c = ConditionFactory::instance().create(o.value(QStringLiteral("condition")).toObject(),
                                                         house, path + QStringLiteral(".condition"));
            if (!c)
                return fail(c.error());
            return ConditionPtr(std::make_shared<NotCondition>(*c));
        });
}

QJsonObject conditionjson::any(const QJsonArray& of)
{
    return {{QStringLiteral("kind"), QLatin1String(AnyCondition::kKind)}, {QStringLiteral("of"), of}};
}

QJsonObject conditionjson::negation(const QJsonObject& inner)
{
    return {{QStringLiteral("kind"), QLatin1String(NotCondition::kKind)},
            {QStringLiteral("condition"), inner}};
}

bool conditionjson::isAny(const QJsonObject& json)
{
    return json.value(QStringLiteral("kind")).toString() == QLatin1String(AnyCondition::kKind);
}

} // namespace ts
