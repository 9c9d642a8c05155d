#include "core/learning/eventlog.h"

#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <limits>
#include <set>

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
    // From the smallest time, not 0: a log may end before 1970.
    Millis t = std::numeric_limits<Millis>::min();
    for (const Interval& i : readings)
        t = std::max(t, i.end);
    for (const Interval& i : labels)
        t = std::max(t, i.end);
    return t == std::numeric_limits<Millis>::min() ? 0 : t;
}

int EventLog::dayCount() const
{
    if (readings.empty() && labels.empty())
        return 0;
    const qint64 days = housetime::dayNumber(lastTime()) - housetime::dayNumber(firstTime()) + 1;
    return static_cast<int>(std::min<qint64>(days, std::numeric_limits<int>::max()));
}

QString EventLog::title() const
{
    QString details = QStringLiteral("%1 format").arg(format);
    if (!house.isEmpty())
        details += QStringLiteral(", house %1").arg(house);
    return QStringLiteral("%1 (%2)").arg(source, details);
}

namespace logimport {

namespace {

QString day(Millis t)
{
    return housetime::toDateTime(t).date().toString(Qt::ISODate);
}

std::set<qint64> daysOf(const std::vector<Interval>& intervals)
{
    std::set<qint64> out;
    for (const Interval& i : intervals)
        for (qint64 d = housetime::dayNumber(i.start); d <= housetime::dayNumber(i.end); ++d)
            out.insert(d);
    return out;
}

std::pair<Millis, Millis> span(const std::vector<Interval>& intervals)
{
    Millis from = std::numeric_limits<Millis>::max(), to = std::numeric_limits<Millis>::min();
    for (const Interval& i : intervals) {
        from = std::min(from, i.start);
        to = std::max(to, i.end);
    }
    return {from, to};
}

} // namespace

Status checkPeriods(EventLog& log)
{
    // Refused before anything counts days or slices minutes: one time far off (a year 2908 in a 2008
    // log) would otherwise make millions of days and hundreds of millions of slices.
    if (log.dayCount() > kMaxDays) {
        const Interval* longest = nullptr;
        bool isReading = true;
        for (const Interval& i : log.readings)
            if (!longest || i.end - i.start > longest->end - longest->start)
                longest = &i;
        for (const Interval& i : log.labels)
            if (!longest || i.end - i.start > longest->end - longest->start) {
                longest = &i;
                isReading = false;
            }
        const QString what = isReading
                                 ? QStringLiteral("the reading of %1").arg(log.sensors.value(longest->id))
                                 : QStringLiteral("the activity %1").arg(log.activities.value(longest->id));
        return fail(QStringLiteral("The data set spans %1 days (%2 to %3); at most %4 days (three years) can "
                                   "be judged. Is a time in it wrong? The longest line is %5, from %6 to %7.")
                        .arg(log.dayCount())
                        .arg(day(log.firstTime()), day(log.lastTime()))
                        .arg(kMaxDays)
                        .arg(what, housetime::format(longest->start), housetime::format(longest->end)));
    }
    if (log.readings.empty() || log.labels.empty())
        return {};
    const auto [sFrom, sTo] = span(log.readings);
    const auto [aFrom, aTo] = span(log.labels);
    if (aTo < sFrom || aFrom > sTo)
        return fail(
            QStringLiteral(
                "The sensor readings (%1 to %2) and the activities (%3 to %4) do not overlap in time; "
                "are the two files from the same home?")
                .arg(day(sFrom), day(sTo), day(aFrom), day(aTo)));
    const std::set<qint64> sensed = daysOf(log.readings), annotated = daysOf(log.labels);
    int unannotated = 0, unsensed = 0;
    for (qint64 d : sensed)
        unannotated += !annotated.count(d);
    for (qint64 d : annotated)
        unsensed += !sensed.count(d);
    if (2 * unannotated > static_cast<int>(sensed.size()))
        log.warnings << QStringLiteral("%1 of the %2 days with sensor readings have no activity annotated; "
                                       "the activity file may be from another period or home.")
                            .arg(unannotated)
                            .arg(sensed.size());
    if (2 * unsensed > static_cast<int>(annotated.size()))
        log.warnings << QStringLiteral("%1 of the %2 days with activities have no sensor readings; "
                                       "the sensor file may be from another period or home.")
                            .arg(unsensed)
                            .arg(annotated.size());
    return {};
}

Result<EventLog> load(const QString& path, const ImportOptions& options)
{
    const QFileInfo info(path);
    if (!info.exists())
        return fail(QStringLiteral("%1 does not exist.").arg(QDir::toNativeSeparators(path)));
    Result<EventLog> log = fail(QString());
    const QDir dir(path);
    if (!info.isDir()) { // a file, or a device or pipe, which the reading refuses
        log = casas(path, options);
    } else if (dir.exists(QStringLiteral("kasterenSenseData.txt"))) {
        log = kasteren(path, options);
    } else {
        const QStringList sensors = dir.entryList({QStringLiteral("*_Sensors.txt")}, QDir::Files);
        const QStringList adls = dir.entryList({QStringLiteral("*_ADLs.txt")}, QDir::Files);
        const QStringList events =
            dir.entryList({QStringLiteral("*.txt"), QStringLiteral("data")}, QDir::Files);
        if (!sensors.isEmpty() && !adls.isEmpty())
            log = uciAdl(dir.filePath(sensors.first()), dir.filePath(adls.first()), options);
        else if (events.size() == 1)
            log = casas(dir.filePath(events.first()), options);
        else
            return fail(
                QStringLiteral("%1 holds no data set this program knows (Kasteren, UCI ADL or CASAS).")
                    .arg(QDir::toNativeSeparators(path)));
    }
    return log;
}

} // namespace logimport
} // namespace ts::learn
