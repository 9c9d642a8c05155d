#include "core/util/timeutil.h"
#include "support/testdb.h"

#include <QLocale>
#include <QSet>
#include <gtest/gtest.h>

using namespace ts;

TEST(HouseTime, ParsesAndFormatsWallClockTimes)
{
    const Millis t = test::at("2026-12-14 17:30:05");
    EXPECT_EQ(housetime::format(t), QStringLiteral("2026-12-14 17:30:05"));
    EXPECT_EQ(housetime::weekday(t), 1); // a Monday
    EXPECT_EQ(housetime::timeOfDay(t), 17 * kHour + 30 * kMinute + 5 * kSecond);
    EXPECT_EQ(housetime::startOfDay(t), test::at("2026-12-14 00:00"));
    EXPECT_EQ(housetime::dayNumber(t + kDay), housetime::dayNumber(t) + 1);
}

TEST(HouseTime, RefusesImpossibleDates)
{
    EXPECT_FALSE(housetime::parse(QStringLiteral("2026-02-30 10:00")).has_value());
    EXPECT_FALSE(housetime::parse(QStringLiteral("2026-12-14 25:61")).has_value());
    EXPECT_FALSE(housetime::parse(QStringLiteral("tomorrow")).has_value());
}

TEST(HouseTime, TimeOfDayAcceptsWhatPeopleWrite)
{
    EXPECT_EQ(housetime::parseTimeOfDay(QStringLiteral("17:00")), 17 * kHour);
    EXPECT_EQ(housetime::parseTimeOfDay(QStringLiteral("5pm")), 17 * kHour);
    EXPECT_EQ(housetime::parseTimeOfDay(QStringLiteral("12:30pm")), 12 * kHour + 30 * kMinute);
    EXPECT_EQ(housetime::parseTimeOfDay(QStringLiteral("12am")), 0);
    EXPECT_EQ(housetime::parseTimeOfDay(QStringLiteral("7.30")), 7 * kHour + 30 * kMinute);
    EXPECT_FALSE(housetime::parseTimeOfDay(QStringLiteral("25:61")).has_value());
    EXPECT_FALSE(housetime::parseTimeOfDay(QStringLiteral("13pm")).has_value());
    EXPECT_FALSE(housetime::parseTimeOfDay(QStringLiteral("")).has_value());
    EXPECT_FALSE(housetime::parseTimeOfDay(QStringLiteral("'; DROP TABLE sensors; --")).has_value());
}

TEST(HouseTime, DurationsReadAsPeopleSayThem)
{
    EXPECT_EQ(housetime::formatDuration(kMinute), QStringLiteral("1 minute"));
    EXPECT_EQ(housetime::formatDuration(30 * kSecond), QStringLiteral("30 seconds"));
    EXPECT_EQ(housetime::formatDuration(90 * kMinute), QStringLiteral("90 minutes"));
    EXPECT_EQ(housetime::formatDuration(2 * kHour), QStringLiteral("2 hours"));
    EXPECT_EQ(housetime::formatDuration(150 * kMinute), QStringLiteral("2 hours 30 minutes"));
    EXPECT_EQ(housetime::formatDuration(kHour), QStringLiteral("1 hour"));
    EXPECT_EQ(housetime::formatDuration(3 * kDay), QStringLiteral("3 days"));
}

// Issue 11, item 2: "1500ms" was read as 1500 minutes and then refused, so a reminder repeating
// after 1.5 s made a condition that did not read back, and saving it crashed.
TEST(HouseTime, EveryDurationRoundTripsThroughItsFileForm)
{
    using P = housetime::ParsedDuration::Problem;
    const Millis max = 366 * kDay;
    const QLocale before;
    QLocale::setDefault(QLocale::c()); // the decimal point of the English text below
    EXPECT_EQ(housetime::parseDuration(QStringLiteral("1500ms"), max).value, 1500);
    EXPECT_EQ(housetime::parseDuration(QStringLiteral("1500ms"), max).problem, P::None);
    EXPECT_EQ(housetime::parseDuration(QStringLiteral("1.5s"), max).value, 1500);
    EXPECT_EQ(housetime::parseDuration(QStringLiteral("1m1.5s"), max).value, 61500);
    EXPECT_EQ(housetime::parseDuration(QStringLiteral("0.5s"), max).value, 500);
    EXPECT_EQ(housetime::parseDuration(QStringLiteral(" 1h 30m "), max).value, 90 * kMinute);
    EXPECT_EQ(housetime::parseDuration(QStringLiteral("1.0005s"), max).problem, P::NotWholeMilliseconds);
    EXPECT_EQ(housetime::parseDuration(QStringLiteral("5min"), max).problem, P::NotADuration);
    EXPECT_EQ(housetime::parseDuration(QStringLiteral("99999999999999999999d"), max).problem, P::TooLong);
    EXPECT_EQ(housetime::parseDuration(QStringLiteral("367d"), max).problem, P::TooLong);
    EXPECT_EQ(housetime::durationFromNumber(1500.5, max).problem, P::NotWholeMilliseconds);
    EXPECT_EQ(housetime::durationFromNumber(1500, max).value, 1500);
    QSet<QString> shown;
    for (Millis d :
         {Millis(1), Millis(10), Millis(250), Millis(500), Millis(999), Millis(1000), Millis(1500),
          Millis(61500), Millis(60000), 90 * kMinute, 2 * kHour, 25 * kHour + 1, 366 * kDay, 3 * kDay + 7}) {
        const QString text = housetime::durationText(d);
        const auto back = housetime::parseDuration(text, max);
        EXPECT_EQ(back.problem, P::None) << text.toStdString();
        EXPECT_EQ(back.value, d) << text.toStdString();
        // Shown to the person: different durations never read the same.
        EXPECT_FALSE(shown.contains(housetime::formatDuration(d)))
            << housetime::formatDuration(d).toStdString();
        shown.insert(housetime::formatDuration(d));
    }
    EXPECT_EQ(housetime::durationText(1500), QStringLiteral("1.5s"));
    EXPECT_EQ(housetime::formatDuration(1500), QStringLiteral("1.5 seconds"));
    EXPECT_EQ(housetime::formatDuration(250), QStringLiteral("0.25 seconds"));
    EXPECT_EQ(housetime::formatDuration(61500), QStringLiteral("61.5 seconds"));
    QLocale::setDefault(before);
}

// Issue 18 item 3: one weekday rule. The arithmetic the conditions use every tick agrees with the
// calendar on every day of two centuries, before and after 1970.
TEST(TimeUtil, WeekdayArithmeticAgreesWithTheCalendar)
{
    const QDate first(1900, 1, 1);
    for (int i = 0; i < 200 * 366; i += 1) {
        const QDate d = first.addDays(i);
        const Millis t = housetime::fromDateTime(d, QTime(12, 0));
        ASSERT_EQ(housetime::weekday(t), d.dayOfWeek()) << d.toString(Qt::ISODate).toStdString();
        ASSERT_EQ(housetime::weekdayOfDay(housetime::dayNumber(t)), d.dayOfWeek());
    }
}
