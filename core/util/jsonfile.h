#pragma once
// Reading the files a person hands the program (houses, scripts, behaviours, data sets): one place for
// the refusals every such file shares, each starting with the file's name. Only regular files are read
// (never a device, a pipe or a socket), and never more than the limit, whatever the file claims.

#include "core/util/result.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

namespace ts::jsonfile {

/// The bytes of `path`; `what` names the kind of file in messages ("house", "script"); a file over
/// `maxMegabytes`, a folder and anything that is not a regular file are refused.
Result<QByteArray> read(const QString& path, const QString& what, int maxMegabytes);
/// The top-level object of `json`; `notAnObject` is said when it is a list or a bare value.
Result<QJsonObject> parseObject(const QByteArray& json, const QString& fileName, const QString& notAnObject);

} // namespace ts::jsonfile
