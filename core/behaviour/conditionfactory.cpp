#include "core/behaviour/conditionfactory.h"

#include "core/behaviour/conditions/kinds.h"

#include <algorithm>

namespace ts {

namespace {

// Conditions inside conditions ("not", "any", "held"...) are read recursively; a file nesting them
// hundreds deep would exhaust the stack or SQLite's expression depth, so it is refused early.
constexpr int kMaxNesting = 16;
thread_local int t_nesting = 0;

struct NestingGuard
{
    NestingGuard() { ++t_nesting; }
    ~NestingGuard() { --t_nesting; }
    NestingGuard(const NestingGuard&) = delete;
    NestingGuard& operator=(const NestingGuard&) = delete;
};

} // namespace

const ConditionFactory& ConditionFactory::instance()
{
    static const ConditionFactory factory = [] {
        ConditionFactory f;
        registerSensorValueKinds(f);
        registerWhereKinds(f);
        registerHeldKind(f);
        registerWithinKind(f);
        registerTimeKinds(f);
        registerLogicKinds(f);
        return f;
    }();
    return factory;
}

void ConditionFactory::registerKind(const QString& kind, Parser parser)
{
    m_parsers.insert(kind, std::move(parser));
}

QStringList ConditionFactory::kinds() const
{
    QStringList k = m_parsers.keys();
    std::sort(k.begin(), k.end());
    return k;
}

Result<ConditionPtr> ConditionFactory::create(const QJsonObject& json, const HouseIndex& house,
                                              const QString& path) const
{
    const NestingGuard nesting;
    if (t_nesting > kMaxNesting)
        return fail(
            QStringLiteral("%1: the conditions are nested inside each other more than %2 deep; please "
                           "write it more simply")
                .arg(path.section(QLatin1Char('.'), 0, 1), QString::number(kMaxNesting)));
    const QString kind = json.value(QStringLiteral("kind")).toString();
    if (kind.isEmpty())
        return fail(QStringLiteral("%1.kind: the kind of condition is missing (one of %2)")
                        .arg(path, kinds().join(QStringLiteral(", "))));
    auto it = m_parsers.constFind(kind);
    if (it == m_parsers.constEnd())
        return fail(QStringLiteral("%1.kind: %2 is not a kind of condition (one of %3)")
                        .arg(path, quoted(kind), kinds().join(QStringLiteral(", "))));
    return (*it)(json, house, path);
}

Result<QList<ConditionPtr>> ConditionFactory::createList(const QJsonArray& json, const HouseIndex& house,
                                                         const QString& path) const
{
    QList<ConditionPtr> out;
    for (int i = 0; i < json.size(); ++i) {
        const QString p = QStringLiteral("%1[%2]").arg(path, QString::number(i));
        if (!json.at(i).isObject())
            return fail(QStringLiteral("%1: a condition must be an object").arg(p));
        auto c = create(json.at(i).toObject(), house, p);
        if (!c)
            return fail(c.error());
        out.append(*c);
    }
    return out;
}

} // namespace ts
