#include "core/util/timeutil.h"

#include "core/util/words.h"

#include <QLocale>
#include <QRegularExpression>
#include <cmath>

namespace ts::housetime {

Millis fromDateTime(const QDateTime& dt)
{
    return fromDateTime(dt.date(), dt.time());
}

Millis fromDateTime(const QDate& date, const QTime& time)
{
    return QDateTime(date, time, Qt::UTC).toMSecsSinceEpoch();
}

QDateTime toDateTime(Millis t)
{
    return QDateTime::fromMSecsSinceEpoch(t, Qt::UTC);
}

std::optional<Millis> parse(const QString& text)
{
    const QString s = text.trimmed();
    for (const char* fmt : {"yyyy-MM-dd HH:mm:ss", "yyyy-MM-ddTHH:mm:ss", "yyyy-MM-dd HH:mm",
                            "yyyy-MM-ddTHH:mm", "yyyy-MM-dd HH:mm:ss.zzz"}) {
        QDateTime dt = QDateTime::fromString(s, QString::fromLatin1(fmt));
        if (dt.isValid())
            return fromDateTime(dt.date(), dt.time());
    }
    QDate d = QDate::fromString(s, QStringLiteral("yyyy-MM-dd"));
    if (d.isValid())
        return fromDateTime(d, QTime(0, 0));
    return std::nullopt;
}

QString format(Millis t)
{
    return toDateTime(t).toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
}

QString formatTimeOfDay(Millis t)
{
    return toDateTime(t).toString(QStringLiteral("HH:mm:ss"));
}

int weekday(Millis t)
{
    return weekdayOfDay(dayNumber(t));
}

int weekdayOfDay(qint64 day)
{
    // Arithmetic rather than QDateTime: conditions ask this every tick. 1970-01-01 was a Thursday (4).
    return int(((day % 7 + 7) % 7 + 3) % 7) + 1;
}

Millis timeOfDay(Millis t)
{
    Millis r = t % kDay;
    return r < 0 ? r + kDay : r;
}

Millis startOfDay(Millis t)
{
    return t - timeOfDay(t);
}

qint64 dayNumber(Millis t)
{
    return (t - timeOfDay(t)) / kDay;
}

QString formatDuration(Millis d)
{
    // One and many: the seven languages of the window all make their plural this way for n >= 1.
    using words::Time;
    enum Unit { Second, Minute, Hour, Day };
    auto unit = [](qint64 n, Unit u) {
        switch (u) {
        case Second:
            return n == 1 ? Time::tr("1 second") : Time::tr("%1 seconds").arg(n);
        case Minute:
            return n == 1 ? Time::tr("1 minute") : Time::tr("%1 minutes").arg(n);
        case Hour:
            return n == 1 ? Time::tr("1 hour") : Time::tr("%1 hours").arg(n);
        case Day:
            break;
        }
        return n == 1 ? Time::tr("1 day") : Time::tr("%1 days").arg(n);
    };
    if (d < 0)
        d = -d;
    const qint64 seconds = d / kSecond;
    if (d % kSecond != 0) {
        // A part of a second is shown to the millisecond, so what is stored is what is read.
        const Millis part = d % kSecond;
        const int decimals = part % 100 == 0 ? 1 : part % 10 == 0 ? 2 : 3;
        return Time::tr("%1 seconds").arg(QLocale().toString(double(d) / kSecond, 'f', decimals));
    }
    if (seconds % 60 != 0)
        return unit(seconds, Second);
    const qint64 minutes = seconds / 60;
    if (minutes % 60 != 0) {
        if (minutes < 120)
            return unit(minutes, Minute);
        return Time::tr("%1 %2", "hours and minutes: 2 hours 30 minutes")
            .arg(unit(minutes / 60, Hour), unit(minutes % 60, Minute));
    }
    const qint64 hours = minutes / 60;
    if (hours >= 48 && hours % 24 == 0)
        return unit(hours / 24, Day);
    return unit(hours, Hour);
}

ParsedDuration parseDuration(const QString& text, Millis max)
{
    using P = ParsedDuration::Problem;
    // "ms" before "m": with "m" first, "1500ms" read as 1500 minutes and then failed on the "s".
    static const QRegularExpression part(QStringLiteral("\\s*(\\d+)(?:\\.(\\d+))?\\s*(ms|d|h|m|s)\\s*"));
    const QString t = text.toLower();
    if (t.trimmed().isEmpty())
        return {P::NotADuration};
    Millis total = 0;
    qsizetype pos = 0;
    while (pos < t.size()) {
        const auto m = part.match(t, pos, QRegularExpression::NormalMatch,
                                  QRegularExpression::AnchorAtOffsetMatchOption);
        if (!m.hasMatch() || m.capturedLength() == 0)
            return {P::NotADuration};
        pos = m.capturedEnd();
        const QString u = m.captured(3);
        const Millis unit = u == QLatin1String("d")   ? kDay
                            : u == QLatin1String("h") ? kHour
                            : u == QLatin1String("m") ? kMinute
                            : u == QLatin1String("s") ? kSecond
                                                      : 1;
        // Whole part: more digits than any limit has means too long, before it can overflow.
        const QString whole = m.captured(1);
        if (whole.size() > 12)
            return {P::TooLong};
        const Millis n = whole.toLongLong();
        if (n > max / unit + 1)
            return {P::TooLong};
        total += n * unit;
        // Fraction, exactly: "1.5s" is 1500 ms; "1.0005s" is not a whole number of milliseconds.
        const QString frac = m.captured(2);
        if (!frac.isEmpty()) {
            if (frac.size() > 9)
                return {P::NotWholeMilliseconds};
            Millis scale = 1;
            for (int i = 0; i < frac.size(); ++i)
                scale *= 10;
            const Millis f = frac.toLongLong() * unit;
            if (f % scale != 0)
                return {P::NotWholeMilliseconds};
            total += f / scale;
        }
        if (total > max)
            return {P::TooLong};
    }
    return {P::None, total};
}

ParsedDuration durationFromNumber(double ms, Millis max)
{
    using P = ParsedDuration::Problem;
    if (!std::isfinite(ms) || ms > double(max))
        return {P::TooLong};
    if (ms != std::floor(ms))
        return {P::NotWholeMilliseconds};
    return {P::None, Millis(ms)};
}

QString durationText(Millis d)
{
    if (d < 0)
        return QLatin1Char('-') + durationText(-d);
    if (d % kHour == 0 && d > 0)
        return QStringLiteral("%1h").arg(d / kHour);
    if (d % kMinute == 0 && d > 0)
        return QStringLiteral("%1m").arg(d / kMinute);
    if (d % kSecond == 0)
        return QStringLiteral("%1s").arg(d / kSecond);
    QString frac = QStringLiteral("%1").arg(d % kSecond, 3, 10, QLatin1Char('0'));
    while (frac.endsWith(QLatin1Char('0')))
        frac.chop(1);
    return QStringLiteral("%1.%2s").arg(d / kSecond).arg(frac);
}

std::optional<Millis> parseTimeOfDay(const QString& text)
{
    static const QRegularExpression re(
        QStringLiteral("^\\s*(\\d{1,2})(?:[:.](\\d{2}))?(?::(\\d{2}))?\\s*(am|pm|a\\.m\\.|p\\.m\\.)?\\s*$"),
        QRegularExpression::CaseInsensitiveOption);
    const auto m = re.match(text);
    if (!m.hasMatch())
        return std::nullopt;
    int h = m.captured(1).toInt();
    const int min = m.captured(2).isEmpty() ? 0 : m.captured(2).toInt();
    const int sec = m.captured(3).isEmpty() ? 0 : m.captured(3).toInt();
    const QString suffix = m.captured(4).toLower();
    if (!suffix.isEmpty()) {
        if (h < 1 || h > 12)
            return std::nullopt;
        const bool pm = suffix.startsWith(QLatin1Char('p'));
        if (h == 12)
            h = pm ? 12 : 0;
        else if (pm)
            h += 12;
    } else if (m.captured(2).isEmpty()) {
        return std::nullopt; // a bare "17" is too ambiguous to accept
    }
    if (h > 23 || min > 59 || sec > 59)
        return std::nullopt;
    return h * kHour + min * kMinute + sec * kSecond;
}

} // namespace ts::housetime
