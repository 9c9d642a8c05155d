// DatabaseLock (issue 11, item 7): one writer at a time, and the second is told who holds the lock.
#include "core/store/databaselock.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QSysInfo>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace ts;

TEST(DatabaseLock, TheSecondWriterIsToldWhoHoldsIt)
{
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("house.db"));
    auto first = DatabaseLock::acquire(db);
    ASSERT_TRUE(first.ok()) << first.error().toStdString();
    EXPECT_TRUE(QFile::exists(db + QStringLiteral(".lock")));

    DatabaseLock::Holder holder;
    auto second = DatabaseLock::acquire(db, &holder);
    ASSERT_FALSE(second.ok());
    EXPECT_TRUE(holder.held);
    EXPECT_EQ(holder.pid, QCoreApplication::applicationPid());
    EXPECT_FALSE(holder.host.isEmpty());
    EXPECT_TRUE(holder.since.isValid());
    EXPECT_LE(holder.since.secsTo(QDateTime::currentDateTime()), 60);
    EXPECT_TRUE(second.error().contains(db)) << second.error().toStdString();
    EXPECT_TRUE(second.error().contains(QString::number(holder.pid))) << second.error().toStdString();
    EXPECT_TRUE(second.error().contains(holder.host)) << second.error().toStdString();
}

TEST(DatabaseLock, ReleasedWhenTheHolderEnds)
{
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("house.db"));
    {
        auto first = DatabaseLock::acquire(db);
        ASSERT_TRUE(first.ok());
    }
    EXPECT_FALSE(QFile::exists(db + QStringLiteral(".lock")));
    auto again = DatabaseLock::acquire(db);
    EXPECT_TRUE(again.ok()) << again.error().toStdString();
}

TEST(DatabaseLock, ALockOfADeadProcessIsTakenOver)
{
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("house.db"));
    // What QLockFile writes: pid, program, host; pid 2^22+7 is beyond every live process here.
    QFile f(db + QStringLiteral(".lock"));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(QByteArray::number(4194311) + "\nteachshow\n" + QSysInfo::machineHostName().toUtf8() + "\n");
    f.close();
    auto lock = DatabaseLock::acquire(db);
    EXPECT_TRUE(lock.ok()) << lock.error().toStdString();
}

TEST(DatabaseLock, AFirstStartMakesTheFolderOwnerOnlyAndTakesTheLock)
{
    // A new machine: the data folder (~/.local/share/teachshow) does not exist yet.
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("share/teachshow"));
    const QString db = folder + QStringLiteral("/teachshow.db");
    DatabaseLock::Holder holder;
    auto lock = DatabaseLock::acquire(db, &holder);
    ASSERT_TRUE(lock.ok()) << lock.error().toStdString();
    EXPECT_FALSE(holder.held);
    EXPECT_TRUE(QFile::exists(db + QStringLiteral(".lock")));
    EXPECT_EQ(QFileInfo(folder).permissions() & (QFileDevice::ReadOther | QFileDevice::ReadGroup),
              QFileDevice::Permissions());
}

TEST(DatabaseLock, AFolderThatCannotBeMadeIsNotCalledInUse)
{
    QTemporaryDir dir;
    // A file where the folder should be: nothing can be made inside it.
    const QString blocker = dir.filePath(QStringLiteral("share"));
    QFile f(blocker);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.close();
    DatabaseLock::Holder holder;
    auto lock = DatabaseLock::acquire(blocker + QStringLiteral("/teachshow/teachshow.db"), &holder);
    ASSERT_FALSE(lock.ok());
    EXPECT_FALSE(holder.held);
    EXPECT_TRUE(lock.error().contains(QStringLiteral("could not be created"))) << lock.error().toStdString();
    EXPECT_FALSE(lock.error().contains(QStringLiteral("in use"))) << lock.error().toStdString();
}
