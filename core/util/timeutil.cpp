#include "util/timeutil.h"

#include <QRegularExpression>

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
    for (const char* fmt : {"yyyy-MM-dd HH:mm:ss", "yyyy-MM-ddTHH:mm:ss", "yyyy-MM-dd HH:mm", "yyyy-MM-ddTHH:mm",
                            "yyyy-MM-dd HH:mm:ss.zzz"}) {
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
    return toDateTime(t).date().dayOfWeek();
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
    auto unit = [](qint64 n, const char* one, const char* many) {
        return n == 1 ? QStringLiteral("1 %1").arg(QLatin1String(one))
                      : QStringLiteral("%1 %2").arg(n).arg(QLatin1String(many));
    };
    if (d < 0)
        d = -d;
    const qint64 seconds = d / kSecond;
    if (seconds % 60 != 0)
        return unit(seconds, "second", "seconds");
    const qint64 minutes = seconds / 60;
    if (minutes % 60 != 0) {
        if (minutes < 120)
            return unit(minutes, "minute", "minutes");
        return unit(minutes / 60, "hour", "hours") + QLatin1Char(' ') + unit(minutes % 60, "minute", "minutes");
    }
    const qint64 hours = minutes / 60;
    if (hours >= 48 && hours % 24 == 0)
        return unit(hours / 24, "day", "days");
    return unit(hours, "hour", "hours");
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
