#pragma once
// Behaviours moving between homes (docs/behaviour-format.md): before a behaviours file is imported,
// what it uses that this home does not have. The import itself is all or nothing; this check lets the
// person see everything that is missing at once, in plain words, instead of the first failure.

#include <QJsonObject>
#include <QStringList>

namespace ts {

class HouseIndex;

/// One line per sensor, place, room or skill the file names and this home lacks, with the behaviours
/// that use it: "the sensor “Fridge door” (used by “Fridge left open”)". Skills the file itself brings
/// and the `generated` part (not imported) are not counted. Empty when everything is here.
QStringList missingInHome(const QJsonObject& file, const HouseIndex& house, const QStringList& skillsHere);

} // namespace ts
