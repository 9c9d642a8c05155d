#include "core/behaviour/actionfactory.h"

#include "core/behaviour/actions/kinds.h"
#include "core/behaviour/condition.h"

#include <algorithm>

namespace ts {

QJsonObject Action::baseJson() const
{
    QJsonObject o{{QStringLiteral("do"), kind()}};
    if (!m_wait)
        o.insert(QStringLiteral("wait"), false);
    return o;
}

const ActionFactory& ActionFactory::instance()
{
    static const ActionFactory factory = [] {
        ActionFactory f;
        registerRobotActions(f);
        registerSetAction(f);
        registerWaitAction(f);
        registerCarerAction(f);
        registerSkillAction(f);
        registerSignalActions(f);
        registerPlanActions(f);
        return f;
    }();
    return factory;
}

void ActionFactory::registerKind(const QString& kind, Parser parser)
{
    m_parsers.insert(kind, std::move(parser));
}

QStringList ActionFactory::kinds() const
{
    QStringList k = m_parsers.keys();
    std::sort(k.begin(), k.end());
    return k;
}

Result<ActionPtr> ActionFactory::create(const QJsonObject& json, const HouseIndex& house,
                                        const QString& path) const
{
    const QString kind = json.value(QStringLiteral("do")).toString();
    auto it = m_parsers.constFind(kind);
    if (kind.isEmpty() || it == m_parsers.constEnd())
        return fail(QStringLiteral("%1.do: %2 is not an action (one of %3)")
                        .arg(path, quoted(kind), kinds().join(QStringLiteral(", "))));
    const QJsonValue wait = json.value(QStringLiteral("wait"));
    if (!wait.isUndefined() && !wait.isBool())
        return fail(QStringLiteral("%1.wait: must be true or false").arg(path));
    return (*it)(json, wait.toBool(true), house, path);
}

Result<QList<ActionPtr>> ActionFactory::createList(const QJsonArray& json, const HouseIndex& house,
                                                   const QString& path) const
{
    QList<ActionPtr> out;
    for (int i = 0; i < json.size(); ++i) {
        const QString p = QStringLiteral("%1[%2]").arg(path, QString::number(i));
        if (!json.at(i).isObject())
            return fail(QStringLiteral("%1: an action must be an object").arg(p));
        auto a = create(json.at(i).toObject(), house, p);
        if (!a)
            return fail(a.error());
        out.append(*a);
    }
    return out;
}

} // namespace ts
