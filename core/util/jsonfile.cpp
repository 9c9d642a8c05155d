#include "util/jsonfile.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>

namespace ts::jsonfile {

Result<QByteArray> read(const QString& path, const QString& what, int maxMegabytes)
{
    QFile f(path);
    // Built-in files (":/...") are named as they are; others by their file name.
    const QString shown = path.startsWith(QLatin1Char(':')) ? path : QFileInfo(path).fileName();
    if (!f.exists())
        return fail(QStringLiteral("%1: the %2 file does not exist").arg(path, what));
    if (QFileInfo(path).isDir())
        return fail(QStringLiteral("%1: this is a folder, not a %2 file; please choose the file inside it")
                        .arg(shown, what));
    if (!f.open(QIODevice::ReadOnly))
        return fail(QStringLiteral("%1: the %2 file could not be read (%3)").arg(path, what, f.errorString()));
    if (f.size() > qint64(maxMegabytes) * 1024 * 1024)
        return fail(QStringLiteral("%1: the %2 file is larger than %3 MB").arg(shown, what, QString::number(maxMegabytes)));
    return f.readAll();
}

Result<QJsonObject> parseObject(const QByteArray& json, const QString& fileName, const QString& notAnObject)
{
    if (json.trimmed().isEmpty())
        return fail(QStringLiteral("%1: the file is empty").arg(fileName));
    QJsonParseError perr;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &perr);
    if (perr.error != QJsonParseError::NoError)
        return fail(QStringLiteral("%1: not valid JSON at character %2: %3")
                        .arg(fileName, QString::number(perr.offset), perr.errorString()));
    if (!doc.isObject())
        return fail(QStringLiteral("%1: %2").arg(fileName, notAnObject));
    return doc.object();
}

} // namespace ts::jsonfile
