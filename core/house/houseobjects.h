#pragma once
// The movable objects of a house (issue 15, docs/house-format.md "objects"): a cup, a plate, the pills
// box... each with where it starts (a named place, and the surface it lies on there) and whether the
// robot's arm can grasp it. Where each object is now is a sensor (ids 120 to 149, kind Location, type
// "object"): its value is the location id of the place it lies at, kOnTray while it is on the robot's
// tray, kWithPerson while the person holds it. So conditions, the planner and the history all read the
// one sensor store, and a house file without objects reads and installs exactly as before.

#include "core/house/housemodel.h"
#include "core/util/result.h"

#include <QJsonArray>
#include <QJsonValue>
#include <QPointF>

namespace ts {

namespace houseobjects {

constexpr int kFirstId = 120;
constexpr int kLastId = 149;
constexpr double kOnTray = -1;     ///< an object sensor's value while it is on the tray
constexpr double kWithPerson = -2; ///< ... while the person holds it
constexpr int kTrayCapacity = 2;   ///< objects the tray holds at once

/// Reads the house file's "objects" (absent: none) against the house's places and furniture. The
/// first problem is returned as "objects[2].place: there is no place \"Attic\"" (without the file name).
Result<QList<HouseObject>> parse(const QJsonValue& objects, const HouseModel& house);
QJsonArray serialise(const QList<HouseObject>& objects);
/// The objects of a house stored as JSON (house_info's house_json), leniently: none when unreadable.
QList<HouseObject> fromHouseJson(const QByteArray& json);

/// Where an object lying at `placeId` is drawn: on `surface` if given, else on the table, worktop,
/// desk or cupboard of the place's room nearest the place (within 1.8 m), else at the place itself.
QPointF restingPoint(const HouseModel& house, int placeId, const QString& surface = {});
/// Whether things can be put on this furniture (a table, worktop, desk, cupboard, shelf, the TV unit).
bool isSurface(const HouseFurniture& f);
/// The surface an object put down at `placeId` lies on, empty when none is near.
QString surfaceAt(const HouseModel& house, int placeId);

} // namespace houseobjects
} // namespace ts
