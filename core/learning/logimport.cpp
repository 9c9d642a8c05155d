// The three log importers (van Kasteren, UCI ADL, CASAS). Each bad line goes through LineCheck: skipped
// and listed by default, or the reason the whole data set is refused when strict.
#include "core/learning/eventlog.h"
#include "core/util/jsonfile.h"
#include "core/util/plaintext.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QMap>
#include <QRegularExpression>
#include <QStringDecoder>
#include <algorithm>
#include <map>
#include <optional>

namespace ts::learn::logimport {

namespace {

QString fileName(const QString& path)
{
    return QFileInfo(path).fileName();
}

constexpr int kMaxDataSetMegabytes = 128;

/// The file's lines: UTF-8 when it is valid UTF-8 (names in any script), else Latin-1 (older files).
/// A folder, or a file holding a NUL or another control character (a binary file), is refused whole.
Result<QStringList> readLines(const QString& path)
{
    if (QFileInfo(path).isDir())
        return fail(QStringLiteral("%1 is a folder, not a file; please choose the file inside it.")
                        .arg(fileName(path)));
    // Regular files only, at most 128 MB (a device or a pipe could be read for ever).
    auto read = jsonfile::read(path, QStringLiteral("data set"), kMaxDataSetMegabytes);
    if (!read)
        return fail(read.error());
    const QByteArray& bytes = *read;
    QStringDecoder utf8(QStringConverter::Utf8);
    QString text = utf8.decode(bytes);
    if (utf8.hasError())
        text = QString::fromLatin1(bytes);
    QStringList lines = text.split(QLatin1Char('\n'));
    for (int n = 0; n < lines.size(); ++n) {
        QString& l = lines[n];
        if (l.endsWith(QLatin1Char('\r')))
            l.chop(1);
        if (plaintext::hasUnshowable(l, true))
            return fail(
                QStringLiteral("%1, line %2: this line has a character that cannot be read (such as a NUL); "
                               "is this a text file?")
                    .arg(fileName(path), QString::number(n + 1)));
    }
    return lines;
}

/// Where a bad line goes: into the log's list of skipped lines, or (strict) the refusal.
class LineCheck
{
public:
    LineCheck(const QString& path, const ImportOptions& o, EventLog& log)
        : m_file(fileName(path)), m_o(o), m_log(log)
    {
    }

