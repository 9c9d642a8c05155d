#pragma once
// Installs a HouseModel into the database: the house, its rooms and places (locations), its
// physical sensors, and the robot and location sensors every house has (store/sensor.h ids).
// All in one transaction: on any failure the database is left exactly as it was.
// Re-installing the same house keeps every sensor's current value and history. Physical sensors the
// new file no longer has are retired (kept with their history, no longer listed), and come back if a
// later file has them again; places it no longer has are removed. Semantic and activity sensors are
// never touched. The database remembers the house it holds (house_info: its name and the house as
// JSON), so a later start without a house file uses that house (decisions.md 64).

#include "core/house/housemodel.h"
#include "core/util/result.h"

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

/// What a database remembers of its house. `json` is empty for files installed by earlier versions,
/// which kept only the name.
struct StoredHouse
{
    QString name;
    QByteArray json;
    QString installedAt; ///< local date and time of the install, as text
};
StoredHouse stored(Database& db);
/// The stored house, parsed; fails when the database holds none (or only its name).
Result<HouseModel> storedHouse(Database& db);
/// Is `house` the house stored in the database, field for field?
bool isStored(Database& db, const HouseModel& house);

} // namespace houseinstaller
} // namespace ts
