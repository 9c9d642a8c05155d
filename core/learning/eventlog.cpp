#include "learning/eventlog.h"

#include "util/jsonfile.h"
#include "util/plaintext.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QMap>
#include <QRegularExpression>
#include <QStringDecoder>

#include <algorithm>
#include <map>

namespace ts::learn {

Millis EventLog::firstTime() const
{
    Millis t = std::numeric_limits<Millis>::max();
    for (const Interval& i : readings)
        t = std::min(t, i.start);
    for (const Interval& i : labels)
        t = std::min(t, i.start);
    return t == std::numeric_limits<Millis>::max() ? 0 : t;
}

Millis EventLog::lastTime() const
{
    Millis t = 0;
    for (const Interval& i : readings)
        t = std::max(t, i.end);
    for (const Interval& i : labels)
        t = std::max(t, i.end);
    return t;
}

namespace logimport {

namespace {

Error lineError(const QString& path, int line, const QString& what);

constexpr int kMaxDataSetMegabytes = 128;

/// The file's lines: UTF-8 when it is valid UTF-8 (names in any script), else Latin-1 (older files).
/// A folder, or a line holding a NUL or another control character (a binary file), is refused.
Result<QStringList> readLines(const QString& path)
{
    if (QFileInfo(path).isDir())
        return fail(QStringLiteral("%1 is a folder, not a file; please choose the file inside it.")
                        .arg(QFileInfo(path).fileName()));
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
            return lineError(path, n, QStringLiteral("this line has a character that cannot be read (such as a NUL); "
                                                     "is this a text file?"));
    }
    return lines;
}

Error lineError(const QString& path, int line, const QString& what)
{
    return fail(QStringLiteral("%1, line %2: %3").arg(QFileInfo(path).fileName(), QString::number(line + 1), what));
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
        ms = static_cast<int>(QStringLiteral("0.%1").arg(t.mid(dot + 1)).toDouble() * 1000);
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
                             std::vector<Interval>& out)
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
        if (f.size() < 5)
            return lineError(path, n, QStringLiteral("expected a start, an end and an id."));
        const auto start = kasterenTime(f[0], f[1]);
        const auto end = kasterenTime(f[2], f[3]);
        bool okId = false;
        const int id = f[4].toInt(&okId);
        if (!start || !end)
            return lineError(path, n, QStringLiteral("\"%1 %2\" is not a time like 25-Feb-2008 09:37:20.").arg(f[0].left(30), f[1].left(30)));
        if (!okId || !index.contains(id))
            return lineError(path, n, QStringLiteral("id %1 is not in the file's list.").arg(f[4].left(30)));
        if (*end < *start)
            return lineError(path, n, QStringLiteral("it ends before it starts."));
        out.push_back({index.value(id), *start, *end});
    }
    if (out.empty())
        return fail(QStringLiteral("%1 holds no readings.").arg(QFileInfo(path).fileName()));
    return {};
}

} // namespace

Result<EventLog> kasteren(const QString& folder)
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
    log.source = QStringLiteral("van Kasteren 2008");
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
    if (log.sensors.isEmpty() || log.activities.isEmpty())
        return fail(QStringLiteral("The Kasteren files do not list their sensors and activities."));
    if (Status s = readKasterenIntervals(senseFile, *sense, sensorIndex, log.readings); !s)
        return fail(s.error());
    if (Status s = readKasterenIntervals(actFile, *act, activityIndex, log.labels); !s)
        return fail(s.error());
    return log;
}

