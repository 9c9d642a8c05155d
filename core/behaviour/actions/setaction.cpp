// "set": give a sensor (normally a semantic one) a value, or count one more in it. This is how a
// behaviour writes its post-conditions (paper III-B4: `cond,701,reminded`).
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/actions/kinds.h"
#include "core/behaviour/condition.h"
#include "core/behaviour/houseindex.h"
#include "core/store/sensorstore.h"
#include "core/util/words.h"

namespace ts {

namespace {

class SetAction : public Action
{
public:
    SetAction(int sensor, double value, bool count)
        : Action(true), m_sensor(sensor), m_value(value), m_count(count)
    {
    }
    QString kind() const override { return QStringLiteral("set"); }
    QString text(const HouseIndex& house) const override
    {
        const SensorState* s = house.sensor(m_sensor);
        const bool semantic = s && s->kind == SensorKind::Semantic;
        const QString name = semantic ? quoted(house.shownSensorName(m_sensor))
                                      : words::Actions::tr("the %1").arg(house.shownSensorName(m_sensor));
        if (m_count)
            return words::Actions::tr("count one more in %1").arg(name);
        if (semantic)
            return words::Actions::tr("remember that %1 is %2").arg(name, house.valueWord(m_sensor, m_value));
        return words::Actions::tr("set %1 to %2").arg(name, house.valueWord(m_sensor, m_value));
    }
    QJsonObject toJson(const HouseIndex* names) const override
    {
        QJsonObject o = baseJson();
        o.insert(QStringLiteral("sensor"),
                 names ? QJsonValue(names->sensorName(m_sensor)) : QJsonValue(m_sensor));
        o.insert(QStringLiteral("value"),
                 m_count ? QJsonValue(QStringLiteral("count")) : QJsonValue(m_value));
        return o;
    }
    ActionStart begin(ActionContext& ctx) const override
    {
        const SensorState* s = ctx.sensors.find(m_sensor);
        if (!s)
            return ActionStart::failed(words::Actions::tr("there is no sensor %1 any more").arg(m_sensor));
        auto r = ctx.sensors.set(m_sensor, m_count ? s->value + 1 : m_value);
        if (!r)
            return ActionStart::failed(r.error());
        return ActionStart::done();
    }
    QList<int> sensorsWritten() const override { return {m_sensor}; }

private:
    int m_sensor;
    double m_value;
    bool m_count;
};

} // namespace

ActionPtr makeSet(int sensor, double value)
{
    return std::make_shared<SetAction>(sensor, value, false);
}
ActionPtr makeCount(int sensor)
{
    return std::make_shared<SetAction>(sensor, 0, true);
}

void registerSetAction(ActionFactory& f)
{
    f.registerKind(
        QStringLiteral("set"),
        [](const QJsonObject& o, bool, const HouseIndex& house, const QString& path) -> Result<ActionPtr> {
            auto id = house.sensorRef(o.value(QStringLiteral("sensor")), path + QStringLiteral(".sensor"));
            if (!id)
                return fail(id.error());
            const QJsonValue v = o.value(QStringLiteral("value"));
            if (v.toString() == QLatin1String("count"))
                return makeCount(*id);
            auto value = house.valueRef(*id, v, path + QStringLiteral(".value"));
            if (!value)
                return fail(value.error());
            return makeSet(*id, *value);
        });
}

} // namespace ts
