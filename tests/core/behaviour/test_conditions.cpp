// Every condition kind: its plain English, its compiled SQL (parameterised: no names or words in the
// statement), its refusals, and the agreement of the fast evaluation with the SQL on random states.
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/houseindex.h"
#include "support/testdb.h"
#include "support/testindex.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <gtest/gtest.h>
#include <random>

namespace ts {
namespace {

const QString kOddName = QStringLiteral("Grandma's \"Küche\" — 茶");

struct ConditionTest : testing::Test
{
    ConditionTest()
    {
        SensorDef odd;
        odd.id = 700;
        odd.name = kOddName;
        odd.kind = SensorKind::Semantic;
        odd.type = QStringLiteral("state");
        odd.activeWord = QStringLiteral("True");
        odd.inactiveWord = QStringLiteral("False");
        SensorDef activity;
        activity.id = 900;
        activity.name = QStringLiteral("Watching TV");
        activity.kind = SensorKind::Activity;
        activity.type = QStringLiteral("activity");
        EXPECT_TRUE(fx.store->defineMany({odd, activity}).ok());
        index = ts::test::openIndex(*fx.db, *fx.store);
    }

    ConditionPtr make(const char* json)
    {
        auto c = ConditionFactory::instance().create(QJsonDocument::fromJson(json).object(), *index,
                                                     QStringLiteral("c"));
        EXPECT_TRUE(c.ok()) << json << ": " << c.error().toStdString();
        return c.ok() ? *c : nullptr;
    }
    QString error(const char* json)
    {
        auto c = ConditionFactory::instance().create(QJsonDocument::fromJson(json).object(), *index,
                                                     QStringLiteral("c"));
        EXPECT_FALSE(c.ok()) << json;
        return c.ok() ? QString() : c.error();
    }
    bool sqlHolds(const Condition& c)
    {
        const CompiledSql s = c.sql();
        auto q = fx.db->run(s.statement, s.bind(fx.clock.now()));
        EXPECT_TRUE(q.ok()) << s.statement.toStdString() << ": " << q.error().toStdString();
        return q.ok() && q->next();
    }
    bool fastHolds(const Condition& c) { return c.evaluate(EvalContext::at(*fx.store, fx.clock.now())); }

    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    std::unique_ptr<HouseIndex> index;
};

struct TextCase
{
    const char* json;
    const char* text;
};

TEST_F(ConditionTest, EveryKindReadsAsPlainEnglish)
{
    const TextCase cases[] = {
        {R"({"kind":"sensor","sensor":"Microwave","value":"On"})", "the Microwave is On"},
        {R"({"kind":"sensor","sensor":54,"op":"!=","value":1})", "the Microwave is not On"},
        {R"({"kind":"sensor","sensor":"Kettle","op":">","value":0.5})", "the Kettle is above 0.5"},
        {R"({"kind":"sensor","sensor":"Kettle","op":"<","value":0.5})", "the Kettle is below 0.5"},
        {R"({"kind":"held","for":"1m","sensor":"Microwave","value":"On"})",
         "the Microwave has been On for more than 1 minute"},
        {R"({"kind":"held","for":"90m","condition":{"kind":"person_at","place":"Sofa Seat 0"}})",
         "the person has been at the Sofa, seat 1 for more than 90 minutes"},
        {R"({"kind":"within","within":"30s","sensor":"Doorbell","value":"Ringing"})",
         "the Doorbell was Ringing within the last 30 seconds"},
        {R"({"kind":"time","at":"7.30"})", "it is 07:30"},
        {R"({"kind":"time","after":"9pm"})", "it is after 21:00"},
        {R"({"kind":"time","before":"12:00"})", "it is before 12:00"},
        {R"({"kind":"time","from":"00:00","to":"17:00"})", "it is between 00:00 and 17:00"},
        {R"({"kind":"time","period":"afternoon"})", "it is the afternoon (12:00 to 18:00)"},
        {R"({"kind":"time","period":"night"})", "it is night (22:00 to 06:00)"},
        {R"({"kind":"weekdays","days":["Fri","Mon","Wednesday"]})", "it is a Monday, Wednesday or Friday"},
        {R"({"kind":"weekdays","days":["Thu"]})", "it is a Thursday"},
        {R"({"kind":"date","date":"2026-12-24"})", "it is 24 December 2026"},
        {R"({"kind":"every_days","n":3,"from":"2026-12-14"})",
         "it is one of every 3 days, counting from 14 December 2026"},
        {R"({"kind":"person_in","room":"Kitchen"})", "the person is in the Kitchen"},
        {R"({"kind":"person_at","place":"In the Kitchen"})", "the person is in the Kitchen"},
        {R"({"kind":"robot_at","place":"Hall Entrance"})", "the robot is at the Door to the hall"},
        {R"({"kind":"tray","state":"empty"})", "the robot's tray is empty"},
        {R"({"kind":"tray","state":"raised"})", "the robot's tray is raised"},
        {R"({"kind":"activity","activity":"Watching TV"})", "the person is “Watching TV”"},
        {R"({"kind":"activity","activity":900,"value":false})", "the person is not “Watching TV”"},
        {R"({"kind":"any","of":[{"kind":"sensor","sensor":"TV","value":"On"},{"kind":"tray","state":"full"}]})",
         "either the TV is On, or the robot's tray is full"},
        {R"({"kind":"not","condition":{"kind":"sensor","sensor":"TV","value":"On"}})", "the TV is not On"},
        {R"({"kind":"not","condition":{"kind":"time","after":"21:00"}})",
         "it is not so that it is after 21:00"},
    };
    for (const TextCase& c : cases) {
        ConditionPtr cond = make(c.json);
        ASSERT_TRUE(cond) << c.json;
        EXPECT_EQ(cond->text(*index), QString::fromUtf8(c.text)) << c.json;
    }
}

TEST_F(ConditionTest, NamesWithQuotesAndNonAsciiStayOutOfTheSql)
{
    ConditionPtr c = make(R"({"kind":"semantic","sensor":"Grandma's \"Küche\" — 茶","value":true})");
    ASSERT_TRUE(c);
    EXPECT_EQ(c->text(*index), QStringLiteral("“%1” is True").arg(kOddName));
    EXPECT_EQ(c->sql().statement, QStringLiteral("SELECT 1 FROM sensors WHERE id = ? AND value = ?"));
    EXPECT_FALSE(c->sql().display().contains(QStringLiteral("Küche")));
    EXPECT_FALSE(sqlHolds(*c));
    ASSERT_TRUE(fx.store->set(700, 1).ok());
    EXPECT_TRUE(sqlHolds(*c));
    // Written out by name (export), read back to the same condition.
    const QJsonObject named = c->toJson(index.get());
    EXPECT_EQ(named.value(QStringLiteral("sensor")).toString(), kOddName);
    auto again = ConditionFactory::instance().create(named, *index, QStringLiteral("c"));
    ASSERT_TRUE(again.ok()) << again.error().toStdString();
    EXPECT_EQ((*again)->toJson(), c->toJson());
}

TEST_F(ConditionTest, CompiledSqlBindsTimeFromTheClock)
{
    ConditionPtr held = make(R"({"kind":"held","for":"2m","sensor":"Kettle","value":"On"})");
    EXPECT_EQ(held->sql().statement,
              QStringLiteral("SELECT 1 FROM sensors WHERE id = ? AND value = ? AND changed_at + ? <= ?"));
    EXPECT_EQ(
        held->sql().display(),
        QStringLiteral("SELECT 1 FROM sensors WHERE id = 51 AND value = 1 AND changed_at + 120000 <= :now"));
    ConditionPtr bell = make(R"({"kind":"within","within":"30s","sensor":"Doorbell","value":1})");
    EXPECT_EQ(bell->sql().display(),
              QStringLiteral(
                  "SELECT 1 FROM sensors WHERE id = 59 AND ((value = 1 AND changed_at <= :now) OR"
                  " (last_active_value = 1 AND last_active_at + 30000 >= :now AND last_active_at <= :now))"));
    ConditionPtr days = make(R"({"kind":"weekdays","days":["Tue","Thu"]})");
    EXPECT_EQ(days->sql().display(), QStringLiteral("SELECT 1 WHERE :weekday IN (2, 4)"));
    ConditionPtr night = make(R"({"kind":"time","period":"night"})");
    EXPECT_EQ(night->sql().display(),
              QStringLiteral("SELECT 1 WHERE :time_of_day >= 79200000 OR :time_of_day < 21600000"));
    for (const ConditionPtr& c : {held, bell, days, night})
        EXPECT_FALSE(c->sql().statement.contains(QStringLiteral("now"), Qt::CaseInsensitive))
            << "never SQLite's own clock: " << c->sql().statement.toStdString();

    // The kettle goes on at 08:00; "for more than 2 minutes" turns true after 08:02 by the house clock.
    ASSERT_TRUE(fx.store->set(51, 1).ok());
    fx.clock.advance(2 * kMinute - 1);
    EXPECT_FALSE(sqlHolds(*held));
    fx.clock.advance(1);
    EXPECT_TRUE(sqlHolds(*held));
}

TEST_F(ConditionTest, DoorbellRungWithinTheLastThirtySeconds)
{
    ConditionPtr bell = make(R"({"kind":"within","within":"30s","sensor":"Doorbell","value":"Ringing"})");
    EXPECT_FALSE(fastHolds(*bell));
    ASSERT_TRUE(fx.store->set(59, 1).ok());
    fx.clock.advance(kSecond);
    ASSERT_TRUE(fx.store->set(59, 0).ok());
    fx.clock.advance(30 * kSecond);
    EXPECT_TRUE(fastHolds(*bell));
    EXPECT_TRUE(sqlHolds(*bell));
    fx.clock.advance(1);
    EXPECT_FALSE(fastHolds(*bell));
    EXPECT_FALSE(sqlHolds(*bell));
}

// Issue 11 item 4: a house started at an earlier time than its events (the window's clock at the wall
// clock after a run at 600x) announced a visitor nobody brought. Nothing stamped after now counts.
TEST_F(ConditionTest, NoConditionCountsAnEventFromTheFuture)
{
    ConditionPtr bell = make(R"({"kind":"within","within":"1m","sensor":"Doorbell","value":"Ringing"})");
    ConditionPtr tvOn = make(R"({"kind":"within","within":"1m","sensor":"TV","value":"On"})");
    ConditionPtr tvHeld = make(R"({"kind":"held","for":"10s","sensor":"TV","value":"On"})");
    const Millis then = fx.clock.now() + 4 * kHour; // far from the install: nothing else is that recent
    fx.clock.jumpTo(then);
    ASSERT_TRUE(fx.store->set(59, 1).ok()); // the bell rang and the TV went on: stamped later ...
    ASSERT_TRUE(fx.store->set(49, 1).ok());
    fx.clock.advance(kSecond);
    ASSERT_TRUE(fx.store->set(59, 0).ok());
    fx.clock.jumpTo(then - 30 * kSecond); // ... than the house's now
    for (const ConditionPtr& c : {bell, tvOn, tvHeld}) {
        EXPECT_FALSE(fastHolds(*c)) << c->text(*index).toStdString();
        EXPECT_FALSE(sqlHolds(*c)) << c->text(*index).toStdString();
    }
    // Once the house's time reaches them, they count as ever.
    fx.clock.jumpTo(then + 20 * kSecond);
    for (const ConditionPtr& c : {bell, tvOn, tvHeld}) {
        EXPECT_TRUE(fastHolds(*c)) << c->text(*index).toStdString();
        EXPECT_TRUE(sqlHolds(*c)) << c->text(*index).toStdString();
    }
}

TEST_F(ConditionTest, BadConditionsAreRefusedWithFieldAndReason)
{
    EXPECT_EQ(error(R"({"kind":"sensor","sensor":"Micro","value":1})"),
              QStringLiteral("c.sensor: there is no sensor called “Micro”"));
    EXPECT_EQ(error(R"({"kind":"sensor","sensor":"TV","value":"Maybe"})"),
              QStringLiteral("c.value: “Maybe” is not a value of “TV” (it can be “On” or “Off”)"));
    EXPECT_TRUE(error(R"({"kind":"sensor","sensor":"TV","op":"~"})").startsWith(QStringLiteral("c.op:")));
    EXPECT_TRUE(error(R"({"kind":"time","at":"25:61"})")
                    .startsWith(QStringLiteral("c.at: “25:61” is not a time of day")));
    EXPECT_TRUE(error(R"({"kind":"time","period":"teatime"})").startsWith(QStringLiteral("c.period:")));
    EXPECT_TRUE(
        error(R"({"kind":"time","from":"10:00","to":"10:00"})").contains(QStringLiteral("same time")));
    EXPECT_TRUE(error(R"({"kind":"weekdays","days":["Funday"]})").startsWith(QStringLiteral("c.days[0]:")));
    EXPECT_TRUE(error(R"({"kind":"date","date":"2026-02-30"})").startsWith(QStringLiteral("c.date:")));
    EXPECT_TRUE(error(R"({"kind":"held","for":"soon","sensor":"TV","value":1})")
                    .startsWith(QStringLiteral("c.for:")));
    EXPECT_TRUE(error(R"({"kind":"held","for":"1m","condition":{"kind":"time","after":"10:00"}})")
                    .contains(QStringLiteral("can be timed")));
    EXPECT_TRUE(
        error(R"({"kind":"robot_at","place":"Sofa Seat 0"})").contains(QStringLiteral("cannot go to")));
    EXPECT_TRUE(
        error(R"({"kind":"person_in","room":"Garden"})").contains(QStringLiteral("no room called “Garden”")));
    EXPECT_TRUE(error(R"({"kind":"semantic","sensor":"TV","value":1})")
                    .contains(QStringLiteral("not a semantic sensor")));
    EXPECT_TRUE(
        error(R"({"kind":"activity","activity":"TV"})").contains(QStringLiteral("not a learnt activity")));
    EXPECT_TRUE(error(R"({"kind":"any","of":[]})").startsWith(QStringLiteral("c.of:")));
    EXPECT_TRUE(
        error(R"({"kind":"any","of":[{"kind":"nope"}]})").startsWith(QStringLiteral("c.of[0].kind:")));
    EXPECT_TRUE(error(R"({"sensor":"TV"})").startsWith(QStringLiteral("c.kind:")));
}

// The wizard writes conditions through conditionjson's builders (issue 18 item 1): each builds what the
// factory reads, and reads back as the sentence a person would say.
TEST_F(ConditionTest, TheTypedBuildersWriteWhatTheFactoryReads)
{
    namespace cj = conditionjson;
    const struct
    {
        QJsonObject json;
        const char* text;
    } cases[] = {
        {cj::sensor(54, 1), "the Microwave is On"},
        {cj::within(30 * kSecond, cj::sensor(59, 1)), "the Doorbell was Ringing within the last 30 seconds"},
        {cj::held(5 * kMinute, cj::sensor(54, 1)), "the Microwave has been On for more than 5 minutes"},
        {cj::personIn(2), nullptr},
        {cj::robotAt(6), nullptr},
        {cj::personAt(7), nullptr},
        {cj::activity(900), "the person is “Watching TV”"},
        {cj::timeAfter(17 * kHour), nullptr},
        {cj::timeBetween(22 * kHour, 6 * kHour), nullptr},
        {cj::timePeriod(QStringLiteral("morning")), nullptr},
        {cj::weekdays({1, 3}), nullptr},
        {cj::any(QJsonArray{cj::sensor(54, 1), cj::sensor(49, 1)}), nullptr},
    };
    for (const auto& c : cases) {
        auto made = ConditionFactory::instance().create(c.json, *index, QStringLiteral("c"));
        ASSERT_TRUE(made.ok()) << QJsonDocument(c.json).toJson().toStdString() << made.error().toStdString();
        EXPECT_EQ((*made)->toJson(), c.json) << "reads back as written";
        if (c.text) {
            EXPECT_EQ((*made)->text(*index), QString::fromUtf8(c.text));
        }
    }
    EXPECT_TRUE(cj::isSensor(cj::sensor(54, 1)));
    EXPECT_TRUE(cj::isWithin(cj::within(kMinute, cj::sensor(59, 1))));
    EXPECT_EQ(cj::inner(cj::within(kMinute, cj::sensor(59, 1))), cj::sensor(59, 1));
    EXPECT_TRUE(cj::isAny(cj::any({})));
    EXPECT_TRUE(cj::isTime(cj::timeBefore(9 * kHour)));
    EXPECT_FALSE(cj::isSensor(cj::timeBefore(9 * kHour)));
}

// One sample at least of every kind the factory knows, nested or not: a kind added without one would
// have its SQL and its fast evaluation never compared (issue 18 item 1).
const char* const kAgreementSamples[] = {
    R"({"kind":"sensor","sensor":"Microwave","value":1})",
    R"({"kind":"sensor","sensor":"Microwave","op":"!=","value":1})",
    R"({"kind":"sensor","sensor":"Kettle","op":">","value":1})",
    R"({"kind":"sensor","sensor":"Kettle","op":"<","value":1})",
    R"({"kind":"held","for":"5m","sensor":"Microwave","value":1})",
    R"({"kind":"held","for":"20m","sensor":"TV","op":"!=","value":0})",
    R"({"kind":"held","for":"1h","condition":{"kind":"person_in","room":"Kitchen"}})",
    R"({"kind":"within","within":"30s","sensor":"Doorbell","value":1})",
    R"({"kind":"within","within":"10m","sensor":"Kettle","value":2})",
    R"({"kind":"within","within":"10m","sensor":"TV","value":0})",
    R"({"kind":"within","within":"45m","condition":{"kind":"person_at","place":"Sofa Seat 0"}})",
    R"({"kind":"time","at":"08:30"})",
    R"({"kind":"time","after":"12:00"})",
    R"({"kind":"time","before":"09:15"})",
    R"({"kind":"time","from":"10:00","to":"14:00"})",
    R"({"kind":"time","from":"22:00","to":"06:00"})",
    R"({"kind":"time","period":"morning"})",
    R"({"kind":"time","period":"evening"})",
    R"({"kind":"weekdays","days":["Mon","Thu","Sun"]})",
    R"({"kind":"date","date":"2026-12-15"})",
    R"({"kind":"every_days","n":2,"from":"2026-12-13"})",
    R"({"kind":"person_in","room":"Living Room"})",
    R"({"kind":"person_at","place":"Sofa Seat 0"})",
    R"({"kind":"robot_at","place":"Hall Entrance"})",
    R"({"kind":"tray","state":"raised"})",
    R"({"kind":"tray","state":"empty"})",
    R"({"kind":"semantic","sensor":700,"value":1})",
    R"({"kind":"activity","activity":"Watching TV"})",
    R"({"kind":"any","of":[{"kind":"sensor","sensor":"TV","value":1},{"kind":"held","for":"2m","sensor":"Microwave","value":1}]})",
    R"({"kind":"not","condition":{"kind":"within","within":"30s","sensor":"Doorbell","value":1}})",
};

void collectKinds(const QJsonValue& v, QSet<QString>& out)
{
    if (v.isArray())
        for (const QJsonValue& e : v.toArray())
            collectKinds(e, out);
    if (!v.isObject())
        return;
    const QJsonObject o = v.toObject();
    if (o.contains(QStringLiteral("kind")))
        out.insert(o.value(QStringLiteral("kind")).toString());
    for (const QJsonValue& e : o)
        collectKinds(e, out);
}

TEST(ConditionKinds, EveryRegisteredKindHasASampleInTheAgreementTest)
{
    QSet<QString> sampled;
    for (const char* k : kAgreementSamples)
        collectKinds(QJsonDocument::fromJson(k).object(), sampled);
    for (const QString& kind : ConditionFactory::instance().kinds())
        EXPECT_TRUE(sampled.contains(kind))
            << "no agreement sample of the condition kind " << kind.toStdString();
}

// The SQL is the definition: on many random house states the fast evaluation must agree with it.
TEST_F(ConditionTest, FastEvaluationAgreesWithTheSqlOnRandomStates)
{
    QList<ConditionPtr> conditions;
    for (const char* k : kAgreementSamples)
        conditions << make(k);
    std::mt19937 rng(12345);
    const QList<int> sensors{54, 51, 49, 59, 700, 900, sensorid::kTrayRaised, sensorid::kTrayFull};
    const QList<int> rooms{0, 1, 2, 10, 25};
    const QList<int> places{0, 6, 7, 14, 50, 51};
    int trueCount = 0;
    for (int state = 0; state < 1000; ++state) {
        fx.clock.advance(std::uniform_int_distribution<Millis>(0, 40 * kMinute)(rng));
        if (state % 97 == 0)
            fx.clock.advance(std::uniform_int_distribution<Millis>(0, 2 * kDay)(rng));
        auto set = [&](int id, double v) { EXPECT_TRUE(fx.store->set(id, v).ok()); };
        for (int id : sensors) {
            if (rng() % 3 == 0)
                set(id, double(rng() % 3 == 0 ? 2 : rng() % 2));
        }
        if (rng() % 4 == 0)
            set(sensorid::kPersonRoom, rooms.at(int(rng() % rooms.size())));
        if (rng() % 4 == 0)
            set(sensorid::kPersonPlace, places.at(int(rng() % places.size())));
        if (rng() % 4 == 0)
            set(sensorid::kRobotPlace, places.at(int(rng() % places.size())));
        if (rng() % 5 == 0)
            fx.clock.advance(std::uniform_int_distribution<Millis>(0, 40 * kSecond)(rng));
        for (int i = 0; i < conditions.size(); ++i) {
            const bool fast = fastHolds(*conditions.at(i));
            ASSERT_EQ(fast, sqlHolds(*conditions.at(i)))
                << kAgreementSamples[i] << " at " << housetime::format(fx.clock.now()).toStdString()
                << " (state " << state << ")";
            trueCount += fast ? 1 : 0;
        }
    }
    // Both answers occur often: the states are not all trivially false (or true).
    EXPECT_GT(trueCount, 3000);
    EXPECT_LT(trueCount, 27000);
}

} // namespace
} // namespace ts
