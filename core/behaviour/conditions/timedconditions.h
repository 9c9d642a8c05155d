#pragma once
// The timed forms of a sensor value (paper III-B7): "has been V for more than D" (continuously,
// measured from the change) and "was V within the last D" (momentary sensors such as the doorbell).

#include "core/behaviour/conditions/sensorvalue.h"

#include <memory>

namespace ts {

class HeldCondition : public Condition
{
public:
    HeldCondition(std::shared_ptr<const SensorValueCondition> inner, Millis d)
        : m_inner(std::move(inner)), m_for(d)
    {
    }

    static constexpr char kKind[] = "held";
    QString kind() const override { return QLatin1String(kKind); }
    QString text(const HouseIndex& house) const override;
    CompiledSql sql() const override;
    bool evaluate(const EvalContext& ctx) const override;
    QJsonObject toJson(const HouseIndex* names) const override;
    QList<int> sensorIds() const override { return m_inner->sensorIds(); }
    /// When the value has been held for less than D: the moment it will have been held for D.
    Millis nextChange(const EvalContext& ctx) const override;

    const SensorValueCondition& inner() const { return *m_inner; }
    Millis duration() const { return m_for; }

private:
    std::shared_ptr<const SensorValueCondition> m_inner;
    Millis m_for;
};

class WithinCondition : public Condition
{
public:
    WithinCondition(std::shared_ptr<const SensorValueCondition> inner, Millis d)
        : m_inner(std::move(inner)), m_within(d)
    {
    }

    static constexpr char kKind[] = "within";
    QString kind() const override { return QLatin1String(kKind); }
    QString text(const HouseIndex& house) const override;
    CompiledSql sql() const override;
    bool evaluate(const EvalContext& ctx) const override;
    QJsonObject toJson(const HouseIndex* names) const override;
    QList<int> sensorIds() const override { return m_inner->sensorIds(); }
    /// While true only because of the past: the moment that past leaves the window.
    Millis nextChange(const EvalContext& ctx) const override;

private:
    std::shared_ptr<const SensorValueCondition> m_inner;
    Millis m_within;
};

/// Reads the sensor value a timed kind applies to: {"condition": {...}} or the fields inline.
Result<std::shared_ptr<const SensorValueCondition>>
parseTimedInner(const QJsonObject& o, const HouseIndex& house, const QString& path);

} // namespace ts
