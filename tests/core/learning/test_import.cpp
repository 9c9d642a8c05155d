#include "core/learning/evalreport.h"
#include "core/learning/evaluator.h"
#include "core/learning/eventlog.h"
#include "support/testdb.h"

#include <QDir>
#include <QFile>
#include <QJsonObject>
#include <QTemporaryDir>
#include <atomic>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::learn;

namespace {

/// ${TEACHSHOW_SOURCE_DIR}/../shared/data (where CI has it), or $TEACHSHOW_SHARED_DATA when set.
QString kasterenDir()
{
    const QString over = qEnvironmentVariable("TEACHSHOW_SHARED_DATA");
    const QString base = over.isEmpty() ? QStringLiteral(TEACHSHOW_SOURCE_DIR "/../shared/data") : over;
    return base + QStringLiteral("/kasteren-2008");
}
QString testData(const char* name)
{
    return QStringLiteral(TEACHSHOW_TEST_DATA "/learning/") + QLatin1String(name);
}

} // namespace

TEST(KasterenImportTest, ParsesTheRealFiles)
{
    if (!QDir(kasterenDir()).exists())
        GTEST_SKIP() << "The van Kasteren 2008 data set is not at " << kasterenDir().toStdString();
    auto log = logimport::load(kasterenDir());
    ASSERT_TRUE(log.ok()) << log.error().toStdString();
    EXPECT_EQ(log->sensors.size(), 14);
    EXPECT_EQ(log->activities.size(), 7);
    EXPECT_EQ(log->readings.size(), 1319u); // the count SOURCE.md gives
    EXPECT_EQ(log->labels.size(), 245u);
    EXPECT_TRUE(log->sensors.contains(QStringLiteral("Microwave")));
    EXPECT_TRUE(log->activities.contains(QStringLiteral("go to bed")));
    EXPECT_EQ(housetime::format(log->firstTime()), QStringLiteral("2008-02-25 00:20:14"));
}

TEST(KasterenImportTest, AQuickEvaluationBeatsTheMajorityClass)
{
    if (!QDir(kasterenDir()).exists())
        GTEST_SKIP() << "The van Kasteren 2008 data set is not at " << kasterenDir().toStdString();
    auto log = logimport::load(kasterenDir());
    ASSERT_TRUE(log.ok());
    SliceOptions so;
    so.representation = Representation::LastFired;
    const SliceSet slices = makeSlices(*log, so);
    EXPECT_EQ(slices.dayName.size(), 28u);
    EvalOptions eo;
    eo.boost.trials = 3;
    eo.maxFolds = 5;
    auto r = leaveOneDayOut(slices, eo);
    ASSERT_TRUE(r.ok()) << r.error().toStdString();
    EXPECT_EQ(r->folds, 5);
    EXPECT_GT(r->sliceAccuracy, r->majority + 0.1);
    EXPECT_GT(r->classAccuracy, 1.0 / slices.data.classCount());
    ASSERT_EQ(r->roc.size(), static_cast<size_t>(slices.data.classCount()));
    EXPECT_DOUBLE_EQ(r->roc[1].back().tpr, 1.0); // threshold 0 takes everything
}

TEST(LogImportTest, ReadsTheUciAdlFormat)
{
    auto log = logimport::load(testData("uci"));
    ASSERT_TRUE(log.ok()) << log.error().toStdString();
    EXPECT_EQ(log->sensors,
              (QStringList{"Bed Pressure Bedroom", "Cabinet Magnetic Bathroom", "Basin PIR Bathroom"}));
    EXPECT_EQ(log->activities, (QStringList{"Sleeping", "Grooming"}));
    EXPECT_EQ(log->readings.size(), 5u);
    EXPECT_EQ(log->labels.size(), 4u);
    const SliceSet s = makeSlices(*log, SliceOptions{});
    EXPECT_EQ(s.dayName.size(), 2u);
}

