// Faults (issue 18 item 2): a write nobody waits for is reported once per message, never dropped, and
// its repeats are counted; listeners hear each new sentence once.
#include "core/util/faults.h"

#include <gtest/gtest.h>

namespace ts {
namespace {

struct FaultsTest : testing::Test
{
    void SetUp() override { faults::reset(); }
    void TearDown() override { faults::reset(); }
};

TEST_F(FaultsTest, TheSameFailureIsSaidOnceAndCounted)
{
    QStringList heard;
    const int handle = faults::addListener([&](const QString& s) { heard << s; });
    for (int i = 0; i < 5; ++i)
        faults::report(QStringLiteral("writing the history"), QStringLiteral("disk is full"));
    faults::report(QStringLiteral("saving sensor 51"), QStringLiteral("disk is full"));
    faults::removeListener(handle);
    faults::report(QStringLiteral("saving sensor 52"), QStringLiteral("disk is full"));

    EXPECT_EQ(faults::count(), 7);
    EXPECT_EQ(faults::reported(), (QStringList{QStringLiteral("writing the history: disk is full"),
                                               QStringLiteral("saving sensor 51: disk is full"),
                                               QStringLiteral("saving sensor 52: disk is full")}));
    EXPECT_EQ(heard, (QStringList{QStringLiteral("writing the history: disk is full"),
                                  QStringLiteral("saving sensor 51: disk is full")}))
        << "a removed listener hears nothing more";
}

TEST_F(FaultsTest, CheckReportsOnlyFailures)
{
    EXPECT_TRUE(faults::check(QStringLiteral("a"), Result<int>(3)));
    EXPECT_TRUE(faults::check(QStringLiteral("b"), Status()));
    EXPECT_FALSE(faults::check(QStringLiteral("c"), Status(fail(QStringLiteral("no")))));
    EXPECT_EQ(faults::reported(), QStringList{QStringLiteral("c: no")});
}

} // namespace
} // namespace ts
