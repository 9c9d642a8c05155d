// "Why didn't it do it?": the sensors are rebuilt from the log at a past moment and each condition is
// judged there (timed ones at that moment, not now), with a verdict in plain words.
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/explainer.h"
#include "core/behaviour/houseindex.h"
#include "support/testdb.h"
#include "support/testindex.h"

#include <gtest/gtest.h>

namespace ts {
namespace {

struct ExplainerTest : testing::Test
{
    ExplainerTest()
        : indexOpened(ts::test::openIndex(*fx.db, *fx.store)), index(*indexOpened),
          service(*fx.db, *fx.store, index), explainer(service, *fx.store, index)
    {
        EXPECT_TRUE(index.refresh().ok());
        EXPECT_TRUE(service.ensureBuiltInSkills().ok());
    }
    int teach(const char* userBehaviour)
    {
        const QByteArray json =
            QByteArray(R"({"format": "teachshow-behaviours", "version": 1, "user_behaviours": [)") +
            userBehaviour + "]}";
        auto n = service.importJson(json, QStringLiteral("test.json"));
        EXPECT_TRUE(n.ok()) << n.error().toStdString();
        auto all = service.userBehaviours();
        return all && !all->isEmpty() ? all->last().id : 0;
    }
    // Moves the clock to `when` and sets the sensor there.
    void setAt(const char* when, int sensor, double value)
    {
        fx.clock.jumpTo(test::at(when));
        ASSERT_TRUE(fx.store->set(sensor, value).ok());
    }
    int sensor(const char* name) const { return fx.store->idByName(QString::fromUtf8(name)); }
    int room(const char* name) const
    {
        for (const Location& l : index.rooms())
            if (l.name == QLatin1String(name))
                return l.id;
        return 0;
    }

    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    std::unique_ptr<HouseIndex> indexOpened;
    HouseIndex& index;
    BehaviourService service;
    Explainer explainer;
};

TEST_F(ExplainerTest, AConditionThatFailedAtOneTimeAndHeldAtAnother)
{
    const int id = teach(R"({"template": "state", "name": "Join me",
        "conditions": [{"kind": "sensor", "sensor": "TV", "value": "On"},
                       {"kind": "person_in", "room": "Living Room"}],
        "actions": [{"do": "say", "text": "Shall I join you?"}]})");
    ASSERT_GT(id, 0);
    const int livingRoom = room("Living Room");
    ASSERT_GT(livingRoom, 0);
    setAt("2026-12-14 11:00", sensor("TV"), 1);
    setAt("2026-12-14 11:00", sensorid::kPersonRoom, room("Kitchen"));
    setAt("2026-12-14 12:30", sensorid::kPersonRoom, livingRoom);
    setAt("2026-12-14 15:00", sensor("TV"), 0); // now the TV is off: the past must not be judged on it

    auto noon = explainer.explain(id, test::at("2026-12-14 12:00"));
    ASSERT_TRUE(noon.ok()) << noon.error().toStdString();
    EXPECT_EQ(noon->behaviourName, QStringLiteral("Join me"));
    ASSERT_EQ(noon->checks.size(), 3);
    EXPECT_TRUE(noon->checks[0].held);
    EXPECT_EQ(noon->checks[0].text, QStringLiteral("the TV is On"));
    EXPECT_FALSE(noon->checks[1].held);
    EXPECT_EQ(noon->checks[1].text, QStringLiteral("the person is in the Living room"));
    EXPECT_TRUE(noon->checks[2].bookkeeping);
    EXPECT_FALSE(noon->checks[2].text.contains(QLatin1String("armed")));
    EXPECT_FALSE(noon->allHeld);
    EXPECT_EQ(noon->verdict,
              QStringLiteral("At 12:00 it did not run because: the person was not in the Living room."));

    auto later = explainer.explain(id, test::at("2026-12-14 13:00"));
    ASSERT_TRUE(later.ok()) << later.error().toStdString();
    EXPECT_TRUE(later->allHeld);
    for (const ConditionCheck& c : later->checks)
        EXPECT_TRUE(c.held) << c.text.toStdString();
    EXPECT_EQ(later->verdict, QStringLiteral("At 13:00 everything it waits for was true, so it could run."));
}

TEST_F(ExplainerTest, TimedConditionsAreJudgedAtThatMomentNotNow)
{
    const int id = teach(R"({"template": "duration", "name": "Too much TV",
        "conditions": [{"kind": "sensor", "sensor": "TV", "value": "On"}], "for": "30m",
        "actions": [{"do": "say", "text": "Time for a walk?"}]})");
    ASSERT_GT(id, 0);
    setAt("2026-12-14 09:00", sensor("TV"), 1);
    setAt("2026-12-14 10:00", sensor("TV"), 0);
    fx.clock.jumpTo(test::at("2026-12-14 18:00"));