TEST(LogImportTest, ReadsCasasEventLines)
{
    auto log = logimport::load(testData("casas-sample.txt"));
    ASSERT_TRUE(log.ok()) << log.error().toStdString();
    EXPECT_EQ(log->sensors, (QStringList{"M08", "D07", "M15"})); // the temperature is skipped
    EXPECT_EQ(log->activities, (QStringList{"Meal_Preparation", "Sleeping"}));
    ASSERT_EQ(log->labels.size(), 2u);
    EXPECT_EQ(log->labels[0].end - log->labels[0].start, 6 * kMinute + 32584);
    EXPECT_EQ(log->readings.size(), 4u);
}

TEST(LogImportTest, AMalformedLineIsNamed)
{
    QTemporaryDir dir;
    QFile f(dir.filePath(QStringLiteral("events.txt")));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("2008-02-27 12:43:27 M08 ON\n2008-02-31 12:43:28 M08 OFF\n");
    f.close();
    auto log = logimport::load(f.fileName());
    ASSERT_FALSE(log.ok());
    EXPECT_TRUE(log.error().contains(QStringLiteral("line 2"))) << log.error().toStdString();
}

TEST(SlicerTest, TheThreeRepresentations)
{
    EventLog log;
    log.sensors = {QStringLiteral("Door"), QStringLiteral("Fridge")};
    log.activities = {QStringLiteral("Cooking")};
    const Millis t0 = test::at("2026-01-05 10:00");
    // Door on for minutes 0-2; fridge opens in minute 3 for 10 s.
    log.readings = {{0, t0 + 10 * kSecond, t0 + 2 * kMinute + 5 * kSecond},
                    {1, t0 + 3 * kMinute, t0 + 3 * kMinute + 10 * kSecond}};
    log.labels = {{0, t0 + 3 * kMinute, t0 + 4 * kMinute}};
    SliceOptions o;
    const SliceSet raw = makeSlices(log, o);
    ASSERT_EQ(raw.data.size(), 5);
    EXPECT_EQ(raw.data.value(1, 0), 1); // door on throughout minute 1
    EXPECT_EQ(raw.data.value(4, 0), 0);
    o.representation = Representation::ChangePoint;
    const SliceSet change = makeSlices(log, o);
    EXPECT_EQ(change.data.value(0, 0), 1); // opened
    EXPECT_EQ(change.data.value(1, 0), 0); // no change in minute 1
    EXPECT_EQ(change.data.value(2, 0), 1); // closed
    o.representation = Representation::LastFired;
    o.timeOfDay = o.sinceFired = o.previousActivity = true;
    const SliceSet last = makeSlices(log, o);
    EXPECT_EQ(last.data.value(1, 0), 1); // the door fired last and stays so
    EXPECT_EQ(last.data.value(4, 1), 1); // until the fridge fires
    EXPECT_EQ(last.data.value(4, 0), 0);
    EXPECT_EQ(last.data.cls(3), 1);
    EXPECT_EQ(last.data.cls(0), 0);                           // idle
    EXPECT_FLOAT_EQ(last.data.value(0, 2), 10.0f);            // hour of day
    EXPECT_EQ(last.data.value(4, last.previousAttribute), 1); // previous slice: cooking
}

