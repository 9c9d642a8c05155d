// What a database file is before anything is written to it (issue 11, items 9, 13, 15): ours are
// stamped with PRAGMA application_id; another program's file, an unstamped file with foreign tables
// and a damaged file are refused and keep their exact bytes; our older unstamped files get stamped.
// The data folder is made for its owner only, whatever the umask.
#include "core/store/database.h"
#include "core/store/schema.h"
#include "support/testdb.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <sys/stat.h>

using namespace ts;

namespace {

QByteArray bytesOf(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

qint64 pragma(Database& db, const char* name)
{
    auto q = db.run(QStringLiteral("PRAGMA %1").arg(QLatin1String(name)));
    return q && q->next() ? q->value(0).toLongLong() : -1;
}

/// Runs statements on a plain SQLite connection, as another program would.
void writeWithAnotherProgram(const QString& path, const QStringList& statements)
{
    {
        QSqlDatabase other =
            QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("other-program"));
        other.setDatabaseName(path);
        ASSERT_TRUE(other.open());
        QSqlQuery q(other);
        for (const QString& s : statements)
            ASSERT_TRUE(q.exec(s)) << s.toStdString();
        q.finish();
        other.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("other-program"));
}

/// Checks that opening `path` is refused with a message containing `words`, and that the file
/// keeps its exact bytes and gains no journal.
void expectRefusedUntouched(const QString& path, const QString& words)
{
    const QByteArray before = bytesOf(path);
    ASSERT_FALSE(before.isEmpty());
    auto db = Database::open(path);
    ASSERT_FALSE(db.ok());
    EXPECT_TRUE(db.error().contains(words)) << db.error().toStdString();
    EXPECT_TRUE(db.error().contains(path)) << "the message names the file: " << db.error().toStdString();
    EXPECT_TRUE(db.error().contains(QStringLiteral("not been changed"))) << db.error().toStdString();
    EXPECT_EQ(bytesOf(path), before);
    EXPECT_FALSE(QFile::exists(path + QStringLiteral("-wal")));
}

QString copyData(const QTemporaryDir& dir, const char* name)
{
    const QString to = dir.filePath(QLatin1String(name));
    EXPECT_TRUE(QFile::copy(QStringLiteral(TEACHSHOW_TEST_DATA "/databases/") + QLatin1String(name), to));
    QFile::setPermissions(to, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    return to;
}

} // namespace

TEST(DatabaseFile, NewFilesAreStampedWithOurApplicationId)
{
    QTemporaryDir dir;
    auto db = Database::open(dir.filePath(QStringLiteral("new.db")));
    ASSERT_TRUE(db.ok()) << db.error().toStdString();
    EXPECT_EQ(pragma(**db, "application_id"), Database::kApplicationId);
    EXPECT_EQ(Database::kApplicationId, 0x544D534D); // "TMSM": documented in docs/architecture.md
}

TEST(DatabaseFile, AnotherProgramsStampedFileKeepsItsExactBytes)
{
    QTemporaryDir dir;
    const QString path = copyData(dir, "other-program.db"); // application_id 0x47504B47, one table
    expectRefusedUntouched(path, QStringLiteral("another program"));
}

TEST(DatabaseFile, AnUnstampedFileWithForeignTablesKeepsItsExactBytes)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("recipes.db"));
    writeWithAnotherProgram(path,
                            {QStringLiteral("CREATE TABLE recipes (id INTEGER PRIMARY KEY, title TEXT)"),
                             QStringLiteral("INSERT INTO recipes (title) VALUES ('Scones')")});
    expectRefusedUntouched(path, QStringLiteral("another program"));
    // Even with a version number of its own, a file without our tables is not ours.
    writeWithAnotherProgram(path, {QStringLiteral("PRAGMA user_version = 3")});
    expectRefusedUntouched(path, QStringLiteral("another program"));
}

TEST(DatabaseFile, OurOlderUnstampedFilesAreStampedOnOpen)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("older.db"));
    {
        auto old = Database::openAtVersion(path, 2);
        ASSERT_TRUE(old.ok()) << old.error().toStdString();
        ASSERT_TRUE(
            (*old)->exec(QStringLiteral("PRAGMA application_id = 0"))); // as earlier versions wrote them
        ASSERT_TRUE(
            (*old)->run(QStringLiteral("INSERT INTO house_info (key, value) VALUES ('name', 'Home')")));
    }
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok()) << db.error().toStdString();
    EXPECT_EQ(pragma(**db, "application_id"), Database::kApplicationId);
    EXPECT_EQ(pragma(**db, "user_version"), schema::latestVersion());
    auto q = (*db)->run(QStringLiteral("SELECT value FROM house_info WHERE key = 'name'"));
    ASSERT_TRUE(q && q->next());
    EXPECT_EQ(q->value(0).toString(), QStringLiteral("Home"));
}

