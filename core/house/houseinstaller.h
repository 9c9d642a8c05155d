#pragma once
// Installs a HouseModel into the database: the house, its rooms and places (locations), its
// physical sensors, and the robot and location sensors every house has (store/sensor.h ids).
// All in one transaction: on any failure the database is left exactly as it was.
// Re-installing the same house keeps every sensor's current value and history; sensors and places
// the new file no longer has are removed. Semantic and activity sensors are never touched.

#include "house/housemodel.h"
#include "util/result.h"

namespace ts {

class Database;
class SensorStore;

namespace houseinstaller {

Status install(Database& db, SensorStore& store, const HouseModel& house);
/// Reads a house file and installs it; a file that is refused changes nothing. On success `out`
/// (if given) receives the house.
Status installFile(Database& db, SensorStore& store, const QString& path, HouseModel* out = nullptr);
/// The name of the house installed in this database, empty if none.
QString installedHouseName(Database& db);

} // namespace houseinstaller
} // namespace ts
