// Condition::nextChange, the question headless jumping asks every condition: until when is my answer
// sure to stay what it is if no sensor changes? On random house states the SQL (the definition) must
// give the same answer at every moment before that time, and, for the kinds that know it exactly,
// another answer at that time.
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/houseindex.h"
#include "support/testdb.h"
#include "support/testindex.h"

#include <QJsonDocument>
#include <gtest/gtest.h>
#include <random>

namespace ts {
namespace {

struct NextChangeTest : testing::Test
{
    NextChangeTest() { index = ts::test::openIndex(*fx.db, *fx.store); }

    ConditionPtr make(const char* json)
    {
        auto c = ConditionFactory::instance().create(QJsonDocument::fromJson(json).object(), *index,
                                                     QStringLiteral("c"));
        EXPECT_TRUE(c.ok()) << json << ": " << c.error().toStdString();
        return c.ok() ? *c : nullptr;
    }
    /// The SQL's answer at house time t, the sensors as they are now.
    bool sqlAt(const Condition& c, Millis t)
    {
        const CompiledSql s = c.sql();
        auto q = fx.db->run(s.statement, s.bind(t));
        EXPECT_TRUE(q.ok()) << s.statement.toStdString();
        return q.ok() && q->next();
    }
    Millis next(const Condition& c) { return c.nextChange(EvalContext::at(*fx.store, fx.clock.now())); }
    void set(int id, double v) { ASSERT_TRUE(fx.store->set(id, v).ok()); }

    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    std::unique_ptr<HouseIndex> index;
};

struct Kind
{
    const char* json;
    bool exact; ///< the answer changes exactly at nextChange
};

TEST_F(NextChangeTest, NoAnswerChangesBeforeItsNextChangeOnRandomStates)
{
    const Kind kinds[] = {
        {R"({"kind":"sensor","sensor":"Microwave","value":1})", false},
        {R"({"kind":"sensor","sensor":"Kettle","op":">","value":1})", false},
        {R"({"kind":"held","for":"5m","sensor":"Microwave","value":1})", true},
        {R"({"kind":"held","for":"20m","sensor":"TV","op":"!=","value":0})", true},
        {R"({"kind":"held","for":"1h","condition":{"kind":"person_in","room":"Kitchen"}})", true},
        {R"({"kind":"within","within":"30s","sensor":"Doorbell","value":1})", true},
        {R"({"kind":"within","within":"10m","sensor":"Kettle","value":2})", true},
        {R"({"kind":"within","within":"10m","sensor":"TV","value":0})", false},
        {R"({"kind":"within","within":"10m","sensor":"Kettle","value":0})", false},
        {R"({"kind":"within","within":"45m","condition":{"kind":"person_at","place":"Sofa Seat 0"}})", true},
        {R"({"kind":"time","at":"08:30"})", true},
        {R"({"kind":"time","after":"12:00"})", true},
        {R"({"kind":"time","before":"09:15"})", true},
        {R"({"kind":"time","from":"10:00","to":"14:00"})", true},
        {R"({"kind":"time","from":"22:00","to":"06:00"})", true},
        {R"({"kind":"time","period":"afternoon"})", true},
        {R"({"kind":"weekdays","days":["Mon","Thu","Sun"]})", false},
        {R"({"kind":"date","date":"2026-12-15"})", false},
        {R"({"kind":"every_days","n":2,"from":"2026-12-13"})", true},
        {R"({"kind":"person_in","room":"Living Room"})", false},
        {R"({"kind":"tray","state":"raised"})", false},
        {R"({"kind":"any","of":[{"kind":"sensor","sensor":"TV","value":1},{"kind":"held","for":"2m","sensor":"Microwave","value":1}]})",
         false},
        {R"({"kind":"not","condition":{"kind":"within","within":"30s","sensor":"Doorbell","value":1}})",
         true},
        {R"({"kind":"any","of":[{"kind":"time","at":"12:00"},{"kind":"weekdays","days":["Tue"]}]})", false},
    };
    QList<ConditionPtr> conditions;
    for (const Kind& k : kinds)
        conditions << make(k.json);
    std::mt19937 rng(4711);
    const QList<int> sensors{54, 51, 49, 59, sensorid::kTrayRaised};
    const QList<int> rooms{0, 1, 2, 10};
    const QList<int> places{0, 6, 7, 14};
    int finite = 0, exactChecked = 0;
    for (int state = 0; state < 300; ++state) {
        fx.clock.advance(std::uniform_int_distribution<Millis>(0, 20 * kMinute)(rng));
        if (state % 37 == 0)
            fx.clock.advance(std::uniform_int_distribution<Millis>(0, 2 * kDay)(rng));
        for (int id : sensors)
            if (rng() % 3 == 0)
                set(id, double(rng() % 3 == 0 ? 2 : rng() % 2));
        if (rng() % 4 == 0)
            set(sensorid::kPersonRoom, rooms.at(int(rng() % rooms.size())));
        if (rng() % 4 == 0)
            set(sensorid::kPersonPlace, places.at(int(rng() % places.size())));
        if (rng() % 3 == 0)
            fx.clock.advance(std::uniform_int_distribution<Millis>(0, 40 * kSecond)(rng));
        const Millis now = fx.clock.now();
        for (int i = 0; i < conditions.size(); ++i) {
            const Condition& c = *conditions.at(i);
            const Millis w = next(c);
            ASSERT_GT(w, now) << kinds[i].json;
            const bool answer = sqlAt(c, now);
            ASSERT_EQ(answer, c.evaluate(EvalContext::at(*fx.store, now))) << kinds[i].json;
            const Millis horizon = std::min(w, now + 8 * kDay);
            QList<Millis> probes{now + 1, horizon - 1};
            for (int k = 0; k < 8; ++k)
                probes << std::uniform_int_distribution<Millis>(now, horizon - 1)(rng);
            for (Millis t : probes)
                ASSERT_EQ(sqlAt(c, t), answer)
                    << kinds[i].json << " changed at " << housetime::format(t).toStdString()
                    << ", before its next change at "
                    << (w == kNever ? std::string("never") : housetime::format(w).toStdString()) << " (now "
                    << housetime::format(now).toStdString() << ")";
            if (w == kNever)
                continue;
            ++finite;
            if (kinds[i].exact) {
                ASSERT_NE(sqlAt(c, w), answer) << kinds[i].json << " did not change at its next change, "
                                               << housetime::format(w).toStdString();
                ++exactChecked;
            }
        }
    }
    // The states exercise the timed answers, not only "never".
    EXPECT_GT(finite, 2000);
    EXPECT_GT(exactChecked, 1500);
}

TEST_F(NextChangeTest, ValueKindsChangeOnlyWithTheirSensor)
{
    set(49, 1);
    EXPECT_EQ(next(*make(R"({"kind":"sensor","sensor":"TV","value":1})")), kNever);
    EXPECT_EQ(next(*make(R"({"kind":"person_in","room":"Kitchen"})")), kNever);
}

TEST_F(NextChangeTest, HeldForMoreThanChangesWhenTheDurationIsReached)
{
    const ConditionPtr c = make(R"({"kind":"held","for":"20m","sensor":"TV","value":1})");
    EXPECT_EQ(next(*c), kNever); // the TV is off: only switching it on changes that
    set(49, 1);
    const Millis on = fx.clock.now();
    EXPECT_EQ(next(*c), on + 20 * kMinute);
    fx.clock.advance(20 * kMinute);
    EXPECT_TRUE(c->evaluate(EvalContext::at(*fx.store, fx.clock.now())));
    EXPECT_EQ(next(*c), kNever); // held long enough: stays so until the TV changes
}

TEST_F(NextChangeTest, WithinTheLastChangesWhenThePastLeavesTheWindow)
{
    const ConditionPtr rang = make(R"({"kind":"within","within":"30s","sensor":"Doorbell","value":1})");
    set(59, 1);
    fx.clock.advance(2 * kSecond);
    set(59, 0);
    // It was last heard ringing when it fell silent; "within the last 30 s" includes 30 s ago.
    const Millis silent = fx.clock.now();
    EXPECT_EQ(next(*rang), silent + 30 * kSecond + 1);
    EXPECT_TRUE(sqlAt(*rang, silent + 30 * kSecond));
    EXPECT_FALSE(sqlAt(*rang, silent + 30 * kSecond + 1));

    // "was Off within the last 10 minutes": it stopped being Off when it came on.
    const ConditionPtr off = make(R"({"kind":"within","within":"10m","sensor":"TV","value":0})");
    set(49, 1);
    const Millis on = fx.clock.now();
    EXPECT_EQ(next(*off), on + 10 * kMinute);
    EXPECT_TRUE(sqlAt(*off, on + 10 * kMinute - 1));
    EXPECT_FALSE(sqlAt(*off, on + 10 * kMinute));
}

TEST_F(NextChangeTest, TimesOfDayChangeAtTheirEndsAndDaysAtMidnight)
{
    // 08:00 on Monday 14 December.
    EXPECT_EQ(next(*make(R"({"kind":"time","at":"14:00"})")), test::at("2026-12-14 14:00"));
    EXPECT_EQ(next(*make(R"({"kind":"time","from":"22:00","to":"06:00"})")), test::at("2026-12-14 22:00"));
    EXPECT_EQ(next(*make(R"({"kind":"time","before":"08:00"})")), test::at("2026-12-15 00:00"));
    EXPECT_EQ(next(*make(R"({"kind":"time","after":"08:00"})")), test::at("2026-12-15 00:00"));
    EXPECT_EQ(next(*make(R"({"kind":"weekdays","days":["Thu"]})")), test::at("2026-12-15 00:00"));
}

} // namespace
} // namespace ts
