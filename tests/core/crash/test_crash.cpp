// SIGKILL in the middle of heavy logging loses nothing that was committed and leaves a sound file.
#include "store/database.h"
#include "support/testdb.h"

#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <csignal>

using namespace ts;

TEST(Crash, KillDuringHeavyLoggingLosesNothingCommitted)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("crash.db"));
    qint64 rowsBefore = 0;
    for (int round = 0; round < 3; ++round) {
        QProcess child;
        child.start(QStringLiteral(TEACHSHOW_CRASHLOGGER), {path});
        ASSERT_TRUE(child.waitForStarted(10000));
        long committed = 0;
        // Let it write for a while (a different moment each round), then kill it mid-write.
        while (committed < 300 * (round + 1) && child.waitForReadyRead(10000)) {
            const QList<QByteArray> lines = child.readAllStandardOutput().split('\n');
            for (const QByteArray& l : lines)
                if (!l.trimmed().isEmpty())
                    committed = std::max(committed, l.trimmed().toLong());
        }
        ASSERT_GT(committed, 0);
        ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
        child.waitForFinished(10000);

        auto db = Database::open(path);
        ASSERT_TRUE(db.ok()) << db.error().toStdString();
        auto check = (*db)->run(QStringLiteral("PRAGMA integrity_check"));
        ASSERT_TRUE(check && check->next());
        EXPECT_EQ(check->value(0).toString(), QStringLiteral("ok"));
        // Every change the child reported as committed (this round) is in the log.
        auto rows = (*db)->run(QStringLiteral("SELECT COUNT(*) FROM sensor_log WHERE sensor_id = 51"));
        ASSERT_TRUE(rows && rows->next());
        const qint64 rowsNow = rows->value(0).toLongLong();
        EXPECT_GE(rowsNow - rowsBefore, committed) << "round " << round;
        rowsBefore = rowsNow;
    }
}
