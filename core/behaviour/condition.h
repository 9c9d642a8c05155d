#pragma once
// Condition: one precondition of a behaviour (paper III-B4 and III-B7, DESIGN.md section 4).
//
// A condition is immutable and has four faces that must agree:
//  - its structured form (JSON, docs/behaviour-format.md), which is what is stored;
//  - a plain English sentence ("the Microwave has been On for more than 1 minute");
//  - one parameterised SQL statement over the sensors table, the definition: the condition holds
//    when the statement returns a row. Times (now, time of day, weekday, day number) and durations
//    are bound parameters taken from the Clock, never SQLite's own clock; names never reach the SQL;
//  - a fast evaluation on the in-memory sensor rows, used every scheduler tick. A test checks that
//    it agrees with the SQL on many random house states.
// Kinds are small classes registered in ConditionFactory (conditionfactory.cpp).

#include "core/util/result.h"
#include "core/util/timeutil.h"

#include <QJsonObject>
#include <QList>
#include <QString>
#include <QVariant>
#include <memory>

namespace ts {

class HouseIndex;
class SensorStore;
class Condition;
using ConditionPtr = std::shared_ptr<const Condition>;

/// One positional parameter of a compiled statement: a constant, or a value of the clock at evaluation.
struct SqlParam
{
    enum class Source { Value, Now, TimeOfDay, Weekday, Day };
    Source source = Source::Value;
    QVariant value;

    static SqlParam of(const QVariant& v) { return {Source::Value, v}; }
    static SqlParam now() { return {Source::Now, {}}; }
    static SqlParam timeOfDay() { return {Source::TimeOfDay, {}}; }
    static SqlParam weekday() { return {Source::Weekday, {}}; }
    static SqlParam day() { return {Source::Day, {}}; }
};

struct CompiledSql
{
    QString statement; ///< with `?` placeholders
    QList<SqlParam> params;

    /// The parameter values at house time `now`.
    QVariantList bind(Millis now) const;
    /// The statement with its parameters written in, for a technical view (:now, :time_of_day ...).
    QString display() const;
};

/// What a fast evaluation reads: the sensor rows and the clock's reading for this tick.
struct EvalContext
{
    const SensorStore& sensors;
    Millis now = 0;
    Millis timeOfDay = 0;
    int weekday = 1; ///< 1 = Monday
    qint64 day = 0;  ///< days since 1970-01-01

    static EvalContext at(const SensorStore& sensors, Millis now);
};

class Condition : public std::enable_shared_from_this<Condition>
{
public:
    virtual ~Condition() = default;

    /// The kind's name in the JSON format ("sensor", "held", "time", "any" ...).
    virtual QString kind() const = 0;
    /// A plain English sentence, without a final full stop: "the TV is On".
    virtual QString text(const HouseIndex& house) const = 0;
    virtual CompiledSql sql() const = 0;
    virtual bool evaluate(const EvalContext& ctx) const = 0;
    /// The structured form; with `names` sensors and places are written by name (for export).
    virtual QJsonObject toJson(const HouseIndex* names = nullptr) const = 0;
    /// The sensors it reads.
    virtual QList<int> sensorIds() const { return {}; }
    /// The earliest house time after ctx.now at which evaluate() could answer differently if no
    /// sensor changed meanwhile (kNever: only a sensor change can change it). Headless runs jump over
    /// the time before it, so earlier than needed is safe and later is a bug. The default, now + 1,
    /// is "cannot tell": a kind that does not know never lets time be jumped.
    virtual Millis nextChange(const EvalContext& ctx) const;
    /// This condition held continuously for more than d ("has been V for more than d"), when the kind
    /// allows it (sensor values, and any-of groups of them).
    virtual Result<ConditionPtr> heldFor(Millis d) const;
};

/// "30s", "1.5s", "1m", "90m", "1h30m", "2h", "1d", or a whole number of milliseconds, at most
/// kMaxDuration (housetime::parseDuration). The error names `field`.
Result<Millis> parseDuration(const QJsonValue& v, const QString& field);
/// The longest duration a file or the wizard may give (a year): longer ones are refused.
constexpr Millis kMaxDuration = 366 * kDay;
/// The optional "priority" field of `o` (default priority::kTaught): a whole number from 0 to 1000.
Result<int> priorityFromJson(const QJsonObject& o, const QString& path);
/// "90m" style text for a duration (the inverse of parseDuration).
QString durationJson(Millis d);
/// Quotes text for an English sentence: 'It's time' -> “It's time”.
QString quoted(const QString& text);

} // namespace ts

#include <QJsonArray>
#include <QSet>

namespace ts {
/// ["Mon", "Wed"] (or full names) -> {1, 3}.
Result<QSet<int>> weekdaysFromJson(const QJsonValue& v, const QString& path);
QJsonArray weekdaysToJson(const QSet<int>& days);
/// "Mondays, Wednesdays and Fridays".
QString weekdaysText(const QSet<int>& days);
} // namespace ts

namespace ts {
/// An any-of group (the condition itself when there is one).
ConditionPtr anyOf(const QList<ConditionPtr>& of);
ConditionPtr negation(const ConditionPtr& c);
} // namespace ts
