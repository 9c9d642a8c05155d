#pragma once
// ConditionFactory: builds conditions from their JSON form. Each kind registers one parser here
// (see registerBuiltInKinds in conditionfactory.cpp); adding a kind is one new file and one line.

#include "behaviour/condition.h"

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
    QStringList kinds() const;

    /// `path` names the object in messages: "behaviours[0].conditions[1]".
    Result<ConditionPtr> create(const QJsonObject& json, const HouseIndex& house, const QString& path) const;
    Result<QList<ConditionPtr>> createList(const QJsonArray& json, const HouseIndex& house,
                                           const QString& path) const;

private:
    QHash<QString, Parser> m_parsers;
};

} // namespace ts
