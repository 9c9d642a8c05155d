#pragma once
// The sensor model shared by every layer: what a sensor is (SensorDef) and what the store knows
// about it now (SensorState). Values are numbers; two-state sensors use 0 and 1 and are shown to
// people with their active and inactive words ("On"/"Off", "Occupied"/"Free").

#include "core/util/timeutil.h"

#include <QString>
#include <optional>

namespace ts {

enum class SensorKind { Physical, Robot, Location, Semantic, Activity };

QString sensorKindName(SensorKind kind);
std::optional<SensorKind> sensorKindFromName(const QString& name);

/// Well-known sensor ids (the original system's ranges: 1-299 house, 500-899 semantic, 900-999 activities).
namespace sensorid {
constexpr int kRobotPlace = 100;    ///< location id of the named place the robot is at (0: none)
constexpr int kRobotRoom = 101;     ///< location id of the room the robot is in
constexpr int kTrayRaised = 102;    ///< 1 raised, 0 lowered
constexpr int kTrayFull = 103;      ///< 1 something on the tray, 0 empty
constexpr int kRobotSpeaking = 104; ///< 1 while speaking; the text is in the sensor's text
constexpr int kRobotMoving = 105;   ///< 1 while the base moves
constexpr int kPersonRoom = 110;    ///< location id of the room the person is in (0: outside)
constexpr int kPersonPlace = 111;   ///< location id of the named place the person is at (0: none)
constexpr int kFirstSemantic = 500;
constexpr int kFirstTaught = 700; ///< semantic sensors made by Teach Me templates
constexpr int kFirstActivity = 900;
constexpr int kLastActivity = 999;
} // namespace sensorid

struct SensorDef
{
    int id = 0;
    QString name;
    SensorKind kind = SensorKind::Physical;
    QString type; ///< reed, pressure, power, tap, flush, doorbell, place, room, tray, state, activity...
    int locationId = 0; ///< the room it is in (0: none / outside)
    double initialValue = 0;
    QString activeWord = QStringLiteral("On");
    QString inactiveWord = QStringLiteral("Off");
    bool momentary = false; ///< active only for a moment (doorbell): ask "within the last D"
    std::optional<double> x, y;
};

struct SensorState
{
    int id = 0;
    QString name;
    SensorKind kind = SensorKind::Physical;
    QString type;
    int locationId = 0;
    double value = 0;
    double previousValue = 0;
    Millis changedAt = 0;
    std::optional<double> lastActiveValue;
    std::optional<Millis> lastActiveAt;
    QString activeWord;
    QString inactiveWord;
    bool momentary = false;
    std::optional<double> x, y;
    QString text;

    bool isActive() const { return value != 0; }
    /// "On", "Free", or the number for sensors that are not two-state.
    QString valueWord() const;
    QString wordFor(double v) const;
};

} // namespace ts
