#include "core/clock/clock.h"
#include "support/testdb.h"

#include <QThread>
#include <gtest/gtest.h>

using namespace ts;

TEST(Clock, SteppedClockMovesOnlyWhenAdvanced)
{
    Clock c = Clock::stepped(test::at("2026-12-14 08:00"));
    const Millis t0 = c.now();
    QThread::msleep(5);
    EXPECT_EQ(c.now(), t0);
    c.advance(1500);
    EXPECT_EQ(c.now(), t0 + 1500);
    c.advance(-10); // never backwards
    EXPECT_EQ(c.now(), t0 + 1500);
}

TEST(Clock, WeekdayAndDateRollOverAtMidnight)
{
    Clock c = Clock::stepped(test::at("2026-12-20 23:59:59")); // a Sunday
    EXPECT_EQ(c.weekday(), 7);
    c.advance(kSecond);
    EXPECT_EQ(c.weekday(), 1);
    EXPECT_EQ(c.timeOfDay(), 0);
    EXPECT_EQ(c.dateTime().date(), QDate(2026, 12, 21));
    // and over the end of a year
    c.jumpTo(test::at("2026-12-31 23:59:59"));
    c.advance(kSecond);
    EXPECT_EQ(c.dateTime().date(), QDate(2027, 1, 1));
}

TEST(Clock, SimulatedClockRunsAtItsFactor)
{
    Clock c = Clock::simulated(test::at("2026-12-14 08:00"), 600.0);
    const Millis t0 = c.now();
    QThread::msleep(50);
    const Millis elapsed = c.now() - t0;
    EXPECT_GE(elapsed, 600 * 45); // 50 ms of real time is ~30 s of house time at 600x
    EXPECT_LT(elapsed, 600 * 2000);
}

TEST(Clock, PauseFreezesAndResumeContinuesFromThere)
{
    Clock c = Clock::simulated(test::at("2026-12-14 08:00"), 60.0);
    c.pause();
    const Millis frozen = c.now();
    QThread::msleep(20);
    EXPECT_EQ(c.now(), frozen);
    EXPECT_TRUE(c.isPaused());
    c.resume();
    QThread::msleep(20);
    EXPECT_GT(c.now(), frozen);
    EXPECT_LT(c.now(), frozen + 60 * 1000); // continued from where it stopped, not from the wall clock
}

TEST(Clock, FactorChangeKeepsTheCurrentTime)
{
    Clock c = Clock::simulated(test::at("2026-12-14 08:00"), 1.0);
    c.pause();
    const Millis t = c.now();
    EXPECT_TRUE(c.setFactor(600));
    EXPECT_EQ(c.now(), t);
    EXPECT_FALSE(c.setFactor(0));
    EXPECT_FALSE(c.setFactor(-5));
    EXPECT_EQ(c.factor(), 600);
}

TEST(Clock, JumpGoesToTheChosenTime)
{
    Clock c = Clock::simulated(test::at("2026-12-14 08:00"), 10.0);
    c.pause();
    c.jumpTo(test::at("2026-12-17 16:00"));
    EXPECT_EQ(c.now(), test::at("2026-12-17 16:00"));
    EXPECT_EQ(c.weekday(), 4);
}

TEST(Clock, RealClockFollowsTheWallClock)
{
    Clock c;
    const Millis wall = housetime::fromDateTime(QDateTime::currentDateTime());
    EXPECT_LE(std::abs(c.now() - wall), 1000);
    EXPECT_FALSE(c.setFactor(10)); // real time cannot be sped up
}
