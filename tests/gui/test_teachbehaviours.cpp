// The behaviours of DESIGN.md section 7 that need no learnt activity, taught through the wizard as a
// person would (TeachDriver), checked as stored by BehaviourService, then run in the simulated house
// on the stepped clock to see the robot act at the right time. Each records its clicks and keys;
// with TEACHSHOW_CLICKS=<file> the table is written there (docs/teaching-clicks.md is made from it).

#include "guifixture.h"
#include "teachdriver.h"
#include "teach/reviewpage.h"

#include <QFile>
#include <QTextStream>

#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;
using Kind = TemplateSpec::Kind;
using gui::WhenPage;

namespace {

struct ClickRow
{
    QString behaviour;
    int clicks = 0;
    int keys = 0;
};

QList<ClickRow>& clickRows()
{
    static QList<ClickRow> rows;
    return rows;
}

void recordClicks(const QString& behaviour, const TeachDriver& d)
{
    clickRows().append({behaviour, d.clicks, d.keys});
    std::printf("CLICKS | %s | %d | %d\n", behaviour.toUtf8().constData(), d.clicks, d.keys);
}

class ClickTable : public testing::Environment
{
public:
    void TearDown() override
    {
        const QString path = qEnvironmentVariable("TEACHSHOW_CLICKS");
        if (path.isEmpty() || clickRows().isEmpty())
            return;
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
            return;
        QTextStream out(&f);
        out << "| Behaviour | Clicks | Keys | Total |\n|---|---:|---:|---:|\n";
        for (const ClickRow& r : clickRows())
            out << "| " << r.behaviour << " | " << r.clicks << " | " << r.keys << " | " << r.clicks + r.keys << " |\n";
    }
};
[[maybe_unused]] const auto* g_table = testing::AddGlobalTestEnvironment(new ClickTable);

/// The one user behaviour stored (the newest when there are several).
UserBehaviour newest(gui::Session& s)
{
    auto list = s.behaviours().userBehaviours();
    EXPECT_TRUE(list.ok());
    EXPECT_FALSE(list->isEmpty());
    return list->isEmpty() ? UserBehaviour{} : list->last();
}

} // namespace

struct TeachBehaviourTest : testing::Test
{
};

// 7. Come to the table and remind you to take your medicine at 12pm (yellow pills) and 4pm (pink pills).
TEST_F(TeachBehaviourTest, MedicineReminderAtNoonAndFour)
{
    GuiFixture f(at("2026-12-14 11:50")); // a Monday
    TeachDriver d(f.window());
    d.openNew();
    d.goTo(QStringLiteral("Dining Room Table"));
    d.say(QStringLiteral("Take your yellow pills"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.diaryAt(QStringLiteral("12pm"));
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    EXPECT_TRUE(d.wizard().reviewPage()->summary().contains(QStringLiteral("Take your yellow pills")));
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    recordClicks(QStringLiteral("7. Medicine at 12pm (one reminder)"), d);

    d.openNew();
    d.goTo(QStringLiteral("Dining Room Table"));
    d.say(QStringLiteral("Take your pink pills"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.diaryAt(QStringLiteral("4pm"));
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();

    auto list = f.session().behaviours().userBehaviours();
    ASSERT_TRUE(list.ok());
    ASSERT_EQ(list->size(), 2);
    const UserBehaviour& noon = list->at(0);
    EXPECT_EQ(noon.spec.kind, Kind::Diary);
    EXPECT_EQ(noon.spec.time.value_or(-1), 12 * kHour);
    EXPECT_EQ(noon.spec.text, QStringLiteral("Take your yellow pills"));
    ASSERT_EQ(noon.spec.actions.size(), 1);
    EXPECT_EQ(noon.spec.actions[0]->kind(), QStringLiteral("move_to"));
    EXPECT_TRUE(noon.enabled);
    EXPECT_EQ(list->at(1).spec.time.value_or(-1), 16 * kHour);

    f.session().runFor(15 * kMinute); // to 12:05
    const Millis yellow = f.saidAt(QStringLiteral("Take your yellow pills"));
    ASSERT_GT(yellow, 0) << "the noon reminder was not said";
    EXPECT_GE(yellow, at("2026-12-14 12:00"));
    EXPECT_LT(yellow, at("2026-12-14 12:03"));
    EXPECT_TRUE(f.robotAt(placeId(f.house.house, QStringLiteral("Dining Room Table"))));
    EXPECT_EQ(f.timesSaid(QStringLiteral("Take your pink pills")), 0);

    f.session().jumpTo(at("2026-12-14 15:58"));
    f.session().runFor(6 * kMinute);
    const Millis pink = f.saidAt(QStringLiteral("Take your pink pills"));
    ASSERT_GT(pink, 0);
    EXPECT_GE(pink, at("2026-12-14 16:00"));
    EXPECT_EQ(f.timesSaid(QStringLiteral("Take your yellow pills")), 1) << "said once per occasion";
}

// 3. If the doorbell rings and the TV is on, say "There's someone at the door" and go to the hall.
TEST_F(TeachBehaviourTest, DoorbellWhileTheTvIsOn)
{
    GuiFixture f(at("2026-12-14 10:00"));
    TeachDriver d(f.window());
    d.openNew();
    d.say(QStringLiteral("There's someone at the door"));
    d.goTo(QStringLiteral("Hall Entrance"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.houseThing(QStringLiteral("Hall"), QStringLiteral("Doorbell"), QStringLiteral("Ringing"), "timingHappens");
    d.learnCondition();
    d.houseThing(QStringLiteral("Living Room"), QStringLiteral("TV"), QStringLiteral("On"));
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    recordClicks(QStringLiteral("3. Doorbell and TV on: say, go to the hall"), d);

    const UserBehaviour ub = newest(f.session());
    EXPECT_EQ(ub.spec.kind, Kind::Whenever);
    ASSERT_TRUE(ub.spec.trigger);
    EXPECT_EQ(ub.spec.trigger->sensorIds(), QList<int>{sensorId(f.house.house, QStringLiteral("Doorbell"))});
    ASSERT_EQ(ub.spec.also.size(), 1);

    const int bell = sensorId(f.house.house, QStringLiteral("Doorbell"));
    const int tv = sensorId(f.house.house, QStringLiteral("TV"));
    f.apply(ScriptEvent::Action::Press, bell); // TV off: nothing
    f.session().runFor(2 * kMinute);
    EXPECT_EQ(f.timesSaid(QStringLiteral("There's someone at the door")), 0);

    f.apply(ScriptEvent::Action::Set, tv, 1);
    f.session().runFor(10 * kSecond);
    const Millis rang = f.now();
    f.apply(ScriptEvent::Action::Press, bell);
    f.session().runFor(2 * kMinute);
    const Millis said = f.saidAt(QStringLiteral("There's someone at the door"));
    ASSERT_GT(said, 0);
    EXPECT_LT(said - rang, 5 * kSecond);
    EXPECT_TRUE(f.robotAt(placeId(f.house.house, QStringLiteral("Hall Entrance"))));
    EXPECT_EQ(f.timesSaid(QStringLiteral("There's someone at the door")), 1);
}
