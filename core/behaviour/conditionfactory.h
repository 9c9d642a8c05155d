#pragma once
// ConditionFactory: builds conditions from their JSON form. Each kind's class declares its name once
// (kKind) and registers its parser in one line, `f.add<WithinCondition>(parser)` (the register… functions
// of conditions/kinds.h); adding a kind is one new file, one line in instance(), and one sample in the
// SQL agreement test (tests/core/behaviour/test_conditions.cpp fails without it).
// The JSON of a condition is written by conditionjson.h's builders, which use the same names.

#include "core/behaviour/condition.h"

#include <QHash>
#include <QJsonArray>
#include <QStringList>
#include <functional>

namespace ts {

class ConditionFactory
{
public:
    using Parser =
        std::function<Result<ConditionPtr>(const QJsonObject&, const HouseIndex&, const QString& path)>;

    /// The factory with every built-in kind.
    static const ConditionFactory& instance();

    void registerKind(const QString& kind, Parser parser);
    /// Registers the parser of condition class C under C::kKind: the kind's one name, declared in the class
    /// (`static constexpr char kKind[] = "within";`, which its kind() returns).
    template <class C> void add(Parser parser) { registerKind(QLatin1String(C::kKind), std::move(parser)); }
    QStringList kinds() const;

    /// `path` names the object in messages: "behaviours[0].conditions[1]".
    Result<ConditionPtr> create(const QJsonObject& json, const HouseIndex& house, const QString& path) const;
    Result<QList<ConditionPtr>> createList(const QJsonArray& json, const HouseIndex& house,
                                           const QString& path) const;

private:
    QHash<QString, Parser> m_parsers;
};

} // namespace ts
