// AppContext and `teachshow sensors` (issue 11, items 1, 7 and 12): a database remembers its house,
// a different house is refused unless it is replaced on purpose (after a backup copy, its sensors'
// history kept), a second writer is refused with who holds the database, read-only writes nothing,
// and names holding "%1" or backslashes come out as they are.
#include "app/appcontext.h"
#include "app/commands.h"
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "support/testdb.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::app;

namespace {

struct AppContextTest : testing::Test
{
    QTemporaryDir dir;
    QString dbPath = dir.filePath(QStringLiteral("home.db"));

    /// A parser as main() makes it, given these arguments.
    static std::unique_ptr<QCommandLineParser> parser(const QStringList& args)
    {
        auto p = std::make_unique<QCommandLineParser>();
        p->addOption(dbOption());
        p->addOption(houseOption());
        p->addOption(readOnlyOption());
        p->addOption(replaceHouseOption());
        EXPECT_TRUE(p->parse(QStringList{QStringLiteral("teachshow")} + args))
            << p->errorText().toStdString();
        return p;
    }
    Result<std::unique_ptr<AppContext>> open(const QStringList& args, AppContext::Problem* problem = nullptr)
    {
        return AppContext::open(*parser(QStringList{QStringLiteral("--db"), dbPath} + args), nullptr,
                                AppContext::Options{}, problem);
    }

    /// The robot house renamed, without the kettle (51), written to a file.
    QString otherHouse(const QString& name = QStringLiteral("Rose Cottage"), const QString& sensorName = {})
    {
        QFile f(housefile::builtInPath());
        EXPECT_TRUE(f.open(QIODevice::ReadOnly));
        QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
        o.insert(QStringLiteral("name"), name);
        QJsonArray sensors;
        for (const QJsonValue& v : o.value(QStringLiteral("sensors")).toArray()) {
            QJsonObject s = v.toObject();
            if (s.value(QStringLiteral("id")).toInt() == 51)
                continue;
            if (!sensorName.isEmpty() && s.value(QStringLiteral("id")).toInt() == 1)
                s.insert(QStringLiteral("name"), sensorName);
            sensors.append(s);
        }
        o.insert(QStringLiteral("sensors"), sensors);
        const QString path = dir.filePath(name.left(4).trimmed() + QStringLiteral(".json"));
        QFile out(path);
        EXPECT_TRUE(out.open(QIODevice::WriteOnly));
        out.write(QJsonDocument(o).toJson());
        return path;
    }

