#include "core/util/jsonfile.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <algorithm>
#include <array>

namespace ts::jsonfile {

Result<QByteArray> read(const QString& path, const QString& what, int maxMegabytes)
{
    QFile f(path);
    // Built-in files (":/...") are named as they are; others by their file name.
    const QString shown = path.startsWith(QLatin1Char(':')) ? path : QFileInfo(path).fileName();
    const QFileInfo info(path);
    if (!f.exists())
        return fail(QStringLiteral("%1: the %2 file does not exist").arg(path, what));
    if (info.isDir())
        return fail(QStringLiteral("%1: this is a folder, not a %2 file; please choose the file inside it")
                        .arg(shown, what));
    // A device (/dev/zero), a pipe or a socket may never end, and opening a pipe waits for a writer:
    // only files kept on a disk (or built in) are read. isFile() follows links, so a link to a file is fine.
    if (!path.startsWith(QLatin1Char(':')) && !info.isFile())
        return fail(
            QStringLiteral("%1: this is not a file saved on a disk (a device, a pipe or a socket); please "
                           "save the %2 file first and choose that")
                .arg(shown, what));
    if (!f.open(QIODevice::ReadOnly))
        return fail(
            QStringLiteral("%1: the %2 file could not be read (%3)").arg(path, what, f.errorString()));
    const qint64 limit = qint64(maxMegabytes) * 1024 * 1024;
    const auto tooLarge = [&] {
        return fail(QStringLiteral("%1: the %2 file is larger than %3 MB")
                        .arg(shown, what, QString::number(maxMegabytes)));
    };
    if (f.size() > limit)
        return tooLarge();
    // At most one byte more than the limit, whatever the size said: a file that grows while it is
    // read (or one whose size the system does not know) is still refused.
    // Read in pieces, not into one buffer of the limit's size (128 MB taken for a file of 1 kB).
    QByteArray bytes;
    bytes.reserve(std::min(limit, std::max<qint64>(f.size(), 0)) + 1);
    std::array<char, 1 << 16> piece;
    while (bytes.size() <= limit) {
        const qint64 n =
            f.read(piece.data(), std::min<qint64>(qint64(piece.size()), limit + 1 - bytes.size()));
        if (n <= 0)
            break;
        bytes.append(piece.data(), n);
    }
    if (bytes.size() > limit)
        return tooLarge();
    if (f.error() != QFileDevice::NoError)
        return fail(
            QStringLiteral("%1: the %2 file could not be read (%3)").arg(path, what, f.errorString()));
    return bytes;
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
