#pragma once
// The house file's "label" field (docs/house-format.md): the name a carer sees for a room, a place or a
// sensor, per language. The `name` stays what behaviours, scripts and the technical view use; the
// label is only ever shown. A file without labels shows its names, as before. The sensor's "looks"
// field says which picture the window draws for it (a kettle, a lamp); without it the picture is
// guessed from the name and type.

#include "core/util/result.h"

#include <QHash>
#include <QJsonValue>
#include <QMap>
#include <QString>
#include <QStringList>

namespace ts {

/// Language code ("en", "fr", "nb", "pt-BR"; "" for every language) -> the name shown.
using ShownNames = QMap<QString, QString>;

/// The label for `language` (the program's current one when empty): that language, else its base
/// ("pt" for "pt-BR"), else the one for every language, else English, else `fallback`.
QString shownName(const ShownNames& labels, const QString& fallback, const QString& language = {});
/// The program's language now (QLocale's default, which the window sets): "fr", "nb".
QString currentLanguage();

namespace housefile {

/// Reads a "label": a text (every language) or an object of language code -> text. A refusal names
/// the field: "rooms[2].label.fr: is empty".
Result<ShownNames> parseLabels(const QJsonValue& value, const QString& path);
QJsonValue serialiseLabels(const ShownNames& labels);

/// The labels of a house stored as JSON (house_info's house_json), by id, for those who read the
/// database rather than the file (core's sentences, HouseIndex). Lenient: a label that does not read
/// is left out, so that thing shows its name.
struct StoredLabels
{
    QHash<int, ShownNames> rooms, places, sensors;
};
StoredLabels labelsFromHouseJson(const QByteArray& json);

/// The pictures the window can draw for a sensor ("looks").
QStringList thingLooks();

} // namespace housefile
} // namespace ts