    qint64 count(Database& db, const QString& sql)
    {
        auto q = db.run(sql);
        return q && q->next() ? q->value(0).toLongLong() : -1;
    }
    QStringList backups() const
    {
        return QDir(dir.path()).entryList({QStringLiteral("home-backup-*.db")}, QDir::Files);
    }
};

QByteArray bytesOf(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

TEST_F(AppContextTest, AStartWithoutHouseUsesTheHouseTheDatabaseHolds)
{
    const QString cottage = otherHouse();
    qint64 history = 0;
    {
        auto ctx = open({QStringLiteral("--house"), cottage});
        ASSERT_TRUE(ctx.ok()) << ctx.error().toStdString();
        (*ctx)->clock->advance(kMinute);
        ASSERT_TRUE((*ctx)->store->set(1, 1).ok());
        history = count(*(*ctx)->db, QStringLiteral("SELECT COUNT(*) FROM sensor_log"));
    }
    auto ctx = open({});
    ASSERT_TRUE(ctx.ok()) << ctx.error().toStdString();
    EXPECT_EQ((*ctx)->house.name, QStringLiteral("Rose Cottage"));
    EXPECT_EQ((*ctx)->store->find(51), nullptr);
    ASSERT_NE((*ctx)->store->find(1), nullptr);
    EXPECT_EQ((*ctx)->store->find(1)->value, 1);
    EXPECT_EQ(count(*(*ctx)->db, QStringLiteral("SELECT COUNT(*) FROM sensor_log")), history);
    EXPECT_TRUE(backups().isEmpty());
}

TEST_F(AppContextTest, ADifferentHouseIsRefusedAndChangesNothing)
{
    {
        auto ctx = open({});
        ASSERT_TRUE(ctx.ok()) << ctx.error().toStdString();
    }
    const QByteArray before = bytesOf(dbPath);
    AppContext::Problem problem;
    auto refused = open({QStringLiteral("--house"), otherHouse()}, &problem);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(problem.kind, AppContext::Problem::Kind::OtherHouse);
    EXPECT_EQ(problem.storedHouse, QStringLiteral("UH Robot House"));
    EXPECT_EQ(problem.wantedHouse, QStringLiteral("Rose Cottage"));
    EXPECT_TRUE(refused.error().contains(QStringLiteral("--replace-house"))) << refused.error().toStdString();
    EXPECT_TRUE(refused.error().contains(QStringLiteral("UH Robot House")));
    EXPECT_EQ(bytesOf(dbPath), before);
    EXPECT_TRUE(backups().isEmpty());
    auto again = open({});
    ASSERT_TRUE(again.ok());
    EXPECT_NE((*again)->store->find(51), nullptr);
}

TEST_F(AppContextTest, ReplacingTheHouseWritesABackupFirstAndRetiresSensors)
{
    qint64 kettleHistory = 0;
    {
        auto ctx = open({});
        ASSERT_TRUE(ctx.ok()) << ctx.error().toStdString();
        for (int i = 0; i < 3; ++i) {
            (*ctx)->clock->advance(kMinute);
            ASSERT_TRUE((*ctx)->store->set(51, 1 - (*ctx)->store->find(51)->value).ok());
        }
        kettleHistory =
            count(*(*ctx)->db, QStringLiteral("SELECT COUNT(*) FROM sensor_log WHERE sensor_id = 51"));
    }
    auto ctx = open({QStringLiteral("--house"), otherHouse(), QStringLiteral("--replace-house")});
    ASSERT_TRUE(ctx.ok()) << ctx.error().toStdString();
    EXPECT_EQ((*ctx)->house.name, QStringLiteral("Rose Cottage"));
    EXPECT_EQ((*ctx)->store->find(51), nullptr);
    EXPECT_EQ((*ctx)->store->retiredIds(), QList<int>{51});
    EXPECT_EQ(count(*(*ctx)->db, QStringLiteral("SELECT COUNT(*) FROM sensor_log WHERE sensor_id = 51")),
              kettleHistory);

    // The backup copy, beside the database and named with the date, holds the house as it was.
    ASSERT_EQ(backups().size(), 1);
    EXPECT_EQ((*ctx)->backupPath, dir.filePath(backups().first()));
    EXPECT_TRUE(backups().first().contains(QDate::currentDate().toString(QStringLiteral("yyyy-MM-dd"))));
    auto backup = Database::openReadOnly((*ctx)->backupPath);
    ASSERT_TRUE(backup.ok()) << backup.error().toStdString();
    EXPECT_EQ(houseinstaller::installedHouseName(**backup), QStringLiteral("UH Robot House"));
    EXPECT_EQ(count(**backup, QStringLiteral("SELECT COUNT(*) FROM sensors WHERE id = 51")), 1);
}

TEST_F(AppContextTest, ADatabaseOfAnEarlierVersionKeepsItsHouse)
{
    // Earlier versions kept only the house's name.
    {
        auto ctx = open({QStringLiteral("--house"), otherHouse()});
        ASSERT_TRUE(ctx.ok()) << ctx.error().toStdString();
        ASSERT_TRUE((*ctx)->db->exec(QStringLiteral("DELETE FROM house_info WHERE key <> 'name'")).ok());
    }
    const QByteArray before = bytesOf(dbPath);
    auto refused = open({});
    ASSERT_FALSE(refused.ok());
    EXPECT_TRUE(refused.error().contains(QStringLiteral("Rose Cottage"))) << refused.error().toStdString();
    EXPECT_TRUE(refused.error().contains(QStringLiteral("--house"))) << refused.error().toStdString();
    EXPECT_EQ(bytesOf(dbPath), before);
    auto same = open({QStringLiteral("--house"), otherHouse()});
    ASSERT_TRUE(same.ok()) << same.error().toStdString();
    EXPECT_FALSE(houseinstaller::stored(*(*same)->db).json.isEmpty()); // remembered from now on
}

TEST_F(AppContextTest, AFirstStartOnANewMachineMakesTheDataFolder)
{
    // The README's first command on a fresh machine: the data folder does not exist yet. It was refused
    // as "in use by another program", because the lock beside the database was taken before the folder
    // was made.
    dbPath = dir.filePath(QStringLiteral("home/.local/share/teachshow/teachshow.db"));
    AppContext::Problem problem;
    auto ctx = open({}, &problem);
    ASSERT_TRUE(ctx.ok()) << ctx.error().toStdString();
    EXPECT_EQ(problem.kind, AppContext::Problem::Kind::None);
    EXPECT_NE((*ctx)->lock, nullptr);
    EXPECT_TRUE(QFile::exists(dbPath));
    EXPECT_EQ((*ctx)->house.name, QStringLiteral("UH Robot House"));
}

TEST_F(AppContextTest, AFolderThatCannotBeMadeIsSaidSoNotInUse)
{
    QFile blocker(dir.filePath(QStringLiteral("share")));
    ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    dbPath = dir.filePath(QStringLiteral("share/teachshow/teachshow.db"));
    AppContext::Problem problem;
    auto ctx = open({}, &problem);
    ASSERT_FALSE(ctx.ok());
    EXPECT_NE(problem.kind, AppContext::Problem::Kind::Locked);
    EXPECT_TRUE(ctx.error().contains(QStringLiteral("could not be created"))) << ctx.error().toStdString();
}

TEST_F(AppContextTest, ASecondWriterIsRefusedWithWhoHoldsIt)
{
    auto first = open({});
    ASSERT_TRUE(first.ok()) << first.error().toStdString();
    AppContext::Problem problem;
    auto second = open({}, &problem);
    ASSERT_FALSE(second.ok());
    EXPECT_EQ(problem.kind, AppContext::Problem::Kind::Locked);
    EXPECT_EQ(problem.holder.pid, QCoreApplication::applicationPid());
    EXPECT_TRUE(second.error().contains(QStringLiteral("--read-only"))) << second.error().toStdString();
    EXPECT_TRUE(second.error().contains(QString::number(problem.holder.pid)));

    // Read-only is possible meanwhile, and writes nothing.
    ASSERT_TRUE((*first)->db->exec(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)")).ok());
    const QByteArray before = bytesOf(dbPath);
    auto reader = open({QStringLiteral("--read-only")});
    ASSERT_TRUE(reader.ok()) << reader.error().toStdString();
    EXPECT_TRUE((*reader)->readOnly);
    EXPECT_EQ((*reader)->lock, nullptr);
    EXPECT_EQ((*reader)->house.name, QStringLiteral("UH Robot House"));
    EXPECT_FALSE((*reader)->store->set(51, 1).ok());
    EXPECT_EQ(bytesOf(dbPath), before);
}

TEST_F(AppContextTest, AHouseNamedWithPercentOneIsNamedAsItIs)
{
    {
        auto ctx = open({QStringLiteral("--house"), otherHouse(QStringLiteral("%1 house"))});
        ASSERT_TRUE(ctx.ok()) << ctx.error().toStdString();
    }
    auto refused = open({QStringLiteral("--house"), otherHouse(QStringLiteral("%2 cottage"))});
    ASSERT_FALSE(refused.ok());
    EXPECT_TRUE(refused.error().contains(QStringLiteral("\"%1 house\""))) << refused.error().toStdString();
    EXPECT_TRUE(refused.error().contains(QStringLiteral("\"%2 cottage\""))) << refused.error().toStdString();
    EXPECT_TRUE(refused.error().contains(dbPath)) << refused.error().toStdString();
}

// `teachshow sensors`, run as a person runs it.
struct SensorsCommandTest : AppContextTest
{
    QByteArray out, err;
    int run(const QStringList& args)
    {
        QProcess p;
        p.start(QStringLiteral(TEACHSHOW_BINARY), QStringList{QStringLiteral("sensors")} + args);
        EXPECT_TRUE(p.waitForFinished(60000));
        out = p.readAllStandardOutput();
        err = p.readAllStandardError();
        return p.exitCode();
    }
};

TEST_F(SensorsCommandTest, WritesNothingAndCreatesNoDatabase)
{
    EXPECT_EQ(run({QStringLiteral("--db"), dbPath}), 0) << err.toStdString();
    EXPECT_TRUE(out.startsWith("UH Robot House: ")) << out.toStdString();
    EXPECT_FALSE(QFile::exists(dbPath));
    EXPECT_TRUE(QDir(dir.path()).entryList(QDir::Files).isEmpty());
    {
        auto ctx = open({QStringLiteral("--house"), otherHouse()});
        ASSERT_TRUE(ctx.ok()) << ctx.error().toStdString();
        ASSERT_TRUE((*ctx)->db->exec(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)")).ok());
    }
    const QByteArray before = bytesOf(dbPath);
    EXPECT_EQ(run({QStringLiteral("--db"), dbPath}), 0) << err.toStdString();
    EXPECT_TRUE(out.startsWith("Rose Cottage: ")) << out.toStdString();
    EXPECT_EQ(run({QStringLiteral("--db"), dbPath, QStringLiteral("--house"),
                   dir.filePath(QStringLiteral("x.json"))}),
              1);
    EXPECT_EQ(bytesOf(dbPath), before);
}

TEST_F(SensorsCommandTest, JsonIsValidForEveryName)
{
    const QString odd = QStringLiteral("C:\\taps\\hot \"%1\" %2 {x}");
    const QString house = otherHouse(QStringLiteral("Back\\slash %1 house"), odd);
    ASSERT_EQ(
        run({QStringLiteral("--db"), dbPath, QStringLiteral("--house"), house, QStringLiteral("--json")}), 0)
        << err.toStdString();
    int lines = 0;
    bool found = false;
    for (const QByteArray& line : out.split('\n')) {
        if (line.isEmpty())
            continue;
        QJsonParseError e;
        const QJsonDocument d = QJsonDocument::fromJson(line, &e);
        ASSERT_EQ(e.error, QJsonParseError::NoError) << line.toStdString();
        ++lines;
        found = found || d.object().value(QStringLiteral("name")).toString() == odd;
    }
    EXPECT_GT(lines, 50);
    EXPECT_TRUE(found);
    ASSERT_EQ(run({QStringLiteral("--db"), dbPath, QStringLiteral("--house"), house}), 0);
    EXPECT_TRUE(out.startsWith("Back\\slash %1 house: ")) << out.toStdString();
}

// `teachshow simulate --db` opens the database as every command does: an experiment on a home's
// database keeps the house it holds, and another --house is refused with nothing changed (issue 11
// item 1; before, simulate installed the built-in house and deleted the home's sensors with their history).
TEST_F(SensorsCommandTest, SimulateOnAHomesDatabaseKeepsItsHouseAndHistory)
{
    qint64 history = 0;
    {
        auto ctx = open({QStringLiteral("--house"), otherHouse()});
        ASSERT_TRUE(ctx.ok()) << ctx.error().toStdString();
        (*ctx)->clock->advance(kMinute);
        ASSERT_TRUE((*ctx)->store->set(1, 1).ok());
        history = count(*(*ctx)->db, QStringLiteral("SELECT COUNT(*) FROM sensor_log"));
    }
    auto simulate = [&](const QStringList& args) {
        QProcess p;
        p.start(QStringLiteral(TEACHSHOW_BINARY),
                QStringList{QStringLiteral("simulate"), QStringLiteral("--db"), dbPath,
                            QStringLiteral("--span"), QStringLiteral("10m"), QStringLiteral("--world"),
                            QStringLiteral("scripted")} +
                    args);
        EXPECT_TRUE(p.waitForFinished(120000));
        err = p.readAllStandardError();
        return p.exitCode();
    };
    EXPECT_EQ(simulate({}), 0) << err.toStdString();
    {
        auto ctx = open({});
        ASSERT_TRUE(ctx.ok()) << ctx.error().toStdString();
        EXPECT_EQ((*ctx)->house.name, QStringLiteral("Rose Cottage"));
        EXPECT_EQ((*ctx)->store->find(51), nullptr);
        EXPECT_GE(count(*(*ctx)->db, QStringLiteral("SELECT COUNT(*) FROM sensor_log WHERE sensor_id = 1")),
                  1);
        EXPECT_GE(count(*(*ctx)->db, QStringLiteral("SELECT COUNT(*) FROM sensor_log")), history);
        ASSERT_TRUE((*ctx)->db->exec(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)")).ok());
    }
    const QByteArray before = bytesOf(dbPath);
    const QString robotHouse = dir.filePath(QStringLiteral("robot-house.json"));
    ASSERT_TRUE(QFile::copy(housefile::builtInPath(), robotHouse));
    EXPECT_EQ(simulate({QStringLiteral("--house"), robotHouse}), 1);
    EXPECT_TRUE(err.contains("--replace-house")) << err.toStdString();
    EXPECT_EQ(bytesOf(dbPath), before);
    EXPECT_TRUE(backups().isEmpty());
}
