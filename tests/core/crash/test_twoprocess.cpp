// Two processes, one database (issue 11, items 6, 7 and 8). Each test is followed by a further run
// in which one process is killed with SIGKILL in the middle of a write, and PRAGMA integrity_check
// must then say "ok" with nothing committed lost.
#include "core/store/database.h"
#include "core/store/databaselock.h"
#include "core/store/schema.h"
#include "core/store/sensorstore.h"
#include "support/testdb.h"

#include <QElapsedTimer>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <csignal>
#include <gtest/gtest.h>
#include <memory>

using namespace ts;

namespace {

std::unique_ptr<QProcess> startHelper(const QStringList& args)
{
    auto p = std::make_unique<QProcess>();
    p->start(QStringLiteral(TEACHSHOW_CRASHLOGGER), args);
    EXPECT_TRUE(p->waitForStarted(10000));
    return p;
}

/// Reads the helper's output until a line equal to `word` (or a number >= `word` when it is one).
bool waitFor(QProcess& p, const QByteArray& word, QByteArray* seen = nullptr, int ms = 30000)
{
    QElapsedTimer t;
    t.start();
    QByteArray all;
    bool isNumber = false;
    const long wanted = word.toLong(&isNumber);
    while (t.elapsed() < ms) {
        all += p.readAllStandardOutput();
        for (const QByteArray& l : all.split('\n')) {
            const QByteArray line = l.trimmed();
            if (line == word || (isNumber && line.toLong() >= wanted)) {
                if (seen)
                    *seen = all;
                return true;
            }
        }
        if (p.state() == QProcess::NotRunning)
            break;
        p.waitForReadyRead(200);
    }
    if (seen)
        *seen = all;
    return false;
}

long lastNumber(const QByteArray& output)
{
    long n = 0;
    for (const QByteArray& l : output.split('\n'))
        n = std::max(n, l.trimmed().toLong());
    return n;
}

void killHard(QProcess& p)
{
    ::kill(static_cast<pid_t>(p.processId()), SIGKILL);
    p.waitForFinished(10000);
}

void expectIntact(const QString& path)
{
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok()) << db.error().toStdString();
    auto check = (*db)->run(QStringLiteral("PRAGMA integrity_check"));
    ASSERT_TRUE(check && check->next());
    EXPECT_EQ(check->value(0).toString(), QStringLiteral("ok"));
}

qint64 count(Database& db, const QString& sql, const QVariantList& params = {})
{
    auto q = db.run(sql, params);
    return q && q->next() ? q->value(0).toLongLong() : -1;
}

} // namespace

// Item 6: "migration 1 ... table house_info already exists" in about half the tries.
TEST(TwoProcesses, OpenANewDatabaseAtTheSameMoment)
{
    QTemporaryDir dir;
    for (int round = 0; round < 8; ++round) {
        const QString path = dir.filePath(QStringLiteral("new%1.db").arg(round));
        auto a = startHelper({QStringLiteral("open"), path});
        auto b = startHelper({QStringLiteral("open"), path});
        for (QProcess* p : {a.get(), b.get()}) {
            ASSERT_TRUE(p->waitForFinished(60000));
            EXPECT_EQ(p->exitCode(), 0)
                << "round " << round << ": " << p->readAllStandardError().toStdString();
        }
        auto db = Database::open(path);
        ASSERT_TRUE(db.ok()) << db.error().toStdString();
        EXPECT_EQ((*db)->schemaVersion(), schema::latestVersion());
    }
    // The further run: two writers start on one new file together; one is killed mid-write.
    const QString path = dir.filePath(QStringLiteral("killed.db"));
    auto a = startHelper({QStringLiteral("log"), path});
    auto b = startHelper({QStringLiteral("log"), path});
    QByteArray outA, outB;
    ASSERT_TRUE(waitFor(*a, "30", &outA)) << a->readAllStandardError().toStdString();
    ASSERT_TRUE(waitFor(*b, "30", &outB)) << b->readAllStandardError().toStdString();
    killHard(*a);
    QByteArray more;
    EXPECT_TRUE(waitFor(*b, QByteArray::number(lastNumber(outB) + 20), &more)); // the other goes on writing
    killHard(*b);
    outA += a->readAllStandardOutput();
    outB += more + b->readAllStandardOutput();
    expectIntact(path);
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok());
    EXPECT_GE(count(**db, QStringLiteral("SELECT COUNT(*) FROM sensor_log WHERE sensor_id = 51")),
              lastNumber(outA) + lastNumber(outB));
}

