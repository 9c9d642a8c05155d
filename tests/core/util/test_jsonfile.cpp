// Reading a file whole (jsonfile::read): everything up to the limit, in pieces, and a clear refusal one
// byte over it.
#include "core/util/jsonfile.h"

#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace ts {
namespace {

QString writeFile(const QTemporaryDir& dir, const QByteArray& bytes)
{
    const QString path = dir.filePath(QStringLiteral("data.txt"));
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
    return path;
}

TEST(JsonFileRead, AFileOfExactlyTheLimitIsReadWhole)
{
    QTemporaryDir dir;
    QByteArray bytes(1024 * 1024, 'a');
    for (qsizetype i = 0; i < bytes.size(); i += 4093)
        bytes[i] = char('0' + i % 10); // not one repeated piece: every part must land where it was
    auto read = jsonfile::read(writeFile(dir, bytes), QStringLiteral("data set"), 1);
    ASSERT_TRUE(read.ok()) << read.error().toStdString();
    EXPECT_EQ(*read, bytes);
}

TEST(JsonFileRead, OneByteOverTheLimitIsRefusedInWords)
{
    QTemporaryDir dir;
    auto read =
        jsonfile::read(writeFile(dir, QByteArray(1024 * 1024 + 1, 'a')), QStringLiteral("data set"), 1);
    ASSERT_FALSE(read.ok());
    EXPECT_EQ(read.error(), QStringLiteral("data.txt: the data set file is larger than 1 MB"));
}

TEST(JsonFileRead, ASmallAndAnEmptyFileAreReadAsTheyAre)
{
    QTemporaryDir dir;
    auto small = jsonfile::read(writeFile(dir, "line 1\nline 2\n"), QStringLiteral("data set"), 128);
    ASSERT_TRUE(small.ok());
    EXPECT_EQ(*small, QByteArray("line 1\nline 2\n"));
    auto empty = jsonfile::read(writeFile(dir, QByteArray()), QStringLiteral("data set"), 128);
    ASSERT_TRUE(empty.ok());
    EXPECT_TRUE(empty->isEmpty());
}

} // namespace
} // namespace ts
