#include "core/behaviour/historycsv.h"

#include "core/util/words.h"

#include <QDateTime>
#include <QFileInfo>
#include <QSaveFile>

namespace ts {

namespace csv {

QString field(const QString& text)
{
    const bool needsQuotes = text.contains(QLatin1Char(',')) || text.contains(QLatin1Char('"')) ||
                             text.contains(QLatin1Char('\n')) || text.contains(QLatin1Char('\r'));
    if (!needsQuotes)
        return text;
    QString doubled = text;
    doubled.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + doubled + QLatin1Char('"');
}

QByteArray document(const QList<QStringList>& lines)
{
    QByteArray out;
    for (const QStringList& line : lines) {
        QStringList fields;
        fields.reserve(line.size());
        for (const QString& f : line)
            fields << field(f);
        out += fields.join(QLatin1Char(',')).toUtf8();
        out += "\r\n";
    }
    return out;
}

Status save(const QString& path, const QByteArray& data)
{
    const QString name = QFileInfo(path).fileName();
    if (path.trimmed().isEmpty())
        return fail(words::Behaviours::tr("there is no file name to save to"));
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(words::Behaviours::tr("“%1” could not be written (%2). Choose a folder you may write to.")
                        .arg(name, file.errorString()));
    if (file.write(data) != data.size() || !file.commit())
        return fail(words::Behaviours::tr("“%1” could not be written completely (%2); nothing was changed.")
                        .arg(name, file.errorString()));
    return {};
}

} // namespace csv

QStringList historyCsvHeader()
{
    return {QStringLiteral("date"),  QStringLiteral("time"), QStringLiteral("behaviour"),
            QStringLiteral("event"), QStringLiteral("what"), QStringLiteral("why")};
}

QByteArray historyCsv(const QList<HistoryCsvRow>& rows, const QStringList& header)
{
    QList<QStringList> lines;
    lines.reserve(rows.size() + 1);
    lines << header;
    for (const HistoryCsvRow& r : rows) {
        const QDateTime t = housetime::toDateTime(r.at);
        lines << QStringList{t.toString(QStringLiteral("yyyy-MM-dd")),
                             t.toString(QStringLiteral("HH:mm:ss")),
                             r.behaviour,
                             r.event,
                             r.what,
                             r.why};
    }
    return csv::document(lines);
}

} // namespace ts