// Item 7: the second writer is told who holds the database.
TEST(TwoProcesses, TheSecondWriterIsToldWhoHoldsTheDatabase)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("locked.db"));
    auto holder = startHelper({QStringLiteral("lock"), path});
    QByteArray out;
    ASSERT_TRUE(waitFor(*holder, "locked", &out)) << holder->readAllStandardError().toStdString();
    ASSERT_TRUE(waitFor(*holder, "10", &out)); // and it writes
    DatabaseLock::Holder who;
    auto second = DatabaseLock::acquire(path, &who);
    ASSERT_FALSE(second.ok());
    EXPECT_EQ(who.pid, holder->processId());
    EXPECT_EQ(who.program, QStringLiteral("teachshow_crashlogger"));
    EXPECT_TRUE(second.error().contains(QString::number(holder->processId())))
        << second.error().toStdString();
    // The further run: the holder is killed mid-write; its lock is taken over and the file is sound.
    killHard(*holder);
    auto taken = DatabaseLock::acquire(path);
    EXPECT_TRUE(taken.ok()) << taken.error().toStdString();
    expectIntact(path);
}

// Item 8: another process holds the write lock for 5 s while sensor changes come in.
TEST(TwoProcesses, AFiveSecondWriteLockLosesNoSensorChange)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("busy.db"));
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok()) << db.error().toStdString();
    ASSERT_TRUE((*db)->setBusyTimeout(250).ok()); // shorter than the lock, so changes must queue
    Clock clock = Clock::stepped(test::at("2026-12-14 08:00"));
    auto storeOpened = ts::test::openStore(**db, clock);
    SensorStore& store = *storeOpened;
    SensorDef kettle;
    kettle.id = 51;
    kettle.name = QStringLiteral("Kettle");
    kettle.type = QStringLiteral("power");
    ASSERT_TRUE(store.define(kettle).ok());

    auto run = [&](QProcess& other, int changes) {
        int made = 0;
        bool queued = false;
        for (int i = 0; i < changes; ++i) {
            clock.advance(kSecond);
            auto r = store.set(51, 1 - store.find(51)->value);
            EXPECT_TRUE(r.ok()) << r.error().toStdString();
            made += r.ok() && *r;
            queued = queued || store.pendingWrites() > 0;
            QThread::msleep(100);
        }
        EXPECT_TRUE(queued) << "the other process's lock was never met";
        (void)other;
        return made;
    };
    const qint64 before = count(**db, QStringLiteral("SELECT COUNT(*) FROM sensor_log WHERE sensor_id = 51"));
    auto holder = startHelper({QStringLiteral("hold"), path, QStringLiteral("5000")});
    ASSERT_TRUE(waitFor(*holder, "locked")) << holder->readAllStandardError().toStdString();
    const int made = run(*holder, 60); // about 6 s and more: past the lock's end
    ASSERT_TRUE(holder->waitForFinished(30000));
    EXPECT_EQ(holder->exitCode(), 0);
    ASSERT_TRUE(store.flush().ok());
    EXPECT_EQ(store.pendingWrites(), 0);
    EXPECT_EQ(count(**db, QStringLiteral("SELECT COUNT(*) FROM sensor_log WHERE sensor_id = 51")),
              before + made);
    EXPECT_EQ(count(**db, QStringLiteral("SELECT COUNT(DISTINCT at) FROM sensor_log WHERE sensor_id = 51")),
              before + made); // each change with its own time
    EXPECT_EQ(count(**db, QStringLiteral("SELECT value FROM sensors WHERE id = 51")),
              qint64(store.find(51)->value));

    // The further run: the holder is killed in the middle of its write; what it had not committed
    // is gone, ours is all there, and the file is sound.
    const qint64 mid = count(**db, QStringLiteral("SELECT COUNT(*) FROM sensor_log WHERE sensor_id = 51"));
    ASSERT_TRUE((*db)->exec(QStringLiteral("DELETE FROM settings WHERE key = 'held'")));
    auto killed = startHelper({QStringLiteral("hold"), path, QStringLiteral("60000")});
    ASSERT_TRUE(waitFor(*killed, "locked"));
    int more = 0;
    for (int i = 0; i < 10; ++i) {
        clock.advance(kSecond);
        auto r = store.set(51, 1 - store.find(51)->value);
        ASSERT_TRUE(r.ok());
        more += *r;
    }
    EXPECT_GT(store.pendingWrites(), 0);
    killHard(*killed);
    ASSERT_TRUE(store.flush().ok());
    EXPECT_EQ(count(**db, QStringLiteral("SELECT COUNT(*) FROM sensor_log WHERE sensor_id = 51")),
              mid + more);
    EXPECT_EQ(count(**db, QStringLiteral("SELECT COUNT(*) FROM settings WHERE key = 'held'")), 0);
    expectIntact(path);
}