TEST(EvalReportTest, WritesArffAndRoc)
{
    EventLog log;
    log.sensors = {QStringLiteral("Door")};
    log.activities = {QStringLiteral("Going out")};
    const Millis t0 = test::at("2026-01-05 10:00");
    for (int d = 0; d < 3; ++d)
        log.readings.push_back({0, t0 + d * kDay, t0 + d * kDay + 5 * kMinute});
    for (int d = 0; d < 3; ++d)
        log.labels.push_back({0, t0 + d * kDay, t0 + d * kDay + 5 * kMinute});
    const SliceSet s = makeSlices(log, SliceOptions{});
    QTemporaryDir dir;
    ASSERT_TRUE(evalreport::exportFolds(s, dir.path(), QStringLiteral("test")).ok());
    QFile train(dir.filePath(QStringLiteral("fold-01-train.arff")));
    ASSERT_TRUE(train.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(train.readAll());
    EXPECT_TRUE(text.contains(QStringLiteral("@attribute class {'idle','Going out'}")));
    EXPECT_TRUE(text.contains(QStringLiteral("'1','Going out'")));
    auto r = leaveOneDayOut(s, EvalOptions{});
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(evalreport::rocCsv(*r).startsWith(QStringLiteral("class,threshold,tpr,fpr\n")));
    EXPECT_TRUE(evalreport::rocSvg(*r, QStringLiteral("t")).contains(QStringLiteral("<polyline")));
}

TEST(KasterenImportTest, FoldsTrainedAtOnceGiveTheFiguresOfOneAfterAnother)
{
    if (!QDir(kasterenDir()).exists())
        GTEST_SKIP() << "The van Kasteren 2008 data set is not at " << kasterenDir().toStdString();
    auto log = logimport::load(kasterenDir());
    ASSERT_TRUE(log.ok());
    SliceOptions so;
    so.representation = Representation::ChangePoint;
    so.timeOfDay = true;
    so.sinceFired = true;
    const SliceSet slices = makeSlices(*log, so);
    EvalOptions eo;
    eo.boost.trials = 3;
    eo.maxFolds = 7;
    eo.threads = 1;
    auto one = leaveOneDayOut(slices, eo);
    ASSERT_TRUE(one.ok()) << one.error().toStdString();
    EXPECT_EQ(one->threads, 1);
    for (int threads : {2, 3}) {
        eo.threads = threads;
        auto many = leaveOneDayOut(slices, eo);
        ASSERT_TRUE(many.ok()) << many.error().toStdString();
        EXPECT_EQ(many->threads, threads);
        EXPECT_EQ(many->folds, one->folds);
        EXPECT_EQ(many->confusion, one->confusion) << threads << " threads";
        EXPECT_EQ(many->meanRules, one->meanRules);
        EXPECT_EQ(many->maxRules, one->maxRules);
        EXPECT_EQ(many->meanTrials, one->meanTrials);
        ASSERT_EQ(many->roc.size(), one->roc.size());
        for (size_t c = 0; c < one->roc.size(); ++c)
            for (size_t p = 0; p < one->roc[c].size(); ++p) {
                EXPECT_EQ(many->roc[c][p].tpr, one->roc[c][p].tpr);
                EXPECT_EQ(many->roc[c][p].fpr, one->roc[c][p].fpr);
            }
        // The JSON report is the same but for the clock's figures and the threads.
        QJsonObject a = evalreport::resultJson(*one, QStringLiteral("change"));
        QJsonObject b = evalreport::resultJson(*many, QStringLiteral("change"));
        for (const char* key : {"trainSeconds", "wallSeconds", "threads"}) {
            a.remove(QLatin1String(key));
            b.remove(QLatin1String(key));
        }
        EXPECT_EQ(a, b);
    }
}

TEST(KasterenImportTest, ACancelledEvaluationStopsWithThreads)
{
    if (!QDir(kasterenDir()).exists())
        GTEST_SKIP() << "The van Kasteren 2008 data set is not at " << kasterenDir().toStdString();
    auto log = logimport::load(kasterenDir());
    ASSERT_TRUE(log.ok());
    const SliceSet slices = makeSlices(*log, SliceOptions{});
    std::atomic<bool> cancel{false};
    int reports = 0;
    TrainControl control;
    control.cancel = &cancel;
    control.progress = [&](double done) {
        ++reports;
        EXPECT_GT(done, 0.0);
        EXPECT_LE(done, 1.0);
        cancel = true; // after the first fold this thread finishes
    };
    EvalOptions eo;
    eo.boost.trials = 2;
    eo.threads = 2;
    auto r = leaveOneDayOut(slices, eo, &control);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error(), QStringLiteral("Training was cancelled."));
    EXPECT_EQ(reports, 1); // progress is said on the calling thread only, and it starts no fold after
}
