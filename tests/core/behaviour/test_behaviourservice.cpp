// The API Teach Me uses: validation in plain words, rendering as sentences, a template's group created,
// changed, disabled and deleted as one (in one transaction), skills with cycle refusal, export/import.
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/houseindex.h"
#include "support/testdb.h"
#include "support/testindex.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QSignalSpy>
#include <gtest/gtest.h>

namespace ts {
namespace {

struct BehaviourServiceTest : testing::Test
{
    BehaviourServiceTest()
        : indexOpened(ts::test::openIndex(*fx.db, *fx.store)), index(*indexOpened),
          service(*fx.db, *fx.store, index)
    {
        EXPECT_TRUE(service.ensureBuiltInSkills().ok());
    }
    TemplateSpec medicine()
    {
        TemplateSpec s;
        s.kind = TemplateSpec::Kind::Diary;
        s.name = QStringLiteral("Medicine");
        s.time = 17 * kHour;
        s.text = QStringLiteral("It's time for your medicine");
        s.repeatAfter = kMinute;
        s.actions << makeSkill(QStringLiteral("come to me"));
        return s;
    }
    int rows(const char* table)
    {
        auto q = fx.db->run(QStringLiteral("SELECT COUNT(*) FROM %1").arg(QLatin1String(table)));
        return q && q->next() ? q->value(0).toInt() : -1;
    }
    int taughtSensors() const
    {
        int n = 0;
        for (int id : fx.store->ids())
            n += id >= sensorid::kFirstTaught && id < sensorid::kFirstActivity ? 1 : 0;
        return n;
    }

    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    std::unique_ptr<HouseIndex> indexOpened;
    HouseIndex& index;
    BehaviourService service;
};

TEST_F(BehaviourServiceTest, ProblemsAreSaidInPlainWords)
{
    TemplateSpec empty;
    empty.kind = TemplateSpec::Kind::Diary;
    EXPECT_EQ(service.problems(empty),
              QStringList({QStringLiteral("the behaviour needs a name"),
                           QStringLiteral("there is no time for the reminder"),
                           QStringLiteral("there are no words for the robot to say")}));
    TemplateSpec when;
    when.kind = TemplateSpec::Kind::Whenever;
    when.name = QStringLiteral("x");
    when.actions << makeSkill(QStringLiteral("dance"));
    EXPECT_EQ(service.problems(when), QStringList({QStringLiteral("there is no skill called “dance”"),
                                                   QStringLiteral("there is no event to react to")}));
    TemplateSpec noStep;
    noStep.kind = TemplateSpec::Kind::State;
    noStep.name = QStringLiteral("y");
    EXPECT_TRUE(service.problems(noStep).contains(QStringLiteral("there is no step for the robot to do")));
    TemplateSpec midnight = medicine();
    midnight.time = 0;
    EXPECT_TRUE(service.problems(midnight).join(' ').contains(QStringLiteral("midnight")));
    EXPECT_TRUE(service.problems(medicine()).isEmpty());
    auto refused = service.create(empty);
    EXPECT_FALSE(refused.ok());
    EXPECT_EQ(rows("user_behaviours"), 0);
}

TEST_F(BehaviourServiceTest, RendersASpecAsSentences)
{
    EXPECT_EQ(
        service.render(medicine()),
        QStringList({QStringLiteral("Every day at 17:00: come to me and say “It's time for your medicine”."),
                     QStringLiteral("If I have not answered, say it again after 1 minute.")}));
    TemplateSpec lunch = medicine();
    lunch.weekdays = {1, 3, 5};
    lunch.repeatAfter = 0;
    lunch.actions = {makeMoveTo(41)};
    lunch.time = 12 * kHour + 15 * kMinute;
    EXPECT_EQ(
        service.render(lunch),
        QStringList(
            {QStringLiteral("On Mondays, Wednesdays and Fridays at 12:15: go to the In the Hall and say "
                            "“It's time for your medicine”.")
                 .replace(QStringLiteral("go to the In the Hall"), QStringLiteral("go into the Hall"))}));
}

TEST_F(BehaviourServiceTest, DiaryGeneratesThePapersGroup)
{
    QSignalSpy changed(&service, &BehaviourService::changed);
    auto id = service.create(medicine());
    ASSERT_TRUE(id.ok()) << id.error().toStdString();
    EXPECT_EQ(changed.count(), 1);
    auto group = service.generatedBehaviours(*id);
    ASSERT_TRUE(group.ok());
    ASSERT_EQ(group->size(), 5);
    EXPECT_EQ(group->at(0).name, QStringLiteral("Medicine-reset"));
    EXPECT_EQ(group->at(0).priority, priority::kReset);
    EXPECT_EQ(group->at(1).name, QStringLiteral("Medicine"));
    EXPECT_EQ(group->at(1).priority, priority::kTaught);
    EXPECT_EQ(group->at(2).name, QStringLiteral("Medicine-again"));
    // The person can answer the reminder; an answer stops the repeat (issue 12, item 3).
    EXPECT_EQ(group->at(3).name, QStringLiteral("Medicine-answered"));
    EXPECT_EQ(group->at(3).priority, priority::kTaught) << "an answer must not break off the reminder";
    EXPECT_EQ(group->at(4).name, QStringLiteral("Medicine-not-now"));
    ASSERT_FALSE(group->at(1).actions.isEmpty());
    EXPECT_TRUE(std::any_of(group->at(1).actions.begin(), group->at(1).actions.end(),
                            [](const ActionPtr& a) { return a->kind() == QLatin1String("ask"); }));
    EXPECT_EQ(group->at(1).conditionsText(index),
              QStringLiteral("it is after 17:00 and “Medicine: Cond-Reminder” is True"));
    EXPECT_EQ(group->at(0).conditionsText(index),
              QStringLiteral("it is between 00:00 and 17:00 and “Medicine: Cond-Reminder” is False"));
    auto user = service.userBehaviour(*id);
    ASSERT_TRUE(user.ok());
    ASSERT_EQ(user->sensorIds.size(), 4);
    EXPECT_EQ(index.sensorName(user->sensorIds.at(0)), QStringLiteral("Medicine: Cond-Reminder"));
    EXPECT_EQ(fx.store->value(user->sensorIds.at(0)), 1.0) << "made before 17:00: armed for today";
    EXPECT_EQ(user->spec.toJson(), medicine().toJson());
}

TEST_F(BehaviourServiceTest, GroupIsChangedDisabledAndDeletedAsOne)
{
    auto id = service.create(medicine());
    ASSERT_TRUE(id.ok());
    TemplateSpec changedSpec = medicine();
    changedSpec.repeatAfter = 0;
    changedSpec.name = QStringLiteral("Pills");
    ASSERT_TRUE(service.update(*id, changedSpec).ok());
    auto group = service.generatedBehaviours(*id);
    ASSERT_EQ(group->size(), 2);
    EXPECT_EQ(group->at(1).name, QStringLiteral("Pills"));
    EXPECT_EQ(taughtSensors(), 2) << "the old group's sensors are gone";

    ASSERT_TRUE(service.setEnabled(*id, false).ok());
    const auto disabled = service.generatedBehaviours(*id);
    for (const Behaviour& b : *disabled)
        EXPECT_FALSE(b.enabled) << b.name.toStdString();
    EXPECT_FALSE(service.userBehaviour(*id)->enabled);

    ASSERT_TRUE(service.remove(*id).ok());
    EXPECT_EQ(service.generatedBehaviours(*id)->size(), 0);
    EXPECT_EQ(rows("user_behaviours"), 0);
    EXPECT_EQ(taughtSensors(), 0);
    EXPECT_EQ(rows("preconditions") > 0, true) << "the built-in skills keep theirs";
}

TEST_F(BehaviourServiceTest, AFailedCreateLeavesNothingBehind)
{
    Behaviour clash;
    clash.name = QStringLiteral("Medicine-again");
    clash.actions << makeWait(kSecond);
    ASSERT_TRUE(service.addBehaviour(clash).ok());
    const int behaviours = rows("behaviours");
    const int sensors = int(fx.store->ids().size());
    auto id = service.create(medicine());
    ASSERT_FALSE(id.ok());
    EXPECT_TRUE(id.error().contains(QStringLiteral("already a behaviour called “Medicine-again”")))
        << id.error().toStdString();
    EXPECT_EQ(rows("user_behaviours"), 0);
    EXPECT_EQ(rows("behaviours"), behaviours);
    EXPECT_EQ(int(fx.store->ids().size()), sensors);
    auto again = service.create(medicine());
    EXPECT_FALSE(again.ok());
    auto other = medicine();
    other.name = QStringLiteral("Medicine 2");
    ASSERT_TRUE(service.create(other).ok());
    other.name = QStringLiteral("medicine 2");
    auto dup = service.create(other);
    ASSERT_FALSE(dup.ok());
    EXPECT_EQ(dup.error(), QStringLiteral("there is already a behaviour called “medicine 2”"));
}

TEST_F(BehaviourServiceTest, BuiltInSkillsAndCyclesAreRefusedWithTheChain)
{
    auto skills = service.skills();
    ASSERT_TRUE(skills.ok());
    QStringList names;
    for (const Behaviour& s : *skills)
        names << s.name;
    EXPECT_TRUE(names.contains(QStringLiteral("come to me")));
    EXPECT_TRUE(names.contains(QStringLiteral("go to the Hall Entrance")));
    EXPECT_TRUE(names.contains(QStringLiteral("go into the Kitchen")));
    EXPECT_FALSE(names.contains(QStringLiteral("go to the Sofa Seat 0"))) << "the robot cannot go there";

    ASSERT_TRUE(service.saveSkill(QStringLiteral("greet"), {makeSay(QStringLiteral("Hello"))}).ok());
    ASSERT_TRUE(service
                    .saveSkill(QStringLiteral("welcome"),
                               {makeSkill(QStringLiteral("come to me")), makeSkill(QStringLiteral("greet"))})
                    .ok());
    auto cycle = service.saveSkill(QStringLiteral("greet"), {makeSkill(QStringLiteral("welcome"))});
    ASSERT_FALSE(cycle.ok());
    EXPECT_EQ(
        cycle.error(),
        QStringLiteral("the skill would run itself for ever: “greet” runs “welcome”, which runs “greet”"));
    auto self = service.saveSkill(QStringLiteral("loop"), {makeSkill(QStringLiteral("loop"))});
    ASSERT_FALSE(self.ok());
    EXPECT_EQ(self.error(), QStringLiteral("the skill would run itself for ever: “loop” runs “loop”"));
    EXPECT_FALSE(service.removeSkill(QStringLiteral("greet")).ok()) << "“welcome” uses it";
}

TEST_F(BehaviourServiceTest, ExportedBehavioursImportIntoAnotherHome)
{
    ASSERT_TRUE(service.create(medicine()).ok());
    TemplateSpec tv;
    tv.kind = TemplateSpec::Kind::State;
    tv.name = QStringLiteral("Sofa with “TV” — ça");
    tv.conditions << *ConditionFactory::instance().create(
        QJsonDocument::fromJson(R"({"kind":"sensor","sensor":"TV","value":"On"})").object(), index,
        QStringLiteral("c"));
    tv.actions << makeMoveTo(14);
    ASSERT_TRUE(service.create(tv).ok());
    ASSERT_TRUE(service.saveSkill(QStringLiteral("greet"), {makeSay(QStringLiteral("Hello"))}).ok());
    auto json = service.exportJson();
    ASSERT_TRUE(json.ok());
    EXPECT_TRUE(json->contains("\"sensor\": \"TV\"")) << "written by name";
    EXPECT_TRUE(json->contains("\"sql\"")) << "the generated behaviours show their SQL";

    test::HouseFixture other;
    auto otherIndexOpened = ts::test::openIndex(*other.db, *other.store);
    HouseIndex& otherIndex = *otherIndexOpened;
    BehaviourService otherService(*other.db, *other.store, otherIndex);
    ASSERT_TRUE(otherService.ensureBuiltInSkills().ok());
    auto n = otherService.importJson(*json, QStringLiteral("export.json"));
    ASSERT_TRUE(n.ok()) << n.error().toStdString();
    EXPECT_EQ(*n, 3);
    auto users = otherService.userBehaviours();
    ASSERT_EQ(users->size(), 2);
    EXPECT_EQ(users->at(0).spec.toJson(&otherIndex), medicine().toJson(&index));
    EXPECT_EQ(users->at(1).name, tv.name);
}

TEST_F(BehaviourServiceTest, BadImportNamesFileFieldAndReasonAndChangesNothing)
{
    const QByteArray bad = R"({"format":"teachshow-behaviours","version":1,"user_behaviours":[
        {"template":"diary","name":"ok","time":"10:00","text":"fine"},
        {"template":"whenever","name":"bad","trigger":{"kind":"sensor","sensor":"Microwav","value":1},
         "actions":[{"do":"say","text":"x"}]}]})";
    auto n = service.importJson(bad, QStringLiteral("mine.json"));
    ASSERT_FALSE(n.ok());
    EXPECT_EQ(
        n.error(),
        QStringLiteral("mine.json: user_behaviours[1].trigger.sensor: there is no sensor called “Microwav”"));
    EXPECT_EQ(rows("user_behaviours"), 0);
    EXPECT_EQ(taughtSensors(), 0);
    auto notJson = service.importJson("{", QStringLiteral("x.json"));
    EXPECT_TRUE(notJson.error().startsWith(QStringLiteral("x.json: not valid JSON")));
    auto wrongFormat =
        service.importJson(R"({"format":"teachshow-script","version":1})", QStringLiteral("s.json"));
    EXPECT_TRUE(wrongFormat.error().startsWith(QStringLiteral("s.json: format:")));
    auto noWords = service.importJson(R"({"format":"teachshow-behaviours","version":1,"user_behaviours":[
        {"template":"diary","name":"n","time":"10:00","text":" "}]})",
                                      QStringLiteral("w.json"));
    EXPECT_EQ(noWords.error(),
              QStringLiteral("w.json: user_behaviours[0]: there are no words for the robot to say"));
}

TEST_F(BehaviourServiceTest, TechnicalUsersSetPriorityAndInterruptible)
{
    auto id = service.create(medicine());
    const int b = service.generatedBehaviours(*id)->at(1).id;
    ASSERT_TRUE(service.setPriority(b, 55).ok());
    ASSERT_TRUE(service.setInterruptible(b, false).ok());
    EXPECT_EQ(service.generatedBehaviours(*id)->at(1).priority, 55);
    EXPECT_FALSE(service.generatedBehaviours(*id)->at(1).interruptible);
    EXPECT_FALSE(service.setPriority(b, -3).ok());
    EXPECT_FALSE(service.setPriority(99999, 3).ok());
}

TEST_F(BehaviourServiceTest, AcknowledgingStopsTheRepeat)
{
    auto id = service.create(medicine());
    auto user = service.userBehaviour(*id);
    ASSERT_TRUE(fx.store->set(user->sensorIds.at(1), 1).ok());
    ASSERT_TRUE(service.acknowledge(*id).ok());
    EXPECT_EQ(fx.store->value(user->sensorIds.at(1)), 0.0);
}

} // namespace
} // namespace ts
