// The log importers read public data sets faithfully (issue 19): sensor identity, tolerant reading with
// a report of every skipped line, strict refusal, periods that do not belong together, data set names.
#include "core/learning/eventlog.h"
#include "core/learning/slicer.h"
#include "core/util/timeutil.h"

#include <gtest/gtest.h>

using namespace ts;
using namespace ts::learn;

namespace {

QString testData(const char* name)
{
    return QStringLiteral(TEACHSHOW_TEST_DATA "/learning/") + QLatin1String(name);
}

} // namespace

TEST(UciAdlReaderTest, ASensorIsItsLocationTypeAndPlace)
{
    auto log = logimport::load(testData("uci-house"));
    ASSERT_TRUE(log.ok()) << log.error().toStdString();
    // Three door PIRs in three rooms are three sensors: 12 in all, as the file has.
    EXPECT_EQ(log->sensors.size(), 12);
    EXPECT_TRUE(log->sensors.contains(QStringLiteral("Door PIR Bedroom")));
    EXPECT_TRUE(log->sensors.contains(QStringLiteral("Door PIR Kitchen")));
    EXPECT_TRUE(log->sensors.contains(QStringLiteral("Door PIR Living")));
}

TEST(UciAdlReaderTest, BadLinesAreSkippedAndEveryOneIsReported)
{
    auto log = logimport::load(testData("uci-house"));
    ASSERT_TRUE(log.ok()) << log.error().toStdString();
    ASSERT_EQ(log->skipped.size(), 3u);
    for (size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(log->skipped[k].file, QStringLiteral("HouseT_ADLs.txt"));
        EXPECT_EQ(log->skipped[k].line, static_cast<int>(9 + k));
        EXPECT_TRUE(log->skipped[k].what.contains(QStringLiteral("before it starts")))
            << log->skipped[k].what.toStdString();
    }
    EXPECT_EQ(log->labels.size(), 6u);                                 // the good lines, all of them
    EXPECT_FALSE(log->activities.contains(QStringLiteral("Leaving"))); // only on a skipped line
}

TEST(UciAdlReaderTest, StrictRefusesAtTheFirstBadLine)
{
    auto log = logimport::load(testData("uci-house"), ImportOptions{true});
    ASSERT_FALSE(log.ok());
    EXPECT_EQ(log.error().left(24), QStringLiteral("HouseT_ADLs.txt, line 9:")) << log.error().toStdString();
}

TEST(UciAdlReaderTest, AnEmptyActivityFileIsNamed)
{
    auto log = logimport::load(testData("uci-empty"));
    ASSERT_FALSE(log.ok());
    EXPECT_TRUE(log.error().contains(QStringLiteral("Empty_ADLs.txt"))) << log.error().toStdString();
    EXPECT_TRUE(log.error().contains(QStringLiteral("no activities"))) << log.error().toStdString();
}

TEST(UciAdlReaderTest, FilesFromTwoPeriodsAreRefused)
{
    auto log = logimport::load(testData("uci-two-homes"));
    ASSERT_FALSE(log.ok());
    EXPECT_TRUE(log.error().contains(QStringLiteral("do not overlap"))) << log.error().toStdString();
    EXPECT_TRUE(log.error().contains(QStringLiteral("2011-11-28"))) << log.error().toStdString();
    EXPECT_TRUE(log.error().contains(QStringLiteral("2012-11-28"))) << log.error().toStdString();
}

TEST(UciAdlReaderTest, MostDaysWithoutActivitiesIsAWarning)
{
    auto log = logimport::load(testData("uci-sparse"));
    ASSERT_TRUE(log.ok()) << log.error().toStdString();
    ASSERT_EQ(log->warnings.size(), 1);
    EXPECT_TRUE(
        log->warnings[0].startsWith(QStringLiteral("4 of the 6 days with sensor readings have no activity")))
        << log->warnings[0].toStdString();
    auto good = logimport::load(testData("uci-house"));
    ASSERT_TRUE(good.ok());
    EXPECT_TRUE(good->warnings.isEmpty());
}

TEST(UciAdlReaderTest, TheDataSetIsNamedFromItsFolderAndHouse)
{
    auto log = logimport::load(testData("uci-house") + QStringLiteral("/"));
    ASSERT_TRUE(log.ok()) << log.error().toStdString();
    EXPECT_EQ(log->source, QStringLiteral("uci-house"));
    EXPECT_EQ(log->house, QStringLiteral("HouseT"));
    EXPECT_EQ(log->title(), QStringLiteral("uci-house (UCI ADL format, house HouseT)"));
}