    /// Records line n (0-based) as bad; false when strict (then error() is the refusal).
    bool bad(int n, const QString& what)
    {
        if (m_o.strict) {
            m_error = QStringLiteral("%1, line %2: %3").arg(m_file).arg(n + 1).arg(what);
            return false;
        }
        m_log.skipped.push_back({m_file, n + 1, what});
        if (m_first.isEmpty())
            m_first = QStringLiteral("line %1: %2").arg(n + 1).arg(what);
        ++m_count;
        return true;
    }
    Error error() const { return fail(m_error); }
    /// For a file left empty by skipped lines: how many, and the first.
    QString skippedNote() const
    {
        if (m_count == 0)
            return {};
        return QStringLiteral(" (%1 lines could not be read; the first, %2)").arg(m_count).arg(m_first);
    }

private:
    QString m_file;
    const ImportOptions& m_o;
    EventLog& m_log;
    QString m_error;
    QString m_first;
    int m_count = 0;
};

/// The data set's name: the folder's (or the file's) own name, however the path was written.
QString nameOf(const QString& path)
{
    const QFileInfo info(path);
    const QString name = info.isDir() ? QDir(info.absoluteFilePath()).dirName() : info.completeBaseName();
    return name.isEmpty() ? info.absoluteFilePath() : name;
}

/// What every importer does last: the name, and the check that the two kinds of line belong together.
Result<EventLog> finish(EventLog log, const QString& path)
{
    log.source = nameOf(path);
    if (Status s = checkPeriods(log); !s)
        return fail(s.error());
    return log;
}

QString quoted(const QString& a, const QString& b)
{
    return QStringLiteral("\"%1 %2\"").arg(a.left(30), b.left(30));
}

/// "25-Feb-2008 09:37:20".
std::optional<Millis> kasterenTime(const QString& date, const QString& time)
{
    static const QStringList months = {"jan", "feb", "mar", "apr", "may", "jun",
                                       "jul", "aug", "sep", "oct", "nov", "dec"};
    const QStringList d = date.split(QLatin1Char('-'));
    if (d.size() != 3)
        return std::nullopt;
    const int month = static_cast<int>(months.indexOf(d[1].toLower())) + 1;
    const QDate day(d[2].toInt(), month, d[0].toInt());
    const QTime tod = QTime::fromString(time, QStringLiteral("HH:mm:ss"));
    if (month < 1 || !day.isValid() || !tod.isValid())
        return std::nullopt;
    return housetime::fromDateTime(day, tod);
}

/// "2011-11-28 02:27:59" or with fractional seconds "2008-02-27 12:43:27.416392".
std::optional<Millis> isoTime(const QString& date, const QString& time)
{
    const QDate day = QDate::fromString(date, Qt::ISODate);
    QString t = time;
    const qsizetype dot = t.indexOf(QLatin1Char('.'));
    int ms = 0;
    if (dot >= 0) {
        bool ok = false;
        ms = static_cast<int>(QStringLiteral("0.%1").arg(t.mid(dot + 1)).toDouble(&ok) * 1000);
        if (!ok)
            return std::nullopt;
        t = t.left(dot);
    }
    const QTime tod = QTime::fromString(t, QStringLiteral("HH:mm:ss"));
    if (!day.isValid() || !tod.isValid())
        return std::nullopt;
    return housetime::fromDateTime(day, tod) + ms;
}

/// The "[ 1] 'Microwave'" or "1: 'leave house'" legend lines of a Kasteren file.
QMap<int, QString> kasterenLegend(const QStringList& lines)
{
    static const QRegularExpression item(QStringLiteral("^\\s*\\[?\\s*(\\d+)\\s*[\\]:]\\s*'([^']+)'"));
    QMap<int, QString> out;
    for (const QString& l : lines) {
        const auto m = item.match(l);
        if (m.hasMatch())
            out.insert(m.captured(1).toInt(), m.captured(2).trimmed());
    }
    return out;
}

Status readKasterenIntervals(const QString& path, const QStringList& lines, const QMap<int, int>& index,
                             std::vector<Interval>& out, LineCheck& check, const QString& what)
{
    static const QRegularExpression ws(QStringLiteral("\\s+"));
    bool inTable = false;
    for (int n = 0; n < lines.size(); ++n) {
        const QString l = lines[n].trimmed();
        if (l.startsWith(QStringLiteral("----"))) {
            inTable = true;
            continue;
        }
        if (!inTable || l.isEmpty() || l.startsWith(QStringLiteral("Length:")))
            continue;
        const QStringList f = l.split(ws, Qt::SkipEmptyParts);
        QString wrong;
        std::optional<Millis> start, end;
        if (f.size() < 5) {
            wrong = QStringLiteral("expected a start, an end and an id.");
        } else {
            start = kasterenTime(f[0], f[1]);
            end = kasterenTime(f[2], f[3]);
            bool okId = false;
            const int id = f[4].toInt(&okId);
            if (!start)
                wrong = QStringLiteral("the start %1 is not a time like 25-Feb-2008 09:37:20.")
                            .arg(quoted(f[0], f[1]));
            else if (!end)
                wrong = QStringLiteral("the end %1 is not a time like 25-Feb-2008 09:37:20.")
                            .arg(quoted(f[2], f[3]));
            else if (!okId || !index.contains(id))
                wrong = QStringLiteral("id %1 is not in the file's list.").arg(f[4].left(30));
            else if (*end < *start)
                wrong = QStringLiteral("it ends before it starts (it ends %1, it starts %2).")
                            .arg(quoted(f[2], f[3]), quoted(f[0], f[1]));
            else
                out.push_back({index.value(id), *start, *end});
        }
        if (!wrong.isEmpty() && !check.bad(n, wrong))
            return check.error();
    }
    if (out.empty())
        return fail(QStringLiteral("%1 holds no %2%3.").arg(fileName(path), what, check.skippedNote()));
    return {};
}

} // namespace

Result<EventLog> kasteren(const QString& folder, const ImportOptions& options)
{
    const QString senseFile = QDir(folder).filePath(QStringLiteral("kasterenSenseData.txt"));
    const QString actFile = QDir(folder).filePath(QStringLiteral("kasterenActData.txt"));
    auto sense = readLines(senseFile);
    if (!sense)
        return fail(sense.error());
    auto act = readLines(actFile);
    if (!act)
        return fail(act.error());
    EventLog log;
    log.format = QStringLiteral("van Kasteren");
    QMap<int, int> sensorIndex, activityIndex;
    const auto sensors = kasterenLegend(*sense);
    for (auto it = sensors.begin(); it != sensors.end(); ++it) {
        sensorIndex.insert(it.key(), static_cast<int>(log.sensors.size()));
        log.sensors << it.value();
    }
    const auto activities = kasterenLegend(*act);
    for (auto it = activities.begin(); it != activities.end(); ++it) {
        activityIndex.insert(it.key(), static_cast<int>(log.activities.size()));
        log.activities << it.value();
    }
    if (log.sensors.isEmpty())
        return fail(QStringLiteral("%1 does not list its sensors (lines like \"[ 1] 'Microwave'\").")
                        .arg(fileName(senseFile)));
    if (log.activities.isEmpty())
        return fail(QStringLiteral("%1 does not list its activities (lines like \"1: 'leave house'\").")
                        .arg(fileName(actFile)));
    LineCheck senseCheck(senseFile, options, log), actCheck(actFile, options, log);
    if (Status s = readKasterenIntervals(senseFile, *sense, sensorIndex, log.readings, senseCheck,
                                         QStringLiteral("readings"));
        !s)
        return fail(s.error());
    if (Status s = readKasterenIntervals(actFile, *act, activityIndex, log.labels, actCheck,
                                         QStringLiteral("activities"));
        !s)
        return fail(s.error());
    return finish(std::move(log), folder);
}

Result<EventLog> uciAdl(const QString& sensorsFile, const QString& activitiesFile,
                        const ImportOptions& options)
{
    static const QRegularExpression tabs(QStringLiteral("\\t+"));
    auto sense = readLines(sensorsFile);
    if (!sense)
        return fail(sense.error());
    auto act = readLines(activitiesFile);
    if (!act)
        return fail(act.error());
    EventLog log;
    log.format = QStringLiteral("UCI ADL");
    const QString base = fileName(sensorsFile);
    const QString suffix = QStringLiteral("_Sensors.txt");
    if (base.endsWith(suffix, Qt::CaseInsensitive) && base.size() > suffix.size())
        log.house = base.left(base.size() - suffix.size());
    QHash<QString, int> sensorIndex, activityIndex;
    auto readFile = [&](const QString& path, const QStringList& lines, bool sensors) -> Status {
        LineCheck check(path, options, log);
        for (int n = 0; n < lines.size(); ++n) {
            const QString l = lines[n].trimmed();
            if (l.isEmpty() || l.startsWith(QStringLiteral("Start")) || l.startsWith(QStringLiteral("---")))
                continue;
            // "date time" may be split by a tab or a space.
            QStringList flat;
            for (const QString& x : l.split(tabs, Qt::SkipEmptyParts))
                flat << x.trimmed().split(QLatin1Char(' '), Qt::SkipEmptyParts);
            QString wrong;
            std::optional<Millis> start, end;
            if (flat.size() < (sensors ? 7 : 5)) {
                wrong = sensors ? QStringLiteral("expected start, end, location, type and place.")
                                : QStringLiteral("expected start, end and activity.");
            } else {
                start = isoTime(flat[0], flat[1]);
                end = isoTime(flat[2], flat[3]);
                if (!start)
                    wrong = QStringLiteral("the start %1 is not a time like 2011-11-28 02:27:59.")
                                .arg(quoted(flat[0], flat[1]));
                else if (!end)
                    wrong = QStringLiteral("the end %1 is not a time like 2011-11-28 02:27:59.")
                                .arg(quoted(flat[2], flat[3]));
                else if (*end < *start)
                    wrong = QStringLiteral("it ends before it starts (it ends %1, it starts %2).")
                                .arg(quoted(flat[2], flat[3]), quoted(flat[0], flat[1]));
            }
            if (!wrong.isEmpty()) {
                if (!check.bad(n, wrong))
                    return check.error();
                continue;
            }
            // A sensor is where it is, what it is and in which room: three door PIRs are three sensors.
            const QString name = flat.mid(4).join(QLatin1Char(' '));
            QHash<QString, int>& index = sensors ? sensorIndex : activityIndex;
            QStringList& names = sensors ? log.sensors : log.activities;
            if (!index.contains(name)) {
                index.insert(name, static_cast<int>(names.size()));
                names << name;
            }
            (sensors ? log.readings : log.labels).push_back({index.value(name), *start, *end});
        }
        if ((sensors ? log.readings : log.labels).empty())
            return fail(QStringLiteral("%1 holds no %2%3.")
                            .arg(fileName(path),
                                 sensors ? QStringLiteral("readings") : QStringLiteral("activities"),
                                 check.skippedNote()));
        return {};
    };
    if (Status s = readFile(sensorsFile, *sense, true); !s)
        return fail(s.error());
    if (Status s = readFile(activitiesFile, *act, false); !s)
        return fail(s.error());
    return finish(std::move(log), QFileInfo(sensorsFile).absolutePath());
}

Result<EventLog> casas(const QString& file, const ImportOptions& options)
{
    static const QRegularExpression ws(QStringLiteral("\\s+"));
    static const QStringList onWords = {"ON", "OPEN", "PRESENT"};
    static const QStringList offWords = {"OFF", "CLOSE", "ABSENT"};
    auto lines = readLines(file);
    if (!lines)
        return fail(lines.error());
    EventLog log;
    log.format = QStringLiteral("CASAS");
    LineCheck check(file, options, log);
    QHash<QString, int> sensorIndex, activityIndex;
    std::map<int, Millis> openReading, openLabel;
    std::optional<Millis> last; // none before the first line: a log may start before 1970
    int lastLine = 0;           // the line `last` came from (1-based), named when a later one is earlier
    for (int n = 0; n < lines->size(); ++n) {
        const QString l = (*lines)[n].trimmed();
        if (l.isEmpty() || l.startsWith(QLatin1Char('#')))
            continue;
        const QStringList f = l.split(ws, Qt::SkipEmptyParts);
        const auto t = f.size() >= 4 ? isoTime(f[0], f[1]) : std::nullopt;
        QString wrong;
        if (f.size() < 4)
            wrong = QStringLiteral("expected date, time, sensor and value.");
        else if (!t)
            wrong = QStringLiteral("%1 is not a time like 2008-02-27 12:43:27.").arg(quoted(f[0], f[1]));
        else if (last && *t < *last)
            // The line it is compared with is named: the slip is often that one (a wrong year).
            wrong = QStringLiteral("%1 is earlier than line %2 (%3); the lines must be in time order.")
                        .arg(quoted(f[0], f[1]), QString::number(lastLine), housetime::format(*last));
        if (!wrong.isEmpty()) {
            if (!check.bad(n, wrong))
                return check.error();
            continue;
        }
        last = *t;
        lastLine = n + 1;
        const QString value = f[3].toUpper();
        const bool on = onWords.contains(value), off = offWords.contains(value);
        if (on || off) {
            if (!sensorIndex.contains(f[2])) {
                sensorIndex.insert(f[2], static_cast<int>(log.sensors.size()));
                log.sensors << f[2];
            }
            const int s = sensorIndex.value(f[2]);
            if (on && !openReading.count(s))
                openReading[s] = *t;
            else if (off && openReading.count(s)) {
                log.readings.push_back({s, openReading[s], *t});
                openReading.erase(s);
            }
        }
        if (f.size() >= 5) {
            const QString name = f[4];
            const QString mark = f.size() >= 6 ? f[5].toLower() : QString();
            if (!activityIndex.contains(name)) {
                activityIndex.insert(name, static_cast<int>(log.activities.size()));
                log.activities << name;
            }
            const int a = activityIndex.value(name);
            if (mark == QStringLiteral("begin"))
                openLabel[a] = *t;
            else if (mark == QStringLiteral("end") && openLabel.count(a)) {
                log.labels.push_back({a, openLabel[a], *t});
                openLabel.erase(a);
            } else if (mark.isEmpty()) {
                log.labels.push_back({a, *t, *t});
            }
        }
    }
    for (const auto& [s, start] : openReading)
        log.readings.push_back({s, start, last.value_or(start)}); // still on: ends with the log
    std::sort(log.labels.begin(), log.labels.end(),
              [](const Interval& a, const Interval& b) { return a.start < b.start; });
    if (log.readings.empty())
        return fail(
            QStringLiteral("%1 holds no sensor readings (lines such as \"2008-02-27 12:43:27 M08 ON\")%2.")
                .arg(fileName(file), check.skippedNote()));
    if (log.labels.empty())
        return fail(
            QStringLiteral("%1 holds no activity labels (lines such as \"... M08 ON Cooking begin\")%2.")
                .arg(fileName(file), check.skippedNote()));
    return finish(std::move(log), file);
}

} // namespace ts::learn::logimport
