#pragma once
// UhImporter: saves a Mapping (uhmapping) into this home's database, all or nothing: the semantic
// sensors it plans, then every skill and behaviour, in one transaction. A name that is already taken
// (the original behaviours imported before) refuses the whole import and changes nothing.

#include "core/import/uhmapping.h"
#include "core/util/result.h"

namespace ts {
class Database;
class HouseIndex;
class SensorStore;
} // namespace ts

namespace ts::uh {

struct ImportResult
{
    int sensors = 0;
    int behaviours = 0;
    int skills = 0;
    /// Per sequence of the mapping, in order: our reading of it ("if …: …"), empty when refused.
    QStringList ours;
};

/// Saves it. On failure nothing is saved (and the sensor store is as it was).
Result<ImportResult> save(const Mapping& mapping, Database& db, SensorStore& sensors,
                          const HouseIndex& house);

} // namespace ts::uh