TEST(DatabaseFile, AnEmptyFileBecomesADatabase)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("empty.db"));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.close();
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok()) << db.error().toStdString();
    EXPECT_EQ(pragma(**db, "application_id"), Database::kApplicationId);
}

TEST(DatabaseFile, GarbageWrittenIntoItsPagesIsRefusedAndTheFileLeftAlone)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("damaged.db"));
    {
        auto db = Database::open(path);
        ASSERT_TRUE(db.ok()) << db.error().toStdString();
        for (int i = 0; i < 400; ++i)
            ASSERT_TRUE(
                (*db)->run(QStringLiteral("INSERT INTO sensor_log (sensor_id, at, value) VALUES (51, ?, 1)"),
                           {i * 1000}));
        ASSERT_TRUE((*db)->exec(QStringLiteral("PRAGMA journal_mode = DELETE")));
    }
    {
        // Random bytes over the middle of the file, past the header and the first pages.
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::ReadWrite));
        const qint64 size = f.size();
        ASSERT_GT(size, 8 * 4096);
        f.seek(size / 2);
        QByteArray garbage(3000, 0);
        quint32 x = 12345;
        for (char& c : garbage) {
            x = x * 1103515245u + 12345u;
            c = static_cast<char>(x >> 24);
        }
        f.write(garbage);
    }
    expectRefusedUntouched(path, QStringLiteral("damaged"));
}

TEST(DatabaseFile, TheShippedDamagedFileIsRefused)
{
    QTemporaryDir dir;
    const QString path = copyData(dir, "damaged.db");
    expectRefusedUntouched(path, QStringLiteral("damaged"));
}

TEST(DatabaseFile, ADamagedDatabaseIsCalledADatabase)
{
    // The words a failing statement is described with name the database, never another file.
    QSqlError e(QStringLiteral("driver"), QStringLiteral("database disk image is malformed"),
                QSqlError::StatementError, QStringLiteral("11"));
    EXPECT_TRUE(describeSqlError(e).contains(QStringLiteral("database file")))
        << describeSqlError(e).toStdString();
}

TEST(DatabaseFile, WritersWaitThirtySecondsForAnotherProcess)
{
    auto db = test::memoryDb();
    EXPECT_EQ(db->busyTimeout(), 30000);
    EXPECT_EQ(pragma(*db, "busy_timeout"), 30000);
}

TEST(DatabaseFile, TheDataFolderIsTheOwnersOnlyUnderAnOpenUmask)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("care/home/teachshow.db"));
    const mode_t old = ::umask(0);
    auto db = Database::open(path);
    ::umask(old);
    ASSERT_TRUE(db.ok()) << db.error().toStdString();
    for (const QString& folder :
         {dir.filePath(QStringLiteral("care")), dir.filePath(QStringLiteral("care/home"))}) {
        struct stat st
        {
        };
        ASSERT_EQ(::stat(QFile::encodeName(folder).constData(), &st), 0);
        EXPECT_EQ(st.st_mode & 0777, 0700u) << folder.toStdString();
    }
    struct stat st
    {
    };
    ASSERT_EQ(::stat(QFile::encodeName(path).constData(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
}

TEST(DatabaseFile, TheDefaultPathIsTheDocumentedOne)
{
    QTemporaryDir home;
    const QByteArray old = qgetenv("XDG_DATA_HOME");
    qputenv("XDG_DATA_HOME", QFile::encodeName(home.path()));
    EXPECT_EQ(Database::defaultPath(), home.filePath(QStringLiteral("teachshow/teachshow.db")));
    // A file left where earlier versions kept it is still used while the new place is empty ...
    ASSERT_TRUE(QDir().mkpath(home.filePath(QStringLiteral("teachshow/teachshow"))));
    QFile legacy(home.filePath(QStringLiteral("teachshow/teachshow/teachshow.db")));
    ASSERT_TRUE(legacy.open(QIODevice::WriteOnly));
    legacy.close();
    EXPECT_EQ(Database::defaultPath(), legacy.fileName());
    // ... and no longer once the new place has one.
    QFile now(home.filePath(QStringLiteral("teachshow/teachshow.db")));
    ASSERT_TRUE(now.open(QIODevice::WriteOnly));
    now.close();
    EXPECT_EQ(Database::defaultPath(), now.fileName());
    if (old.isNull())
        qunsetenv("XDG_DATA_HOME");
    else
        qputenv("XDG_DATA_HOME", old);
}
