#pragma once
// Conditions on one sensor's current value: the generic "sensor" kind and the kinds that read like the
// person would say them ("the person is in the Kitchen", "the robot's tray is empty"). They share
// one shape, subject + complement ("the Microwave" + "On"), which the timed kinds (held, within)
// reuse: "the Microwave has been On for more than 1 minute".

#include "core/behaviour/condition.h"

namespace ts {

class SensorValueCondition : public Condition
{
public:
    enum class Op { Equal, NotEqual, Above, Below };

    SensorValueCondition(int sensor, Op op, double value) : m_sensor(sensor), m_op(op), m_value(value) {}

    static constexpr char kKind[] = "sensor";
    QString kind() const override { return QLatin1String(kKind); }
    QString text(const HouseIndex& house) const override;
    CompiledSql sql() const override;
    bool evaluate(const EvalContext& ctx) const override;
    QJsonObject toJson(const HouseIndex* names) const override;
    QList<int> sensorIds() const override { return {m_sensor}; }
    /// A value changes only with its sensor.
    Millis nextChange(const EvalContext&) const override { return kNever; }
    Result<ConditionPtr> heldFor(Millis d) const override;

    int sensor() const { return m_sensor; }
    Op op() const { return m_op; }
    double value() const { return m_value; }
    bool test(double v) const;
    /// The WHERE clause over one sensors row: "id = ? AND value = ?".
    CompiledSql where() const;

    /// "the Microwave", "the person".
    virtual QString subject(const HouseIndex& house) const;
    /// "On", "not On", "above 20", "in the Kitchen".
    virtual QString complement(const HouseIndex& house) const;

    static QString opName(Op op);
    static std::optional<Op> opFromName(const QString& name);

protected:
    /// The kind's own fields (sensor, op, value for the generic kind).
    virtual void writeFields(QJsonObject& o, const HouseIndex* names) const;

    int m_sensor;
    Op m_op;
    double m_value;
};

} // namespace ts