    auto early = explainer.explain(id, test::at("2026-12-14 09:20"));
    ASSERT_TRUE(early.ok()) << early.error().toStdString();
    EXPECT_FALSE(early->checks.first().held);
    EXPECT_EQ(
        early->verdict,
        QStringLiteral("At 09:20 it did not run because: the TV had not been On for more than 30 minutes."));

    auto late = explainer.explain(id, test::at("2026-12-14 09:45"));
    ASSERT_TRUE(late.ok()) << late.error().toStdString();
    EXPECT_TRUE(late->checks.first().held);
    EXPECT_TRUE(late->allHeld);

    // And now (18:00) it does not hold: the TV is off.
    auto now = explainer.explain(id, test::at("2026-12-14 18:00"));
    ASSERT_TRUE(now.ok());
    EXPECT_FALSE(now->checks.first().held);
}

TEST_F(ExplainerTest, WithinTheLastIsCountedBackFromThatMoment)
{
    const int id = teach(R"({"template": "whenever", "name": "Door",
        "trigger": {"kind": "within", "within": "1m", "sensor": "Doorbell", "value": "Ringing"},
        "actions": [{"do": "say", "text": "Someone is at the door"}]})");
    ASSERT_GT(id, 0);
    setAt("2026-12-14 10:00:00", sensor("Doorbell"), 1);
    setAt("2026-12-14 10:00:02", sensor("Doorbell"), 0);
    fx.clock.jumpTo(test::at("2026-12-14 11:00"));

    // The whenever group decides in "Door-noticed": its event is what the person taught.
    auto during = explainer.explain(id, test::at("2026-12-14 10:00:40"));
    ASSERT_TRUE(during.ok()) << during.error().toStdString();
    ASSERT_FALSE(during->checks.isEmpty());
    EXPECT_TRUE(during->checks.first().text.contains(QLatin1String("Doorbell")));
    EXPECT_TRUE(during->checks.first().held);
    auto after = explainer.explain(id, test::at("2026-12-14 10:05"));
    ASSERT_TRUE(after.ok());
    EXPECT_FALSE(after->checks.first().held);
    EXPECT_TRUE(
        after->verdict.contains(QLatin1String("the Doorbell was not Ringing within the last 1 minute")))
        << after->verdict.toStdString();
}

TEST_F(ExplainerTest, TimesItCannotKnowAreRefusedPlainly)
{
    const int id = teach(R"({"template": "state", "name": "Lamp",
        "conditions": [{"kind": "sensor", "sensor": "TV", "value": "On"}],
        "actions": [{"do": "say", "text": "Hello"}]})");
    fx.clock.jumpTo(test::at("2026-12-14 09:00"));
    auto future = explainer.explain(id, test::at("2026-12-14 10:00"));
    ASSERT_FALSE(future.ok());
    EXPECT_TRUE(future.error().contains(QLatin1String("has not come yet")));
    auto before = explainer.explain(id, test::at("2026-12-13 10:00"));
    ASSERT_FALSE(before.ok());
    EXPECT_TRUE(before.error().contains(QStringLiteral("had not taught me “Lamp” yet")))
        << before.error().toStdString();
    EXPECT_FALSE(explainer.explain(9999, test::at("2026-12-14 08:30")).ok());
}

TEST(ExplainerSentences, NegationsReadAsEnglish)
{
    EXPECT_EQ(Explainer::notHeldSentence(QStringLiteral("the TV is On")),
              QStringLiteral("the TV was not On"));
    EXPECT_EQ(Explainer::notHeldSentence(QStringLiteral("the Microwave is not Off")),
              QStringLiteral("the Microwave was Off"));
    EXPECT_EQ(Explainer::notHeldSentence(QStringLiteral("it is after 21:00")),
              QStringLiteral("it was not after 21:00"));
    EXPECT_EQ(Explainer::notHeldSentence(QStringLiteral("the person is “Sitting is fun”")),
              QStringLiteral("the person was not “Sitting is fun”"));
    EXPECT_EQ(Explainer::notHeldSentence(QStringLiteral("“Bob is here” is Yes")),
              QStringLiteral("“Bob is here” was not Yes"));
    EXPECT_EQ(Explainer::notHeldSentence(QStringLiteral("either A, or B")),
              QStringLiteral("none of these was so: A, or B"));
}

} // namespace
} // namespace ts
