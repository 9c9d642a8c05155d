#pragma once
// conditionjson: typed builders of the conditions' JSON form (docs/behaviour-format.md), for code that
// writes conditions rather than reads files: the Teach Me wizard, templates, tests. Each builder is
// defined beside its kind's class and uses the class's kKind, so a kind's name is written once; what
// they build is what ConditionFactory reads. Places, rooms and sensors are given by id.

#include "core/clock/clock.h"

#include <QDate>
#include <QJsonArray>
#include <QJsonObject>
#include <QSet>
#include <QString>
#include <optional>

namespace ts::conditionjson {

/// "the sensor is `value`" (kind "sensor", op "=").
QJsonObject sensor(int sensor, double value);
/// "the semantic sensor is (not) `value`" (kind "semantic").
QJsonObject semantic(int sensor, double value);
QJsonObject semanticNot(int sensor, double value);
/// The robot's tray: "raised", "lowered", "full" or "empty" (kind "tray").
QJsonObject tray(const QString& state);
/// "`inner` is not true" (kind "not").
QJsonObject negation(const QJsonObject& inner);
/// "the learnt activity is (not) happening" (kind "activity").
QJsonObject activity(int sensor, bool happening = true);
/// "`inner` has held for more than `d`" (kind "held"); `inner` is a sensor value, a place or the tray.
QJsonObject held(Millis d, const QJsonObject& inner);
/// "`inner` was true within the last `d`" (kind "within").
QJsonObject within(Millis d, const QJsonObject& inner);
/// Where the person is (a room or a place) and where the robot is.
QJsonObject personIn(int room);
QJsonObject personAt(int place);
QJsonObject robotAt(int place);
/// Times of day (milliseconds since midnight, written as "17:00") and parts of the day
/// ("morning", "afternoon", "evening", "night").
QJsonObject timeAfter(Millis timeOfDay);
QJsonObject timeBefore(Millis timeOfDay);
QJsonObject timeBetween(Millis from, Millis to);
QJsonObject timePeriod(const QString& period);
/// On these weekdays (1 = Monday ... 7 = Sunday).
QJsonObject weekdays(const QSet<int>& days);
/// One day in every `n`, counting from `from` (kind "every_days").
QJsonObject everyDays(int n, const QDate& from);
/// Any one of `of` (kind "any").
QJsonObject any(const QJsonArray& of);

/// What a condition's JSON is, for code that treats some kinds apart.
bool isSensor(const QJsonObject& json);
bool isWithin(const QJsonObject& json);
bool isAny(const QJsonObject& json);
bool isTime(const QJsonObject& json);
bool isActivity(const QJsonObject& json);
bool isWeekdays(const QJsonObject& json);
/// A place condition's subject and location ("person_in", "person_at", "robot_at"); nothing for others.
struct Where
{
    enum class Who { PersonRoom, PersonPlace, RobotPlace };
    Who who = Who::PersonRoom;
    int location = 0;
};
std::optional<Where> where(const QJsonObject& json);
/// The condition a timed kind ("held", "within") applies to.
QJsonObject inner(const QJsonObject& timed);

} // namespace ts::conditionjson
