// Issue 12, item 5: Teach Me warns, while the person teaches, about combinations that cannot happen or
// will surprise: two moments that never coincide, "the moment it happens" for what is so already,
// conditions that are always true or can never all hold. A warning does not stop the person.

#include "guifixture.h"
#include "teachdriver.h"

#include <QLabel>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;

namespace {

struct WarningsTest : testing::Test
{
    GuiFixture f{at("2026-12-14 10:00")};
    TeachDriver d{f.window()};

    void SetUp() override
    {
        d.openNew();
        d.say(QStringLiteral("Hello"));
        ASSERT_TRUE(d.next()) << d.problem().toStdString();
    }
    /// The warning shown on the WHEN page (empty when none is shown).
    QString warning()
    {
        auto* l = d.wizard().currentPage()->findChild<QLabel*>(QStringLiteral("warnings"));
        EXPECT_NE(l, nullptr);
        return l && !l->isHidden() ? l->text() : QString();
    }
    void tv(const QString& state, const char* timing = "timingWhile")
    {
        d.houseThing(QStringLiteral("Living Room"), QStringLiteral("TV"), state, timing);
        d.learnCondition();
    }
};

} // namespace

TEST_F(WarningsTest, TwoMomentsThatNeverCoincide)
{
    tv(QStringLiteral("On"), "timingHappens");
    EXPECT_TRUE(warning().isEmpty()) << warning().toStdString();
    d.houseThing(QStringLiteral("Hall"), QStringLiteral("Doorbell"), QStringLiteral("Ringing"),
                 "timingWhile");
    d.learnCondition();
    EXPECT_TRUE(warning().contains(QStringLiteral("both moments"))) << warning().toStdString();
    EXPECT_TRUE(d.next()) << "a warning must not stop the person";
    auto* review = d.wizard().currentPage()->findChild<QLabel*>(QStringLiteral("warnings"));
    ASSERT_NE(review, nullptr);
    EXPECT_FALSE(review->isHidden()) << "the review page does not repeat the warning";
}

TEST_F(WarningsTest, TheMomentOfWhatIsSoAlready)
{
    f.apply(ScriptEvent::Action::Set, sensorId(f.house.house, QStringLiteral("TV")), 1);
    f.session().runFor(kSecond);
    tv(QStringLiteral("On"), "timingHappens");
    EXPECT_TRUE(warning().contains(QStringLiteral("It is so already"))) << warning().toStdString();
}

TEST_F(WarningsTest, AlwaysTrueAndNeverTrue)
{
    tv(QStringLiteral("On"));
    d.orWithAbove();
    tv(QStringLiteral("Off"));
    EXPECT_TRUE(warning().contains(QStringLiteral("always true"))) << warning().toStdString();

    d.wizard().draft().removeCondition(1);
    tv(QStringLiteral("Off"));
    EXPECT_TRUE(warning().contains(QStringLiteral("cannot be two things at once")))
        << warning().toStdString();
}

TEST_F(WarningsTest, AnOrdinaryCombinationHasNoWarning)
{
    tv(QStringLiteral("On"));
    d.place(false, QStringLiteral("Living Room Sofa Area"));
    d.learnCondition();
    EXPECT_TRUE(warning().isEmpty()) << warning().toStdString();
}
