#include "support/testdb.h"
#include "util/timeutil.h"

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
