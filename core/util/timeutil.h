#pragma once
// House time. Every time in Teach Me - Show Me is "house local time": milliseconds since
// 1970-01-01 00:00 on the house's wall clock, with no time zone or daylight saving applied.
// A diary entry "every day at 17:00" therefore fires at 17:00 on every day, including the days
// the clocks change, and a simulated week is the same on every machine. The real-time clock
// converts the machine's local time into this form.

#include <QDateTime>
#include <QString>
#include <limits>
#include <optional>

namespace ts {

using Millis = qint64;

constexpr Millis kSecond = 1000;
constexpr Millis kMinute = 60 * kSecond;
constexpr Millis kHour = 60 * kMinute;
constexpr Millis kDay = 24 * kHour;
/// "Not by itself": no time at which something would change (the latest time there is).
constexpr Millis kNever = std::numeric_limits<Millis>::max();

namespace housetime {

/// The house time of a wall-clock date and time (the date-time's fields are taken as they read).
Millis fromDateTime(const QDateTime& dt);
Millis fromDateTime(const QDate& date, const QTime& time);
/// A QDateTime (spec UTC, used as a plain wall clock) for a house time.
QDateTime toDateTime(Millis t);
/// Parses "2026-12-14 08:00", "2026-12-14T08:00:30" or "2026-12-14"; nothing when it is not a real time.
std::optional<Millis> parse(const QString& text);
/// "2026-12-14 08:00:00".
QString format(Millis t);
/// "08:00:00".
QString formatTimeOfDay(Millis t);
/// 1 = Monday ... 7 = Sunday.
int weekday(Millis t);
/// The weekday (1 = Monday ... 7 = Sunday) of day number `day` (see dayNumber).
int weekdayOfDay(qint64 day);
/// Milliseconds since the last midnight.
Millis timeOfDay(Millis t);
/// The midnight at the start of t's day.
Millis startOfDay(Millis t);
/// Whole days since 1970-01-01 (for "every N days").
qint64 dayNumber(Millis t);
/// "1 minute", "90 minutes", "2 hours", "30 seconds", "1.5 seconds", "1 hour 30 minutes": every
/// duration parseDuration() accepts is shown exactly (a part of a second to the millisecond).
QString formatDuration(Millis d);

/// A duration as written in files: "30s", "1.5s", "500ms", "5m", "1h30m", "2d" (units d, h, m, s, ms,
/// in any order, each part may have decimals). The one parser of every duration field.
struct ParsedDuration
{
    enum class Problem { None, NotADuration, TooLong, NotWholeMilliseconds };
    Problem problem = Problem::None;
    Millis value = 0;
};
/// `text` as a duration; longer than `max` is TooLong (checked before any arithmetic can overflow).
ParsedDuration parseDuration(const QString& text, Millis max);
/// A number of milliseconds (a JSON number): negative values are the caller's to refuse.
ParsedDuration durationFromNumber(double ms, Millis max);
/// The file form of a duration, the inverse of parseDuration: "90m", "2h", "30s", "1.5s", "0.25s".
QString durationText(Millis d);
/// Parses "17:00", "5pm", "12:30pm", "7.30" into a time of day; nothing for "25:61".
std::optional<Millis> parseTimeOfDay(const QString& text);

} // namespace housetime
} // namespace ts