TEST(KasterenReaderTest, AWrongEndIsQuotedAndTheLineSkipped)
{
    auto log = logimport::load(testData("kasteren-slips"));
    ASSERT_TRUE(log.ok()) << log.error().toStdString();
    EXPECT_EQ(log->source, QStringLiteral("kasteren-slips"));
    EXPECT_EQ(log->title(), QStringLiteral("kasteren-slips (van Kasteren format)"));
    ASSERT_EQ(log->skipped.size(), 2u);
    const SkippedLine& end = log->skipped[0];
    EXPECT_EQ(end.file, QStringLiteral("kasterenSenseData.txt"));
    EXPECT_EQ(end.line, 10);
    EXPECT_TRUE(end.what.contains(QStringLiteral("\"25-Fob-2008 10:37:04\""))) << end.what.toStdString();
    EXPECT_FALSE(end.what.contains(QStringLiteral("10:36:43"))) << end.what.toStdString(); // not the start
    EXPECT_EQ(log->skipped[1].file, QStringLiteral("kasterenActData.txt"));
    EXPECT_EQ(log->skipped[1].line, 10);
    EXPECT_TRUE(log->skipped[1].what.contains(QStringLiteral("id 9"))) << log->skipped[1].what.toStdString();
    EXPECT_EQ(log->readings.size(), 4u);
    EXPECT_EQ(log->labels.size(), 3u);

    auto strict = logimport::load(testData("kasteren-slips"), ImportOptions{true});
    ASSERT_FALSE(strict.ok());
    EXPECT_TRUE(
        strict.error().startsWith(QStringLiteral("kasterenSenseData.txt, line 10: the end \"25-Fob-2008")))
        << strict.error().toStdString();
}

TEST(CasasReaderTest, LinesOutOfOrderAreSkippedOrRefused)
{
    auto log = logimport::load(testData("casas-slips.txt"));
    ASSERT_TRUE(log.ok()) << log.error().toStdString();
    ASSERT_EQ(log->skipped.size(), 2u);
    EXPECT_EQ(log->skipped[0].line, 4);
    EXPECT_TRUE(log->skipped[0].what.contains(QStringLiteral("time order")));
    // The line it is compared with is named, since the slip may be that one.
    EXPECT_TRUE(log->skipped[0].what.contains(QStringLiteral("earlier than line 3 (2008-02-27 12:43:30)")))
        << log->skipped[0].what.toStdString();
    EXPECT_EQ(log->skipped[1].line, 5);
    EXPECT_EQ(log->source, QStringLiteral("casas-slips"));
    EXPECT_FALSE(logimport::load(testData("casas-slips.txt"), ImportOptions{true}).ok());
}

TEST(CasasReaderTest, ALogFromBefore1970IsReadInOrder)
{
    // The first line has no line before it: nothing can be out of order there, whatever its date.
    auto log = logimport::load(testData("casas-1969.txt"));
    ASSERT_TRUE(log.ok()) << log.error().toStdString();
    EXPECT_TRUE(log->skipped.empty()) << log->skipped.front().what.toStdString();
    EXPECT_EQ(log->readings.size(), 3u);
    EXPECT_EQ(log->labels.size(), 2u);
    EXPECT_EQ(housetime::format(log->firstTime()), QStringLiteral("1969-12-30 08:00:00"));
    // Two calendar days, both before 1970.
    EXPECT_EQ(housetime::format(log->lastTime()), QStringLiteral("1969-12-31 23:59:00"));
    EXPECT_EQ(log->dayCount(), 2);
    const SliceSet s = makeSlices(*log, SliceOptions{});
    EXPECT_EQ(s.dayName.size(), 2u);
    EXPECT_EQ(s.dayName.front(), QStringLiteral("1969-12-30"));
    EXPECT_EQ(s.dayName.back(), QStringLiteral("1969-12-31"));
}

TEST(CasasReaderTest, ATimeCenturiesAwayIsRefusedWithTheLineNamedNotLearntFrom)
{
    // A sensor switched off nine hundred years later: sliced into minutes, it would be 470 million slices.
    auto log = logimport::load(testData("casas-far-future.txt"));
    ASSERT_FALSE(log.ok());
    EXPECT_TRUE(log.error().contains(QStringLiteral("at most 1100 days"))) << log.error().toStdString();
    EXPECT_TRUE(log.error().contains(QStringLiteral("the reading of M001, from 2008-02-25 00:20:14 to "
                                                    "2908-02-25 00:25:14")))
        << log.error().toStdString();
}

TEST(CasasReaderTest, ThreeYearsAreJudged)
{
    EventLog log;
    log.sensors << QStringLiteral("Door");
    log.activities << QStringLiteral("Going out");
    const Millis t0 = *housetime::parse(QStringLiteral("2010-01-01 08:00:00"));
    const Millis last = t0 + (logimport::kMaxDays - 1) * kDay;
    log.readings.push_back({0, t0, t0 + kMinute});
    log.readings.push_back({0, last, last + kMinute});
    log.labels.push_back({0, t0, t0 + kMinute});
    log.labels.push_back({0, last, last + kMinute});
    EXPECT_EQ(log.dayCount(), logimport::kMaxDays);
    EXPECT_TRUE(logimport::checkPeriods(log).ok());
    log.readings.push_back({0, last + kDay, last + kDay + kMinute});
    EXPECT_FALSE(logimport::checkPeriods(log).ok());
}
