#include "core/store/sensor.h"

#include <QCoreApplication>

namespace ts {

QString sensorKindName(SensorKind kind)
{
    switch (kind) {
    case SensorKind::Physical:
        return QStringLiteral("physical");
    case SensorKind::Robot:
        return QStringLiteral("robot");
    case SensorKind::Location:
        return QStringLiteral("location");
    case SensorKind::Semantic:
        return QStringLiteral("semantic");
    case SensorKind::Activity:
        return QStringLiteral("activity");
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

namespace {

// The value words the house file gives sensors by default (docs/house-format.md) and the robot's own
// sensors, marked for translation; a word the installer wrote in the house file is shown as written
// (it has no translation, so translate() returns it unchanged).
[[maybe_unused]] const char* const kDefaultWords[] = {
    QT_TRANSLATE_NOOP("ts::Values", "On"),       QT_TRANSLATE_NOOP("ts::Values", "Off"),
    QT_TRANSLATE_NOOP("ts::Values", "Open"),     QT_TRANSLATE_NOOP("ts::Values", "Closed"),
    QT_TRANSLATE_NOOP("ts::Values", "Occupied"), QT_TRANSLATE_NOOP("ts::Values", "Free"),
    QT_TRANSLATE_NOOP("ts::Values", "Running"),  QT_TRANSLATE_NOOP("ts::Values", "Flushing"),
    QT_TRANSLATE_NOOP("ts::Values", "Ringing"),  QT_TRANSLATE_NOOP("ts::Values", "Raised"),
    QT_TRANSLATE_NOOP("ts::Values", "Lowered"),  QT_TRANSLATE_NOOP("ts::Values", "Full"),
    QT_TRANSLATE_NOOP("ts::Values", "Empty"),    QT_TRANSLATE_NOOP("ts::Values", "Yes"),
    QT_TRANSLATE_NOOP("ts::Values", "No"),       QT_TRANSLATE_NOOP("ts::Values", "True"),
    QT_TRANSLATE_NOOP("ts::Values", "False")};

QString shown(const QString& word)
{
    return QCoreApplication::translate("ts::Values", word.toUtf8().constData());
}

} // namespace

QString SensorState::wordFor(double v) const
{
    if (kind == SensorKind::Location)
        return QString::number(v);
    if (v == 0 && !inactiveWord.isEmpty())
        return shown(inactiveWord);
    if (v == 1 && !activeWord.isEmpty())
        return shown(activeWord);
    return QString::number(v);
}

QString SensorState::valueWord() const
{
    return wordFor(value);
}

} // namespace ts
