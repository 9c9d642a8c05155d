#pragma once
// The action history as a CSV file for a spreadsheet (RFC 4180): one header line, then one line per
// entry with the date, time, behaviour, event, what the robot did and why. Fields with a comma, a
// double quote or a line break are quoted, quotes inside doubled; lines end in CRLF; UTF-8.

#include "core/util/result.h"
#include "core/util/timeutil.h"

#include <QByteArray>
#include <QList>
#include <QStringList>

namespace ts {

struct HistoryCsvRow
{
    Millis at = 0;
    QString behaviour; ///< the behaviour as the person taught it
    QString event;     ///< "started", "action", ...
    QString what;
    QString why;
};

namespace csv {
/// One field, quoted when it has to be.
QString field(const QString& text);
/// The lines of a document, each a list of fields.
QByteArray document(const QList<QStringList>& lines);
/// Writes the whole file or nothing (an existing file is replaced only when all was written).
Status save(const QString& path, const QByteArray& data);
} // namespace csv

/// The English header: date, time, behaviour, event, what, why.
QStringList historyCsvHeader();
/// The file's text: `header` (six names) and the rows, date as yyyy-MM-dd and time as HH:mm:ss.
QByteArray historyCsv(const QList<HistoryCsvRow>& rows, const QStringList& header = historyCsvHeader());

} // namespace ts
