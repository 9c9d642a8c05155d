// How long the detailed sensor log is kept: the choice is stored in the settings table, read again by
// the next start, applied at once and once a day of house time, and thins only the log (behaviours,
// recordings, samples and models are all still there).
#include "core/store/logretention.h"
#include "support/testdb.h"

#include <QSqlRecord>
#include <gtest/gtest.h>

namespace ts {
namespace {

struct LogRetentionTest : testing::Test
{
    test::HouseFixture fx{test::at("2026-09-01 08:00")};

    /// 120 days of kettle use, four changes a day.
    void liveAWhile()
    {
        for (int i = 0; i < 480; ++i) {
            fx.clock.advance(6 * kHour);
            ASSERT_TRUE(fx.store->set(51, i % 2 ? 0 : 1).ok());
        }
    }
    /// Rows a person made: a behaviour, what it was taught from, a recording with a sample, a model.
    void teachAndShow()
    {
        for (const char* sql :
             {"INSERT INTO user_behaviours (name, template, spec) VALUES ('Tea', 'diary', '{}')",
              "INSERT INTO behaviours (name, user_behaviour_id) VALUES ('Tea', 1)",
              "INSERT INTO activities (name) VALUES ('Making tea')",
              "INSERT INTO recordings (name, started_at, ended_at) VALUES ('Making tea', 0, 1000)",
              "INSERT INTO samples (recording_id, at, vector) VALUES (1, 0, '{\"51\":1}')",
              "INSERT INTO sample_labels (sample_id, activity_id) VALUES (1, 1)",
              "INSERT INTO models (activity_id, trained_at, model) VALUES (1, 0, '{}')"})
            ASSERT_TRUE(fx.db->exec(QString::fromLatin1(sql)).ok()) << sql;
    }
    QString rowsOf(const char* table)
    {
        auto q = fx.db->run(QStringLiteral("SELECT * FROM %1 ORDER BY 1").arg(QLatin1String(table)));
        QStringList out;
        while (q && q->next())
            for (int i = 0; i < q->record().count(); ++i)
                out << q->value(i).toString();
        return out.join(QLatin1Char('|'));
    }
    qint64 count(const QString& sql, const QVariantList& params = {})
    {
        auto q = fx.db->run(sql, params);
        return q && q->next() ? q->value(0).toLongLong() : -1;
    }
};

TEST_F(LogRetentionTest, UntilChosenTheLogIsKeptForEver)
{
    liveAWhile();
    LogRetention r(*fx.db, *fx.store);
    EXPECT_EQ(r.period(), 0);
    const qint64 rows = fx.store->logSize();
    auto removed = r.apply();
    ASSERT_TRUE(removed.ok());
    EXPECT_EQ(*removed, 0);
    EXPECT_EQ(fx.store->logSize(), rows);
}

TEST_F(LogRetentionTest, ThirtyDaysThinsOnlyTheLogAndTheChoiceIsKept)
{
    liveAWhile();
    teachAndShow();
    const QStringList kept = {"user_behaviours", "behaviours",    "activities", "recordings",
                              "samples",         "sample_labels", "models",     "sensors"};
    QStringList before;
    for (const QString& t : kept)
        before << rowsOf(t.toLatin1().constData());
    const Millis cut = fx.clock.now() - 30 * kDay;
    // What thinLog keeps: the rows since the cut, and each sensor's last row at or before it.
    const qint64 expected =
        count(QStringLiteral("SELECT COUNT(*) FROM sensor_log WHERE at >= ?"), {cut}) +
        count(QStringLiteral("SELECT COUNT(DISTINCT sensor_id) FROM sensor_log WHERE at <= ?"), {cut}) -
        count(QStringLiteral("SELECT COUNT(*) FROM sensor_log l WHERE l.at = ? AND l.id = (SELECT m.id FROM "
                             "sensor_log m WHERE m.sensor_id = l.sensor_id AND m.at <= ? ORDER BY m.at DESC, "
                             "m.id DESC LIMIT 1)"),
              {cut, cut});
    const double atCut = *fx.store->valueAt(51, cut);
    const qint64 rows = fx.store->logSize();

    LogRetention r(*fx.db, *fx.store);
    ASSERT_TRUE(r.setPeriod(30 * kDay).ok());
    EXPECT_EQ(r.period(), 30 * kDay);
    EXPECT_LT(fx.store->logSize(), rows);
    EXPECT_EQ(fx.store->logSize(), expected);
    EXPECT_EQ(count(QStringLiteral("SELECT COUNT(*) FROM sensor_log WHERE at < ?"), {cut}),
              count(QStringLiteral("SELECT COUNT(DISTINCT sensor_id) FROM sensor_log WHERE at < ?"), {cut}))
        << "before the cut, at most one row per sensor";
    EXPECT_EQ(fx.store->valueAt(51, cut), atCut);
    QStringList after;
    for (const QString& t : kept)
        after << rowsOf(t.toLatin1().constData());
    EXPECT_EQ(after, before) << "behaviours, recordings, samples, models and sensors are all still there";

    // The next start reads the choice again.
    LogRetention again(*fx.db, *fx.store);
    EXPECT_EQ(again.period(), 30 * kDay);
}

TEST_F(LogRetentionTest, AnotherPeriodIsRefusedAndChangesNothing)
{
    LogRetention r(*fx.db, *fx.store);
    ASSERT_TRUE(r.setPeriod(90 * kDay).ok());
    const Status s = r.setPeriod(12 * kDay);
    ASSERT_FALSE(s.ok());
    EXPECT_TRUE(s.error().contains(QStringLiteral("90 days"))) << s.error().toStdString();
    EXPECT_EQ(r.period(), 90 * kDay);
    EXPECT_EQ(LogRetention(*fx.db, *fx.store).period(), 90 * kDay);
    ASSERT_TRUE(r.setPeriod(0).ok());
    EXPECT_EQ(LogRetention(*fx.db, *fx.store).period(), 0) << "for ever is a choice too";
}

TEST_F(LogRetentionTest, ItIsAppliedOnceADayOfHouseTime)
{
    liveAWhile();
    LogRetention r(*fx.db, *fx.store);
    ASSERT_TRUE(r.setPeriod(7 * kDay).ok());
    const qint64 afterChoice = fx.store->logSize();
    // Later the same day, rows have grown older than a week, but it waits for the next day.
    const Millis midnight = housetime::startOfDay(fx.clock.now()) + kDay;
    fx.clock.advance(midnight - fx.clock.now() - kMinute);
    r.onTick(fx.clock.now());
    EXPECT_EQ(fx.store->logSize(), afterChoice);
    fx.clock.advance(2 * kMinute);
    r.onTick(fx.clock.now());
    const qint64 nextDay = fx.store->logSize();
    EXPECT_LT(nextDay, afterChoice);
    r.onTick(fx.clock.now() + kHour);
    EXPECT_EQ(fx.store->logSize(), nextDay);
}

} // namespace
} // namespace ts
