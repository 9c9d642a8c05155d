#pragma once
// The mapping's shared state (private to core/import): how the original's sensors and locations
// correspond to this house's, and the semantic sensors planned for the import.

#include "core/import/uhmapping.h"

#include <QHash>
#include <QJsonObject>
#include <QSet>

namespace ts::uh::detail {

/// One of the original's semantic sensors (500-899) and what it is here.
struct Semantic
{
    enum class Shape { Bool, Two, Split, Tray };
    int original = 0;
    QString name;
    Shape shape = Shape::Bool;
    int id = 0;                ///< Bool, Two: our sensor
    QString active, inactive;  ///< Two: the original's words for 1 and 0; Tray: the tray states
    QHash<QString, int> split; ///< Split: value (lower case) -> our True/False sensor
};

struct Context
{
    const Data& data;
    const HouseIndex& house;
    QHash<int, Semantic> semantic;             ///< by the original's id
    QHash<int, const SensorRow*> original;     ///< the original's sensors by id
    QHash<int, const LocationRow*> places;     ///< the original's locations by id
    QHash<QString, QString> sequenceNames;     ///< "house/name" (lower case) -> our behaviour's name
    QHash<QString, const Sequence*> sequences; ///< "house/name" (lower case)
    QSet<int> usedIds;                         ///< ids taken by planned sensors

    /// Our sensor for one of the original's physical sensors, 0 when there is none.
    int physical(int originalId) const;
    /// Our location for one of the original's, 0 when there is none.
    int location(int originalId) const;
    /// The original sensor's name ("sensor 307" when the dump has no row for it).
    QString originalName(int originalId) const;
    /// The sequence `name` of the same house (else of any house), or null.
    const Sequence* sequence(int house, const QString& name) const;
};

/// What one rule or action became: JSON items, or the reason it could not be mapped.
struct Mapped
{
    QList<QJsonObject> items;
    QString problem;
    QString note;
};

/// An 'R' rule: one condition, none (always true, with a note) or a problem.
Mapped mapRule(const Rule& rule, const Context& ctx);
/// An 'A' rule except `GUI` (uhmapping.cpp): the actions it becomes, or a problem.
Mapped mapAction(const Rule& rule, const Context& ctx);
/// The semantic sensors and values a rule or action compares or sets (for planning them).
void collectSemanticValues(const Rule& rule, QHash<int, QStringList>& values);
/// The sequence a `sequence,R,NAME` action runs (empty when it is not one).
QString calledSequence(const Rule& rule);
/// The predicate (an original semantic sensor) a tap on the tablet's action possibility sets; 0 unknown.
int possibilityPredicate(int possibility);
/// An `APoss,R,N,1|0` action: the standing choice shown or taken away.
Mapped offerPossibility(const Rule& rule, const QStringList& parts, const Context& ctx);
/// The set action(s) that give semantic sensor `original` the value `word`.
Mapped setSemantic(int original, const QString& word, const Context& ctx);

} // namespace ts::uh::detail
