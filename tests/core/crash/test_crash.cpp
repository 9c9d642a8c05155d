// SIGKILL in the middle of heavy logging, of teaching and of recording loses nothing that was
// committed before and leaves a sound database file (issue 7, safe storage).
#include "core/store/database.h"
#include "support/testdb.h"

#include <QProcess>
#include <QTemporaryDir>
#include <csignal>
#include <gtest/gtest.h>

using namespace ts;

namespace {

struct Mode
{
    const char* name;
    const char* countSql; ///< how many committed steps the file holds
};

/// Runs the child until it reports `steps` commits, kills it mid-write, returns what it reported.
long runAndKill(const char* mode, const QString& path, long steps)
{
    QProcess child;
    child.start(QStringLiteral(TEACHSHOW_CRASHLOGGER), {QLatin1String(mode), path});
    EXPECT_TRUE(child.waitForStarted(10000));
    long committed = 0;
    while (committed < steps && child.waitForReadyRead(20000)) {
        for (const QByteArray& l : child.readAllStandardOutput().split('\n'))
            if (!l.trimmed().isEmpty())
                committed = std::max(committed, l.trimmed().toLong());
    }
    // A child that ended by itself has no pid any more: kill(0) would kill this test's whole group (ctest).
    if (child.processId() > 0)
        ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
    child.waitForFinished(10000);
    return committed;
}

qint64 count(Database& db, const char* sql)
{
    auto q = db.run(QLatin1String(sql));
    return q && q->next() ? q->value(0).toLongLong() : -1;
}

struct CrashTest : testing::TestWithParam<Mode>
{
};

} // namespace

TEST_P(CrashTest, KillMidWriteLosesNothingCommitted)
{
    const Mode mode = GetParam();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("crash.db"));
    qint64 before = 0;
    for (int round = 0; round < 3; ++round) {
        // Let it write for a while (a different moment each round), then kill it mid-write.
        const long committed = runAndKill(mode.name, path, 15 * (round + 1));
        ASSERT_GT(committed, 0) << mode.name << " round " << round;
        auto db = Database::open(path);
        ASSERT_TRUE(db.ok()) << db.error().toStdString();
        auto check = (*db)->run(QStringLiteral("PRAGMA integrity_check"));
        ASSERT_TRUE(check && check->next());
        EXPECT_EQ(check->value(0).toString(), QStringLiteral("ok"));
        const qint64 now = count(**db, mode.countSql);
        EXPECT_GE(now - before, committed) << mode.name << " round " << round;
        before = now;
        if (QLatin1String(mode.name) == QLatin1String("teach")) {
            // Whole groups or nothing: every user behaviour kept both its behaviours.
            EXPECT_EQ(count(**db,
                            "SELECT COUNT(*) FROM user_behaviours u WHERE (SELECT COUNT(*) FROM behaviours b"
                            " WHERE b.user_behaviour_id = u.id) < 2"),
                      0);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    Writes, CrashTest,
    testing::Values(Mode{"log", "SELECT COUNT(*) FROM sensor_log WHERE sensor_id = 51"},
                    Mode{"teach", "SELECT COUNT(*) FROM user_behaviours"},
                    Mode{"record",
                         "SELECT COUNT(*) FROM recordings WHERE ended_at IS NOT NULL AND ended_at > 0"}),
    [](const testing::TestParamInfo<Mode>& info) { return std::string(info.param.name); });
