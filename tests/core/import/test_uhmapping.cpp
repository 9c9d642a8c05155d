// Mapping the original's sequences onto our house: each rule and action kind on small data made for
// it, the real 2013 dump's outcome, and the import's all-or-nothing save.
#include "core/behaviour/behaviourstore.h"
#include "core/behaviour/houseindex.h"
#include "core/import/uhdump.h"
#include "core/import/uhimporter.h"
#include "core/import/uhmapping.h"
#include "core/import/uhreport.h"
#include "support/testdb.h"
#include "support/testindex.h"

#include <QJsonDocument>
#include <gtest/gtest.h>

namespace ts::test {
namespace {

struct UhMappingTest : testing::Test
{
    HouseFixture fx{at("2026-12-14 08:00")};
    std::unique_ptr<HouseIndex> indexOpened = ts::test::openIndex(*fx.db, *fx.store);
    HouseIndex& index = *indexOpened;

    uh::Data data;
    void sequence(const QString& name, bool schedulable = true, int priority = 30)
    {
        data.sequences << uh::Sequence{name, priority, true, schedulable, QStringLiteral("user"), name, 1};
    }
    void rule(const QString& seq, const QString& text, const QString& sql)
    {
        data.rules << uh::Rule{seq, int(data.rules.size()), QLatin1Char('R'), false, 0, text, sql, {}, 1};
    }
    void action(const QString& seq, const QString& text, const QString& csv)
    {
        data.rules << uh::Rule{seq, int(data.rules.size()), QLatin1Char('A'), false, 0, text, {}, csv, 1};
    }
    const uh::MappedSequence& mapped(const uh::Mapping& m, const QString& name)
    {
        for (const uh::MappedSequence& s : m.sequences)
            if (s.original.name == name)
                return s;
        ADD_FAILURE() << "no sequence " << name.toStdString();
        static uh::MappedSequence none;
        return none;
    }
    static QString json(const QJsonArray& a)
    {
        return QString::fromUtf8(QJsonDocument(a).toJson(QJsonDocument::Compact));
    }
};

// The original's time procedure with an hour no clock has: that rule is refused with the time named,
// never read as midnight.
TEST_F(UhMappingTest, ATimeNoClockHasIsRefusedAndNamed)
{
    sequence(QStringLiteral("late"));
    rule(QStringLiteral("late"), QStringLiteral("at 25 o'clock"),
         QStringLiteral("CALL spBetweenTimeCheck('25:00:00','23:59:59')"));
    action(QStringLiteral("late"), QStringLiteral("say"), QStringLiteral("speak,0,Hello,,wait"));
    const uh::Mapping m = uh::mapDump(data, index, *fx.store);
    const QString why = mapped(m, QStringLiteral("late")).problems.join(QLatin1Char('\n'));
    EXPECT_TRUE(why.contains(QStringLiteral("“25:00:00” is not a time of day"))) << why.toStdString();
}

TEST_F(UhMappingTest, SensorRulesBecomeOurKinds)
{
    sequence(QStringLiteral("kettle"));
    rule(QStringLiteral("kettle"), QStringLiteral("Kettle on for 2 min"),
         QStringLiteral("SELECT * FROM Sensors WHERE sensorId = 51 AND value > 0 and lastUpdate+INTERVAL 120 "
                        "SECOND <= NOW()"));
    rule(QStringLiteral("kettle"), QStringLiteral("doorbell"),
         QStringLiteral("SELECT * FROM Sensors WHERE sensorId = 59 AND lastActiveValue > 0 and "
                        "lastUpdate+INTERVAL 30 SECOND >= NOW()"));
    // Pressure mats read 0 when someone sits in the 2013 house.
    data.sensors << uh::SensorRow{15, QStringLiteral("0"), 14, QStringLiteral("Sofa Seatplace 0"), 3};
    rule(QStringLiteral("kettle"), QStringLiteral("seat 0 occupied"),
         QStringLiteral("SELECT * FROM Sensors WHERE sensorId = 15 AND value = 0"));
    rule(QStringLiteral("kettle"), QStringLiteral("fridge 30 W"),
         QStringLiteral("SELECT * FROM Sensors WHERE sensorId = 50 AND value > 30 and lastUpdate+INTERVAL 10 "
                        "MINUTE <= NOW()"));
    rule(QStringLiteral("kettle"), QStringLiteral("always"), QStringLiteral("select 1"));
    rule(QStringLiteral("kettle"), QStringLiteral("after five"),
         QStringLiteral("CALL spBetweenTimeCheck('17:00:00','23:59:59')"));
    rule(QStringLiteral("kettle"), QStringLiteral("early"),
         QStringLiteral("CALL spBetweenTimeCheck('00:00:00','01:00:00')"));
    rule(QStringLiteral("kettle"), QStringLiteral("every 2 days"),
         QStringLiteral("SELECT 1 from DUAL Where (SELECT "
                        "DATEDIFF('2013-05-15',DATE(fnGetSchedulerDateTime())) % 2 = 0)"));
    action(QStringLiteral("kettle"), QStringLiteral("say"), QStringLiteral("speak,0,Tea, or coffee?,,wait"));
    const uh::Mapping m = uh::mapDump(data, index, *fx.store);
    const uh::MappedSequence& k = mapped(m, QStringLiteral("kettle"));
    EXPECT_EQ(k.result, uh::MappedSequence::Result::Full)
        << k.problems.join(QStringLiteral("; ")).toStdString();
    ASSERT_EQ(k.behaviours.size(), 1);
    const QString c = json(k.behaviours.first().conditions);
    EXPECT_TRUE(c.contains(QStringLiteral(
        R"({"condition":{"kind":"sensor","op":"=","sensor":51,"value":1},"for":"2m","kind":"held"})")))
        << c.toStdString();
    EXPECT_TRUE(c.contains(QStringLiteral(
        R"({"condition":{"kind":"sensor","op":"=","sensor":59,"value":1},"kind":"within","within":"30s"})")));
    EXPECT_TRUE(
        c.contains(QStringLiteral(R"({"kind":"sensor","op":"=","sensor":15,"value":1})"))); // occupied
    EXPECT_TRUE(c.contains(QStringLiteral(
        R"({"condition":{"kind":"sensor","op":"=","sensor":50,"value":1},"for":"10m","kind":"held"})")));
    EXPECT_TRUE(c.contains(QStringLiteral(R"({"after":"17:00","kind":"time"})")));
    EXPECT_TRUE(c.contains(QStringLiteral(R"({"from":"00:00","kind":"time","to":"01:00"})")));
    EXPECT_TRUE(c.contains(QStringLiteral(R"({"from":"2013-05-15","kind":"every_days","n":2})")));
    EXPECT_EQ(k.behaviours.first().conditions.size(), 7); // "select 1" needs none
    EXPECT_TRUE(k.notes.join(QLatin1Char('\n')).contains(QStringLiteral("always true")));
    EXPECT_TRUE(k.notes.join(QLatin1Char('\n')).contains(QStringLiteral("above 30 counts as On")));
    EXPECT_EQ(json(k.behaviours.first().actions),
              QStringLiteral(R"([{"do":"say","text":"Tea, or coffee?"}])"));
}

TEST_F(UhMappingTest, WhatCannotBeMappedLeavesItSwitchedOffWithTheRule)
{
    sequence(QStringLiteral("cup"));
    rule(QStringLiteral("cup"), QStringLiteral("ZUYD Cup is Full"),
         QStringLiteral("SELECT * FROM Sensors WHERE sensorId = 307 AND value = 1"));
    action(QStringLiteral("cup"), QStringLiteral("say hello"), QStringLiteral("speak,0,Hello"));
    action(QStringLiteral("cup"), QStringLiteral("look back"), QStringLiteral("head,3,back,,wait"));
    sequence(QStringLiteral("caller"));
    rule(QStringLiteral("caller"), QStringLiteral("kettle"),
         QStringLiteral("SELECT * FROM Sensors WHERE sensorId = 51 AND value > 0"));
    action(QStringLiteral("caller"), QStringLiteral("the odd one"), QStringLiteral("sequence,0,odd"));
    sequence(QStringLiteral("odd"), false);
    action(QStringLiteral("odd"), QStringLiteral("grasp"), QStringLiteral("arm,3,trayToTable,0.45,wait"));
    const uh::Mapping m = uh::mapDump(data, index, *fx.store);
    const uh::MappedSequence& cup = mapped(m, QStringLiteral("cup"));
    EXPECT_EQ(cup.result, uh::MappedSequence::Result::Off);
    const QString why = cup.problems.join(QLatin1Char('\n'));
    EXPECT_TRUE(why.contains(QStringLiteral("rule 0 (“ZUYD Cup is Full”): the sensor 307")))
        << why.toStdString();
    EXPECT_TRUE(
        why.contains(QStringLiteral("action 2 (“look back”): this robot's eyes always look to the front")))
        << why.toStdString();
    ASSERT_EQ(cup.behaviours.size(), 1);
    EXPECT_FALSE(cup.behaviours.first().enabled);
    EXPECT_TRUE(cup.behaviours.first().description.contains(QStringLiteral("Switched off on import")));
    // Nothing it can do: refused; and what runs it cannot be faithful.
    EXPECT_EQ(mapped(m, QStringLiteral("odd")).result, uh::MappedSequence::Result::Refused);
    EXPECT_TRUE(mapped(m, QStringLiteral("odd")).behaviours.isEmpty());
    const uh::MappedSequence& caller = mapped(m, QStringLiteral("caller"));
    EXPECT_EQ(caller.result, uh::MappedSequence::Result::Refused)
        << caller.problems.join(QStringLiteral("; ")).toStdString();
}

TEST_F(UhMappingTest, SemanticSensorsTwoWordsAndSplitValues)
{
    data.sensors << uh::SensorRow{503, QStringLiteral("Null"), 0, QStringLiteral("goto"), 6}
                 << uh::SensorRow{506, QStringLiteral("0"), 0, QStringLiteral("fridgeAlert"), 6};
    sequence(QStringLiteral("toSofa"));
    rule(QStringLiteral("toSofa"), QStringLiteral("goto is sofa"),
         QStringLiteral(R"(SELECT * FROM Sensors WHERE sensorId = 503 AND value = "sofa")"));
    rule(QStringLiteral("toSofa"), QStringLiteral("alert not given"),
         QStringLiteral(R"(SELECT * FROM Sensors WHERE sensorId = 506 AND value = "notGiven")"));
    action(QStringLiteral("toSofa"), QStringLiteral("null"), QStringLiteral("cond,0,503,null"));
    action(QStringLiteral("toSofa"), QStringLiteral("given"), QStringLiteral("cond,0,506,given"));
    sequence(QStringLiteral("toTable"));
    rule(QStringLiteral("toTable"), QStringLiteral("goto is table"),
         QStringLiteral(R"(SELECT * FROM Sensors WHERE sensorId = 503 AND value = "Table")"));
    action(QStringLiteral("toTable"), QStringLiteral("sofa"), QStringLiteral("cond,0,503,SOFA"));
    const uh::Mapping m = uh::mapDump(data, index, *fx.store);
    QHash<QString, SensorDef> made;
    for (const SensorDef& d : m.sensors)
        made.insert(d.name, d);
    ASSERT_TRUE(made.contains(QStringLiteral("goto: sofa")));
    ASSERT_TRUE(made.contains(QStringLiteral("goto: Table")));
    ASSERT_TRUE(made.contains(QStringLiteral("fridgeAlert")));
    EXPECT_EQ(made.value(QStringLiteral("fridgeAlert")).activeWord, QStringLiteral("given"));
    EXPECT_EQ(made.value(QStringLiteral("fridgeAlert")).inactiveWord, QStringLiteral("notGiven"));
    EXPECT_EQ(made.value(QStringLiteral("fridgeAlert")).id, 506); // the original's id, free here
    const int sofa = made.value(QStringLiteral("goto: sofa")).id,
              table = made.value(QStringLiteral("goto: Table")).id;
    // MySQL compared without regard to case: "SOFA" sets the sofa one.
    EXPECT_EQ(json(mapped(m, QStringLiteral("toTable")).behaviours.first().actions),
              QStringLiteral(R"([{"do":"set","sensor":%1,"value":1},{"do":"set","sensor":%2,"value":0}])")
                  .arg(sofa)
                  .arg(table));
    auto saved = uh::save(m, *fx.db, *fx.store, index);
    ASSERT_TRUE(saved.ok()) << saved.error().toStdString();
    EXPECT_EQ(fx.store->find(506)->valueWord(), QStringLiteral("notGiven"));
}

TEST_F(UhMappingTest, TheDumpOf2013)
{
    auto d = uh::loadDump(QStringLiteral(TEACHSHOW_TEST_DATA "/uh/robot-house-2013.sql"));
    ASSERT_TRUE(d.ok()) << d.error().toStdString();
    const uh::Mapping m = uh::mapDump(*d, index, *fx.store);
    ASSERT_EQ(m.sequences.size(), 84);
    const uh::Counts c = uh::count(m);
    EXPECT_EQ(c.schedulable, 44);
    // Every UH sequence the 2013 house scheduled, but the two without preconditions, runs here.
    int uhFull = 0, uhSchedulable = 0;
    for (const uh::MappedSequence& s : m.sequences)
        if (s.original.house == 1 && s.original.schedulable) {
            ++uhSchedulable;
            uhFull += s.result == uh::MappedSequence::Result::Full;
        }
    EXPECT_EQ(uhSchedulable, 19);
    EXPECT_EQ(uhFull, 17) << uh::plainText(m).toStdString();
    const uh::MappedSequence& door = mapped(m, QStringLiteral("answerdoorbell"));
    EXPECT_EQ(door.result, uh::MappedSequence::Result::Full)
        << door.problems.join(QStringLiteral("; ")).toStdString();
    const QString c2 = json(door.behaviours.first().conditions);
    EXPECT_TRUE(c2.contains(QStringLiteral(
        R"({"condition":{"kind":"sensor","op":"=","sensor":59,"value":1},"kind":"within","within":"10s"})")))
        << c2.toStdString();
    const uh::MappedSequence& gui = mapped(m, QStringLiteral("locationGUI"));
    EXPECT_EQ(gui.result, uh::MappedSequence::Result::Full)
        << gui.problems.join(QStringLiteral("; ")).toStdString();
    EXPECT_EQ(gui.behaviours.size(), 5); // the question, and one behaviour per answer
    const uh::MappedSequence& living = mapped(m, QStringLiteral("gotoLivingRoom::2::"));
    EXPECT_EQ(living.result, uh::MappedSequence::Result::Off);
    ASSERT_EQ(living.behaviours.size(), 2); // a skill checkFridge runs, and the scheduled one, off
    EXPECT_TRUE(living.behaviours.at(0).skill);
    EXPECT_FALSE(living.behaviours.at(1).enabled);
    // The ZUYD apartment's tablet buttons and faces (decision 137): the doorbell offers its two choices.
    const uh::MappedSequence& zuydDoor = mapped(m, QStringLiteral("s2_doorbell"));
    EXPECT_EQ(zuydDoor.result, uh::MappedSequence::Result::Full)
        << zuydDoor.problems.join(QStringLiteral("; ")).toStdString();
    const QString offers = json(zuydDoor.behaviours.last().actions);
    EXPECT_TRUE(offers.contains(QStringLiteral(R"("do":"offer")"))) << offers.toStdString();
    EXPECT_TRUE(offers.contains(QStringLiteral(R"("text":"Answer the Door")"))) << offers.toStdString();
    for (const char* name : {"s2_doorbell-answer", "s2-SadToBasic-Timeout", "gotoFrontDoorLeftCondition",
                             "s2_drinkWarning", "resetShouldDrinkReminder"})
        EXPECT_EQ(mapped(m, QLatin1String(name)).result, uh::MappedSequence::Result::Full)
            << name << ": "
            << mapped(m, QLatin1String(name)).problems.join(QStringLiteral("; ")).toStdString();
    // Still not faithful: the arm, and a cup sensor this house lacks.
    EXPECT_EQ(mapped(m, QStringLiteral("s2_depositCup")).result, uh::MappedSequence::Result::Off);
    EXPECT_EQ(mapped(m, QStringLiteral("s2-UserHasDrunk")).result, uh::MappedSequence::Result::Off);
    // The issue's aim: at least 80 % of the schedulable sequences imported fully and switched on.
    EXPECT_GE(c.schedulableFull * 100, 80 * c.schedulable) << c.schedulableFull << " of " << c.schedulable;
    // The import and its report.
    auto saved = uh::save(m, *fx.db, *fx.store, index);
    ASSERT_TRUE(saved.ok()) << saved.error().toStdString();
    const QString md = uh::markdown(m, *saved, QStringLiteral("robot-house.sql"));
    EXPECT_TRUE(md.contains(QStringLiteral("| answerdoorbell | UH | 30 | yes | yes | imported |")))
        << md.toStdString();
    EXPECT_TRUE(md.contains(QStringLiteral("the Doorbell was Ringing within the last 10 seconds")));
}

TEST_F(UhMappingTest, ASecondImportChangesNothing)
{
    auto d = uh::loadDump(QStringLiteral(TEACHSHOW_TEST_DATA "/uh/robot-house-2013.sql"));
    ASSERT_TRUE(d.ok()) << d.error().toStdString();
    ASSERT_TRUE(uh::save(uh::mapDump(*d, index, *fx.store), *fx.db, *fx.store, index).ok());
    const qsizetype sensors = fx.store->all().size();
    auto before = BehaviourStore(*fx.db, index).loadAll();
    ASSERT_TRUE(before.ok());
    auto again = uh::save(uh::mapDump(*d, index, *fx.store), *fx.db, *fx.store, index);
    ASSERT_FALSE(again.ok());
    EXPECT_TRUE(again.error().contains(QStringLiteral("already a behaviour called")))
        << again.error().toStdString();
    EXPECT_EQ(fx.store->all().size(), sensors);
    auto after = BehaviourStore(*fx.db, index).loadAll();
    ASSERT_TRUE(after.ok());
    EXPECT_EQ(after->size(), before->size());
}

} // namespace
} // namespace ts::test
