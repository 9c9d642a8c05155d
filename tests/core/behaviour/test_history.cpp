// The robot's memory: entries with their pictures (bounded, removed with their entry) and the CSV
// export (RFC 4180 quoting, UTF-8, all or nothing).
#include "core/behaviour/history.h"
#include "core/behaviour/historycsv.h"
#include "support/testdb.h"

#include <QDir>
#include <QFile>
#include <QFileDevice>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace ts {
namespace {

struct HistoryTest : testing::Test
{
    HistoryEntry entry(Millis at, HistoryEntry::Event event,
                       const QString& detail = QStringLiteral("say “Hello”"))
    {
        HistoryEntry e;
        e.at = at;
        e.behaviourName = QStringLiteral("Greet");
        e.event = event;
        e.detail = detail;
        e.reason = QStringLiteral("the person is in the Hall");
        return e;
    }
    std::unique_ptr<Database> db = test::memoryDb();
    ActionHistory history{*db};
};

TEST_F(HistoryTest, PicturesAreKeptForStartsActionsAndFailures)
{
    int drawn = 0;
    history.setPictureProvider([&drawn] {
        ++drawn;
        return QByteArray("png-") + QByteArray::number(drawn);
    });
    const Millis t = test::at("2026-12-14 10:00");
    ASSERT_TRUE(history.record(entry(t, HistoryEntry::Event::Started)).ok());
    ASSERT_TRUE(history.record(entry(t, HistoryEntry::Event::Action)).ok());
    ASSERT_TRUE(history.record(entry(t + kMinute, HistoryEntry::Event::Completed)).ok());
    ASSERT_TRUE(history.record(entry(t + 2 * kMinute, HistoryEntry::Event::Failed)).ok());
    EXPECT_EQ(drawn, 2); // one drawing for the two entries of the same moment, none for "completed"

    auto list = history.between(t, t + kHour);
    ASSERT_TRUE(list.ok());
    ASSERT_EQ(list->size(), 4);
    EXPECT_TRUE(list->at(0).hasPicture);
    EXPECT_TRUE(list->at(1).hasPicture);
    EXPECT_FALSE(list->at(2).hasPicture);
    EXPECT_TRUE(list->at(3).hasPicture);
    EXPECT_EQ(*history.picture(list->at(1).id), QByteArray("png-1"));
    EXPECT_EQ(*history.picture(list->at(3).id), QByteArray("png-2"));
    EXPECT_TRUE(history.picture(list->at(2).id)->isEmpty());

    // Removing an entry removes its picture.
    ASSERT_TRUE(db->run(QStringLiteral("DELETE FROM action_history WHERE id = ?"), {list->at(3).id}).ok());
    EXPECT_EQ(history.pictureCount(), 2);
}

TEST_F(HistoryTest, WithoutAPictureTheEntryStands)
{
    history.setPictureProvider([] { return QByteArray(); }); // the scripted world draws nothing
    ASSERT_TRUE(history.record(entry(test::at("2026-12-14 10:00"), HistoryEntry::Event::Action)).ok());
    auto list = history.between(0, test::at("2026-12-15 00:00"));
    ASSERT_EQ(list->size(), 1);
    EXPECT_FALSE(list->first().hasPicture);
    EXPECT_EQ(history.pictureCount(), 0);
}

TEST_F(HistoryTest, PicturesAreBoundedAndThinned)
{
    history.setPictureProvider([] { return QByteArray("png"); });
    const Millis t = test::at("2026-12-14 10:00");
    for (int i = 0; i < 120; ++i)
        ASSERT_TRUE(history.record(entry(t + i * kMinute, HistoryEntry::Event::Action)).ok());
    EXPECT_EQ(history.pictureCount(), 120);
    history.setMaxPictures(30);
    EXPECT_EQ(history.pictureCount(), 30);
    auto list = history.between(t, t + kDay);
    ASSERT_EQ(list->size(), 120); // the entries stay
    EXPECT_FALSE(list->at(89).hasPicture);
    EXPECT_TRUE(list->at(90).hasPicture); // the newest are kept
    auto removed = history.thinPictures(t + 100 * kMinute);
    ASSERT_TRUE(removed.ok());
    EXPECT_EQ(*removed, 10);
    EXPECT_EQ(history.pictureCount(), 20);
}

TEST(HistoryCsv, FieldsAreQuotedOnlyWhenTheyMustBe)
{
    EXPECT_EQ(csv::field(QStringLiteral("plain")), QStringLiteral("plain"));
    EXPECT_EQ(csv::field(QStringLiteral("a, b")), QStringLiteral("\"a, b\""));
    EXPECT_EQ(csv::field(QStringLiteral("say \"hi\"")), QStringLiteral("\"say \"\"hi\"\"\""));
    EXPECT_EQ(csv::field(QStringLiteral("two\nlines")), QStringLiteral("\"two\nlines\""));
    EXPECT_EQ(csv::field(QString()), QString());
}

TEST(HistoryCsv, RowsHaveDateTimeBehaviourEventWhatWhy)
{
    HistoryCsvRow r;
    r.at = test::at("2026-12-14 12:00:05");
    r.behaviour = QStringLiteral("Medicine, noon");
    r.event = QStringLiteral("action");
    r.what = QStringLiteral("say “It's time for your \"yellow\" pills”");
    r.why = QStringLiteral("it is after 12:00\nand it was not said today");
    const QByteArray text = historyCsv({r});
    EXPECT_EQ(text, QByteArray("date,time,behaviour,event,what,why\r\n"
                               "2026-12-14,12:00:05,\"Medicine, noon\",action,"
                               "\"say \xE2\x80\x9CIt's time for your \"\"yellow\"\" pills\xE2\x80\x9D\","
                               "\"it is after 12:00\nand it was not said today\"\r\n"));
}

TEST(HistoryCsv, SavingWritesTheFileOrSaysWhyNot)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("history.csv"));
    ASSERT_TRUE(csv::save(path, "a,b\r\n").ok());
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), QByteArray("a,b\r\n"));

    // A folder that is not there (also refused for an administrator, who may write anywhere else).
    Status missing = csv::save(dir.filePath(QStringLiteral("gone/history.csv")), "x");
    ASSERT_FALSE(missing.ok());
    EXPECT_TRUE(missing.error().contains(QStringLiteral("“history.csv” could not be written")))
        << missing.error().toStdString();

    const QString locked = dir.filePath(QStringLiteral("locked"));
    ASSERT_TRUE(QDir().mkdir(locked));
    ASSERT_TRUE(QFile::setPermissions(locked, QFileDevice::ReadOwner | QFileDevice::ExeOwner));
    if (!QFile(locked + QStringLiteral("/probe")).open(QIODevice::WriteOnly)) {
        Status s = csv::save(locked + QStringLiteral("/history.csv"), "x");
        ASSERT_FALSE(s.ok());
        EXPECT_TRUE(s.error().contains(QStringLiteral("“history.csv” could not be written")))
            << s.error().toStdString();
        EXPECT_FALSE(QFile::exists(locked + QStringLiteral("/history.csv")));
    }
    QFile::setPermissions(locked, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    EXPECT_FALSE(csv::save(QString(), "x").ok());
}

} // namespace
} // namespace ts
