#pragma once
// Reading the JSON files a person hands the program (houses, scripts): one place for the refusals
// every such file shares, each starting with the file's name.

#include "util/result.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

namespace ts::jsonfile {

/// The bytes of `path`; `what` names the kind of file in messages ("house", "script"), and a file
/// over `maxMegabytes` is refused.
Result<QByteArray> read(const QString& path, const QString& what, int maxMegabytes);
/// The top-level object of `json`; `notAnObject` is said when it is a list or a bare value.
Result<QJsonObject> parseObject(const QByteArray& json, const QString& fileName, const QString& notAnObject);

} // namespace ts::jsonfile
