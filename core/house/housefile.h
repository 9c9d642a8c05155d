#pragma once
// HouseFile: reads and validates a house file (JSON, docs/house-format.md) into a HouseModel.
// A malformed file is refused with the file, the field and the reason, for example
//   "my-house.json: sensors[3].type: unknown sensor type "lamp" (use one of: reed, pressure, ...)".
// Parsing never touches the database.

#include "core/house/housemodel.h"
#include "core/util/result.h"

#include <QByteArray>
#include <QString>

namespace ts {

namespace housefile {

/// The built-in robot house (compiled into the program).
QString builtInPath();
Result<HouseModel> load(const QString& path);
Result<HouseModel> parse(const QByteArray& json, const QString& fileName);
QByteArray serialise(const HouseModel& house);

/// Active word, inactive word, momentary, pulse seconds for a sensor type; nothing for unknown types.
struct TypeDefaults
{
    QString activeWord, inactiveWord;
    bool momentary = false;
    double pulseSeconds = 0;
    bool pressedByPerson = false; ///< pressure sensors follow the person, not clicks
};
std::optional<TypeDefaults> typeDefaults(const QString& type);
QStringList sensorTypes();

} // namespace housefile
} // namespace ts
