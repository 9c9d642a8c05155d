// Catalogue: database files and the house a database belongs to (store/database, AppContext; issue
// 11). A refused file keeps its exact bytes; what is accepted opens as a database of ours.
#include "app/appcontext.h"
#include "app/commands.h"
#include "catalogue.h"
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "core/store/schema.h"
#include "support/testdb.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <functional>
#include <gtest/gtest.h>
#include <ostream>

namespace ts::catalogue {
namespace {

using namespace ts::app;

struct DatabaseCase
{
    const char* id;
    const char* input;
    /// Prepares the database file `path` (and anything beside it) in `dir`; returns extra arguments.
    std::function<QStringList(const QString& path, const QTemporaryDir& dir)> make;
    Outcome outcome;
    const char* mention = "";
};

void sqlite(const QString& path, const QStringList& statements)
{
    {
        QSqlDatabase other =
            QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("catalogue-other"));
        other.setDatabaseName(path);
        EXPECT_TRUE(other.open());
        QSqlQuery q(other);
        for (const QString& s : statements)
            EXPECT_TRUE(q.exec(s)) << s.toStdString();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("catalogue-other"));
}

void ours(const QString& path, const QStringList& after = {})
{
    {
        auto db = Database::open(path);
        ASSERT_TRUE(db.ok()) << db.error().toStdString();
        for (const QString& s : after)
            EXPECT_TRUE((*db)->exec(s).ok()) << s.toStdString();
    }
}

QString houseFile(const QTemporaryDir& dir, const QString& name)
{
    QFile f(housefile::builtInPath());
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
    o.insert(QStringLiteral("name"), name);
    const QString path = dir.filePath(QStringLiteral("other-house.json"));
    QFile out(path);
    EXPECT_TRUE(out.open(QIODevice::WriteOnly));
    out.write(QJsonDocument(o).toJson());
    return path;
}

void withBuiltInHouse(const QString& path)
{
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok()) << db.error().toStdString();
    Clock clock;
    auto storeOpened = ts::test::openStore(**db, clock);
    SensorStore& store = *storeOpened;
    auto house = housefile::load(housefile::builtInPath());
    ASSERT_TRUE(house.ok());
    ASSERT_TRUE(houseinstaller::install(**db, store, *house).ok());
    ASSERT_TRUE((*db)->exec(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)")).ok());
}

const std::vector<DatabaseCase>& cases()
{
    using O = Outcome;
    static const std::vector<DatabaseCase> all = {
        {"database-01", "another program's SQLite file (its own application id)",
         [](const QString& p, const QTemporaryDir&) {
             sqlite(p, {QStringLiteral("PRAGMA application_id = 1196444487"),
                        QStringLiteral("CREATE TABLE gpkg_contents (table_name TEXT PRIMARY KEY)")});
             return QStringList();
         },
         O::Refused, "another program"},
        {"database-02", "an unstamped SQLite file with another program's tables",
         [](const QString& p, const QTemporaryDir&) {
             sqlite(p, {QStringLiteral("CREATE TABLE recipes (id INTEGER PRIMARY KEY, title TEXT)"),
                        QStringLiteral("PRAGMA user_version = 4")});
             return QStringList();
         },
         O::Refused, "another program"},
        {"database-03", "a text file named as the database",
         [](const QString& p, const QTemporaryDir&) {
             QFile f(p);
             EXPECT_TRUE(f.open(QIODevice::WriteOnly));
             f.write(
                 "Shopping: milk, eggs, bread. Not a database at all, but long enough to look like one.\n");
             return QStringList();
         },
         O::Refused, "not a Teach Me - Show Me database"},
        {"database-04", "random bytes written into the middle of a database",
         [](const QString& p, const QTemporaryDir&) {
             QFile::copy(QStringLiteral(TEACHSHOW_SOURCE_DIR "/tests/data/databases/damaged.db"), p);
             QFile::setPermissions(p, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
             return QStringList();
         },
         O::Refused, "damaged"},
        {"database-05", "a database of a newer version",
         [](const QString& p, const QTemporaryDir&) {
             ours(p, {QStringLiteral("PRAGMA user_version = %1").arg(schema::latestVersion() + 1)});
             return QStringList();
         },
         O::Refused, "newer version"},
        {"database-06", "a database of another house, given another --house",
         [](const QString& p, const QTemporaryDir& dir) {
             withBuiltInHouse(p);
             return QStringList{QStringLiteral("--house"), houseFile(dir, QStringLiteral("Rose Cottage"))};
         },
         O::Refused, "--replace-house"},
        {"database-07", "a database of an earlier version of another house, without --house",
         [](const QString& p, const QTemporaryDir&) {
             ours(p, {QStringLiteral("INSERT INTO house_info (key, value) VALUES ('name', 'Rose Cottage')")});
             return QStringList();
         },
         O::Refused, "--house"},
        {"database-08", "a database another program is writing",
         [](const QString&, const QTemporaryDir&) { return QStringList{QStringLiteral("held")}; }, O::Refused,
         "in use"},
        {"database-09", "--replace-house together with --read-only",
         [](const QString& p, const QTemporaryDir&) {
             ours(p);
             return QStringList{QStringLiteral("--replace-house"), QStringLiteral("--read-only")};
         },
         O::Refused, "read-only"},
        {"database-10", "a folder as the database",
         [](const QString& p, const QTemporaryDir&) {
             QDir().mkpath(p);
             return QStringList();
         },
         O::Refused, "folder"},
        {"database-11", "an empty file as the database",
         [](const QString& p, const QTemporaryDir&) {
             QFile f(p);
             EXPECT_TRUE(f.open(QIODevice::WriteOnly));
             return QStringList();
         },
         O::Accepted},
        {"database-12", "a house named \"%1 house\"",
         [](const QString&, const QTemporaryDir& dir) {
             return QStringList{QStringLiteral("--house"), houseFile(dir, QStringLiteral("%1 house"))};
         },
         O::Accepted},
    };
    return all;
}

void PrintTo(const DatabaseCase& c, std::ostream* os)
{
    *os << c.id;
}

const bool registered = [] {
    for (const DatabaseCase& c : cases())
        add({QString::fromLatin1(c.id), QStringLiteral("database file"), QString::fromUtf8(c.input),
             c.outcome});
    return true;
}();

QByteArray bytesOf(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QStringList filesIn(const QString& dir)
{
    return QDir(dir).entryList(QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name);
}

struct DatabaseCatalogue : testing::TestWithParam<DatabaseCase>
{
    QTemporaryDir dir;
};

TEST_P(DatabaseCatalogue, RefusedPlainlyAndUntouchedOrOpened)
{
    const DatabaseCase& c = GetParam();
    ASSERT_TRUE(registered);
    const QString path = dir.filePath(QStringLiteral("home.db"));
    QStringList args = c.make(path, dir);
    std::unique_ptr<AppContext> holder;
    QCommandLineParser parser;
    parser.addOption(dbOption());
    parser.addOption(houseOption());
    parser.addOption(readOnlyOption());
    parser.addOption(replaceHouseOption());
    if (args == QStringList{QStringLiteral("held")}) {
        args.clear();
        ASSERT_TRUE(parser.parse({QStringLiteral("teachshow"), QStringLiteral("--db"), path}));
        auto first = AppContext::open(parser);
        ASSERT_TRUE(first.ok()) << first.error().toStdString();
        holder = std::move(first).value();
        ASSERT_TRUE(holder->db->exec(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)")).ok());
    }
    ASSERT_TRUE(parser.parse(QStringList{QStringLiteral("teachshow"), QStringLiteral("--db"), path} + args))
        << parser.errorText().toStdString();
    const QByteArray before = bytesOf(path);
    const QStringList beside = filesIn(dir.path());
    auto ctx = AppContext::open(parser);
    if (c.outcome == Outcome::Refused) {
        ASSERT_FALSE(ctx.ok()) << c.id << " was accepted";
        EXPECT_EQ(messageProblem(ctx.error(), QString::fromUtf8(c.mention)), QString())
            << ctx.error().toStdString();
        EXPECT_EQ(bytesOf(path), before) << c.id << " changed the file";
        EXPECT_EQ(filesIn(dir.path()), beside) << c.id << " wrote beside the file";
    } else {
        ASSERT_TRUE(ctx.ok()) << ctx.error().toStdString();
        auto id = (*ctx)->db->run(QStringLiteral("PRAGMA application_id"));
        ASSERT_TRUE(id && id->next());
        EXPECT_EQ(id->value(0).toLongLong(), Database::kApplicationId);
        if (args.contains(QStringLiteral("--house"))) {
            EXPECT_EQ((*ctx)->house.name, QStringLiteral("%1 house"));
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, DatabaseCatalogue, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<DatabaseCase>& i) {
                             return QString::fromLatin1(i.param.id).remove(QLatin1Char('-')).toStdString();
                         });

} // namespace
} // namespace ts::catalogue