Result<EventLog> uciAdl(const QString& sensorsFile, const QString& activitiesFile)
{
    static const QRegularExpression tabs(QStringLiteral("\\t+"));
    auto sense = readLines(sensorsFile);
    if (!sense)
        return fail(sense.error());
    auto act = readLines(activitiesFile);
    if (!act)
        return fail(act.error());
    EventLog log;
    log.source = QStringLiteral("UCI ADL binary sensors");
    QHash<QString, int> sensorIndex, activityIndex;
    auto readFile = [&](const QString& path, const QStringList& lines, bool sensors) -> Status {
        for (int n = 0; n < lines.size(); ++n) {
            const QString l = lines[n].trimmed();
            if (l.isEmpty() || l.startsWith(QStringLiteral("Start")) || l.startsWith(QStringLiteral("---")))
                continue;
            QStringList f = l.split(tabs, Qt::SkipEmptyParts);
            for (QString& x : f)
                x = x.trimmed();
            // "date time" may be split by a tab or a space.
            QStringList flat;
            for (const QString& x : f)
                flat << x.split(QLatin1Char(' '), Qt::SkipEmptyParts);
            if (flat.size() < (sensors ? 7 : 5))
                return lineError(path, n, sensors ? QStringLiteral("expected start, end, location, type and place.")
                                                  : QStringLiteral("expected start, end and activity."));
            const auto start = isoTime(flat[0], flat[1]);
            const auto end = isoTime(flat[2], flat[3]);
            if (!start || !end)
                return lineError(path, n, QStringLiteral("\"%1 %2\" is not a time like 2011-11-28 02:27:59.").arg(flat[0].left(30), flat[1].left(30)));
            if (*end < *start)
                return lineError(path, n, QStringLiteral("it ends before it starts."));
            const QString name = sensors ? QStringLiteral("%1 %2").arg(flat[4], flat[5]) : flat.mid(4).join(' ');
            QHash<QString, int>& index = sensors ? sensorIndex : activityIndex;
            QStringList& names = sensors ? log.sensors : log.activities;
            if (!index.contains(name)) {
                index.insert(name, static_cast<int>(names.size()));
                names << name;
            }
            (sensors ? log.readings : log.labels).push_back({index.value(name), *start, *end});
        }
        return {};
    };
    if (Status s = readFile(sensorsFile, *sense, true); !s)
        return fail(s.error());
    if (Status s = readFile(activitiesFile, *act, false); !s)
        return fail(s.error());
    if (log.readings.empty() || log.labels.empty())
        return fail(QStringLiteral("The UCI files hold no readings or no activities."));
    return log;
}

Result<EventLog> casas(const QString& file)
{
    static const QRegularExpression ws(QStringLiteral("\\s+"));
    static const QStringList onWords = {"ON", "OPEN", "PRESENT"};
    static const QStringList offWords = {"OFF", "CLOSE", "ABSENT"};
    auto lines = readLines(file);
    if (!lines)
        return fail(lines.error());
    EventLog log;
    log.source = QStringLiteral("CASAS events");
    QHash<QString, int> sensorIndex, activityIndex;
    std::map<int, Millis> openReading, openLabel;
    Millis last = 0;
    for (int n = 0; n < lines->size(); ++n) {
        const QString l = (*lines)[n].trimmed();
        if (l.isEmpty() || l.startsWith(QLatin1Char('#')))
            continue;
        const QStringList f = l.split(ws, Qt::SkipEmptyParts);
        if (f.size() < 4)
            return lineError(file, n, QStringLiteral("expected date, time, sensor and value."));
        const auto t = isoTime(f[0], f[1]);
        if (!t)
            return lineError(file, n, QStringLiteral("\"%1 %2\" is not a time like 2008-02-27 12:43:27.").arg(f[0].left(30), f[1].left(30)));
        if (*t < last)
            return lineError(file, n, QStringLiteral("the lines must be in time order."));
        last = *t;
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
        log.readings.push_back({s, start, last});
    std::sort(log.labels.begin(), log.labels.end(), [](const Interval& a, const Interval& b) { return a.start < b.start; });
    if (log.readings.empty() || log.labels.empty())
        return fail(QStringLiteral("%1 holds no sensor readings or no activity labels.").arg(QFileInfo(file).fileName()));
    return log;
}

Result<EventLog> load(const QString& path)
{
    const QFileInfo info(path);
    if (!info.exists())
        return fail(QStringLiteral("%1 does not exist.").arg(QDir::toNativeSeparators(path)));
    if (!info.isDir()) // a file, or a device or pipe, which the reading refuses
        return casas(path);
    const QDir dir(path);
    if (dir.exists(QStringLiteral("kasterenSenseData.txt")))
        return kasteren(path);
    const QStringList sensors = dir.entryList({QStringLiteral("*_Sensors.txt")}, QDir::Files);
    const QStringList adls = dir.entryList({QStringLiteral("*_ADLs.txt")}, QDir::Files);
    if (!sensors.isEmpty() && !adls.isEmpty())
        return uciAdl(dir.filePath(sensors.first()), dir.filePath(adls.first()));
    const QStringList events = dir.entryList({QStringLiteral("*.txt"), QStringLiteral("data")}, QDir::Files);
    if (events.size() == 1)
        return casas(dir.filePath(events.first()));
    return fail(QStringLiteral("%1 holds no data set this program knows (Kasteren, UCI ADL or CASAS).")
                    .arg(QDir::toNativeSeparators(path)));
}

} // namespace logimport
} // namespace ts::learn
