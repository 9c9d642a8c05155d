#include "store/sensor.h"

namespace ts {

QString sensorKindName(SensorKind kind)
{
    switch (kind) {
    case SensorKind::Physical: return QStringLiteral("physical");
    case SensorKind::Robot: return QStringLiteral("robot");
    case SensorKind::Location: return QStringLiteral("location");
    case SensorKind::Semantic: return QStringLiteral("semantic");
    case SensorKind::Activity: return QStringLiteral("activity");
    }
    return QStringLiteral("physical");
}

std::optional<SensorKind> sensorKindFromName(const QString& name)
{
    for (SensorKind k : {SensorKind::Physical, SensorKind::Robot, SensorKind::Location, SensorKind::Semantic,
                         SensorKind::Activity})
        if (sensorKindName(k) == name)
            return k;
    return std::nullopt;
}

QString SensorState::wordFor(double v) const
{
    if (kind == SensorKind::Location)
        return QString::number(v);
    if (v == 0 && !inactiveWord.isEmpty())
        return inactiveWord;
    if (v == 1 && !activeWord.isEmpty())
        return activeWord;
    return QString::number(v);
}

QString SensorState::valueWord() const
{
    return wordFor(value);
}

} // namespace ts
