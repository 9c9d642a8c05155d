#include "core/store/database.h"
#include "core/store/schema.h"
#include "support/testdb.h"

#include <QFile>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace ts;

namespace {

QStringList tables(Database& db)
{
    QStringList names;
    auto q = db.run(QStringLiteral("SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name"));
    while (q && q->next())
        names << q->value(0).toString();
    return names;
}

} // namespace

TEST(Database, CreatesTheWholeSchemaInMemory)
{
    auto db = test::memoryDb();
    ASSERT_TRUE(db);
    EXPECT_EQ(db->schemaVersion(), schema::latestVersion());
    const QStringList t = tables(*db);
    for (const char* name : {"locations", "sensors", "sensor_log", "people", "robots", "behaviours",
                             "preconditions", "actions", "user_behaviours", "action_history", "outbox",
                             "activities", "recordings", "samples", "sample_labels", "models"})
        EXPECT_TRUE(t.contains(QLatin1String(name))) << name;
}

TEST(Database, FileIsWalAndOwnerOnly)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("house.db"));
    {
        auto db = Database::open(path);
        ASSERT_TRUE(db.ok()) << db.error().toStdString();
        auto q = (*db)->run(QStringLiteral("PRAGMA journal_mode"));
        ASSERT_TRUE(q && q->next());
        EXPECT_EQ(q->value(0).toString(), QStringLiteral("wal"));
    }
    const auto perms = QFile::permissions(path);
    EXPECT_TRUE(perms & QFileDevice::ReadOwner);
    EXPECT_FALSE(perms & QFileDevice::ReadGroup);
    EXPECT_FALSE(perms & QFileDevice::ReadOther);
}

TEST(Database, UpgradesAnOlderFileKeepingItsData)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("old.db"));
    {
        auto old = Database::openAtVersion(path, 1);
        ASSERT_TRUE(old.ok()) << old.error().toStdString();
        EXPECT_EQ((*old)->schemaVersion(), 1);
        EXPECT_FALSE(tables(**old).contains(QStringLiteral("behaviours")));
        ASSERT_TRUE((*old)->run(
            QStringLiteral("INSERT INTO sensors (id, name, kind, type, value) VALUES (51, 'Kettle',"
                           " 'physical', 'power', 1)")));
    }
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok()) << db.error().toStdString();
    EXPECT_EQ((*db)->schemaVersion(), schema::latestVersion());
    EXPECT_TRUE(tables(**db).contains(QStringLiteral("behaviours")));
    auto q = (*db)->run(QStringLiteral("SELECT name, value FROM sensors WHERE id = 51"));
    ASSERT_TRUE(q && q->next());
    EXPECT_EQ(q->value(0).toString(), QStringLiteral("Kettle"));
    EXPECT_EQ(q->value(1).toDouble(), 1.0);
}

TEST(Database, RefusesANewerFileAndLeavesItUntouched)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("future.db"));
    {
        auto db = Database::open(path);
        ASSERT_TRUE(db.ok());
        ASSERT_TRUE((*db)->exec(QStringLiteral("PRAGMA user_version = %1").arg(schema::latestVersion() + 5)));
        ASSERT_TRUE((*db)->exec(QStringLiteral("PRAGMA journal_mode = DELETE")));
    }
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray before = f.readAll();
    f.close();

    auto refused = Database::open(path);
    ASSERT_FALSE(refused.ok());
    EXPECT_TRUE(refused.error().contains(QStringLiteral("newer version"))) << refused.error().toStdString();
    EXPECT_TRUE(refused.error().contains(QStringLiteral("not been changed")));

    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), before);
    EXPECT_FALSE(QFile::exists(path + QStringLiteral("-wal")));
}

TEST(Database, RefusesAFileThatIsNotADatabase)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("notes.db"));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("These are my shopping notes, not a database. Milk, eggs, bread and a new kettle.\n");
    f.close();
    auto db = Database::open(path);
    ASSERT_FALSE(db.ok());
    EXPECT_TRUE(db.error().contains(QStringLiteral("not a Teach Me - Show Me database")))
        << db.error().toStdString();
}

TEST(Database, TransactionRollsBackUnlessCommitted)
{
    auto db = test::memoryDb();
    {
        Transaction tx(*db);
        ASSERT_TRUE(db->run(QStringLiteral("INSERT INTO house_info (key, value) VALUES ('a', '1')")));
    } // no commit
    auto q = db->run(QStringLiteral("SELECT COUNT(*) FROM house_info"));
    ASSERT_TRUE(q && q->next());
    EXPECT_EQ(q->value(0).toInt(), 0);
}

TEST(Database, FailedInnerTransactionStopsTheOuterCommit)
{
    auto db = test::memoryDb();
    Transaction outer(*db);
    ASSERT_TRUE(db->run(QStringLiteral("INSERT INTO house_info (key, value) VALUES ('a', '1')")));
    {
        Transaction inner(*db);
        ASSERT_TRUE(db->run(QStringLiteral("INSERT INTO house_info (key, value) VALUES ('b', '2')")));
    } // inner gave up
    EXPECT_FALSE(outer.commit().ok());
    auto q = db->run(QStringLiteral("SELECT COUNT(*) FROM house_info"));
    ASSERT_TRUE(q && q->next());
    EXPECT_EQ(q->value(0).toInt(), 0);
}

TEST(Database, AReadOnlyDatabaseRefusesWritesInPlainWords)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("ro.db"));
    {
        auto db = Database::open(path);
        ASSERT_TRUE(db.ok());
        ASSERT_TRUE(
            (*db)->run(QStringLiteral("INSERT INTO house_info (key, value) VALUES ('name', 'Home')")));
    }
    auto ro = Database::openReadOnly(path);
    ASSERT_TRUE(ro.ok()) << ro.error().toStdString();
    auto read = (*ro)->run(QStringLiteral("SELECT value FROM house_info WHERE key = 'name'"));
    ASSERT_TRUE(read && read->next());
    EXPECT_EQ(read->value(0).toString(), QStringLiteral("Home"));
    auto write = (*ro)->run(QStringLiteral("INSERT INTO house_info (key, value) VALUES ('x', 'y')"));
    ASSERT_FALSE(write.ok());
    EXPECT_EQ(write.error(), QStringLiteral("the database file is read-only, so nothing can be saved to it"));
}
