// Core's own sentences in the names a carer understands (issue 12 item 7): a behaviour's reading, its
// steps in the history and the robot's plans use the house file's labels in the program's language,
// while behaviour files, the JSON form and the built-in skills keep the house file's names.
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/houseindex.h"
#include "core/behaviour/planbridge.h"
#include "core/house/houseinstaller.h"
#include "core/planning/planner.h"
#include "core/runtime/houseruntime.h"
#include "core/scenario/scriptedworld.h"
#include "support/testdb.h"
#include "support/testindex.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QLocale>
#include <gtest/gtest.h>

namespace ts {
namespace {

constexpr int kChargingStation = 5, kInTheKitchen = 40, kSofaSeat0 = 50, kLivingRoom = 2;
constexpr int kSofaSeatSensor = 15, kHotTap = 1;

struct LocaleGuard
{
    ~LocaleGuard() { QLocale::setDefault(QLocale(QLocale::English)); }
};

struct ShownNamesTest : testing::Test
{
    ShownNamesTest() { QLocale::setDefault(QLocale(QLocale::English)); }
    ConditionPtr condition(const char* json)
    {
        auto c = ConditionFactory::instance().create(QJsonDocument::fromJson(json).object(), index,
                                                     QStringLiteral("c"));
        EXPECT_TRUE(c.ok()) << json << ": " << (c.ok() ? std::string() : c.error().toStdString());
        return c.ok() ? *c : nullptr;
    }
    ActionPtr action(const char* json)
    {
        auto a = ActionFactory::instance().create(QJsonDocument::fromJson(json).object(), index,
                                                  QStringLiteral("a"));
        EXPECT_TRUE(a.ok()) << json << ": " << (a.ok() ? std::string() : a.error().toStdString());
        return a.ok() ? *a : nullptr;
    }
    static QByteArray compact(const QJsonObject& o)
    {
        return QJsonDocument(o).toJson(QJsonDocument::Compact);
    }

    LocaleGuard guard;
    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    std::unique_ptr<HouseIndex> owned = test::openIndex(*fx.db, *fx.store);
    HouseIndex& index = *owned;
};

TEST_F(ShownNamesTest, TheIndexGivesTheLabelAndKeepsTheName)
{
    EXPECT_EQ(index.locationName(kChargingStation), QStringLiteral("ChargingStation Area"));
    EXPECT_EQ(index.shownLocationName(kChargingStation), QStringLiteral("Charging station"));
    EXPECT_EQ(index.sensorName(kSofaSeatSensor), QStringLiteral("Sofa Seatplace 0"));
    EXPECT_EQ(index.shownSensorName(kSofaSeatSensor), QStringLiteral("Sofa, seat 1"));
    // A room that is also a place, and the sensors the house file does not list (no label: the name).
    EXPECT_EQ(index.shownLocationName(kLivingRoom), QStringLiteral("Living room"));
    EXPECT_EQ(index.shownSensorName(sensorid::kPersonPlace), index.sensorName(sensorid::kPersonPlace));
    EXPECT_EQ(index.shownLocationName(999), QStringLiteral("place 999"));
    // Where the person is reads as the place's label.
    EXPECT_EQ(index.valueWord(sensorid::kPersonPlace, kSofaSeat0), QStringLiteral("Sofa, seat 1"));
}

TEST_F(ShownNamesTest, ABehavioursReadingUsesTheLabels)
{
    EXPECT_EQ(condition(R"({"kind":"person_at","place":"ChargingStation Area"})")->text(index),
              QStringLiteral("the person is at the Charging station"));
    EXPECT_EQ(condition(R"({"kind":"sensor","sensor":"Sofa Seatplace 0","value":"Occupied"})")->text(index),
              QStringLiteral("the Sofa, seat 1 is Occupied"));
    EXPECT_EQ(condition(R"({"kind":"person_in","room":"Living Room"})")->text(index),
              QStringLiteral("the person is in the Living room"));
    // The middle of a room reads as being in it, in the room's label.
    EXPECT_EQ(condition(R"({"kind":"person_at","place":"In the Kitchen"})")->text(index),
              QStringLiteral("the person is in the Kitchen"));
    EXPECT_EQ(action(R"({"do":"move_to","place":"ChargingStation Area"})")->text(index),
              QStringLiteral("go to the Charging station"));
    EXPECT_EQ(action(R"({"do":"move_to","place":"In the Hall"})")->text(index),
              QStringLiteral("go into the Hall"));
    EXPECT_EQ(makeSet(kHotTap, 1)->text(index), QStringLiteral("set the Kitchen sink, hot tap to Running"));

    BehaviourService service(*fx.db, *fx.store, index);
    TemplateSpec spec;
    spec.kind = TemplateSpec::Kind::State;
    spec.name = QStringLiteral("Charge when on the sofa");
    spec.conditions << condition(R"({"kind":"person_at","place":"Sofa Seat 0"})");
    spec.actions << makeMoveTo(kChargingStation);
    const QString reading = service.render(spec).join(QLatin1Char(' '));
    EXPECT_TRUE(reading.contains(QStringLiteral("Sofa, seat 1"))) << reading.toStdString();
    EXPECT_TRUE(reading.contains(QStringLiteral("go to the Charging station"))) << reading.toStdString();
    EXPECT_FALSE(reading.contains(QStringLiteral("Sofa Seat 0"))) << reading.toStdString();
    EXPECT_FALSE(reading.contains(QStringLiteral("ChargingStation"))) << reading.toStdString();
}

TEST_F(ShownNamesTest, TheLanguageChosenLaterIsTheOneRead)
{
    const ConditionPtr c = condition(R"({"kind":"person_at","place":"ChargingStation Area"})");
    const ActionPtr go = makeMoveTo(kChargingStation);
    QLocale::setDefault(QLocale(QLocale::French, QLocale::France));
    EXPECT_TRUE(c->text(index).contains(QStringLiteral("Station de recharge")))
        << c->text(index).toStdString();
    EXPECT_TRUE(go->text(index).contains(QStringLiteral("Station de recharge")))
        << go->text(index).toStdString();
    EXPECT_EQ(index.shownSensorName(kSofaSeatSensor), QStringLiteral("Canapé, place 1"));
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    EXPECT_EQ(index.shownLocationName(kChargingStation), QStringLiteral("Ladestation"));
    // The names stay what they were, in every language.
    EXPECT_EQ(index.locationName(kChargingStation), QStringLiteral("ChargingStation Area"));
}

TEST_F(ShownNamesTest, FilesKeepTheNamesAndReadBackTheSame)
{
    QLocale::setDefault(QLocale(QLocale::French, QLocale::France));
    const ConditionPtr c = condition(R"({"kind":"sensor","sensor":"Sofa Seatplace 0","value":"Occupied"})");
    const QJsonObject cj = c->toJson(&index);
    EXPECT_EQ(cj.value(QStringLiteral("sensor")).toString(), QStringLiteral("Sofa Seatplace 0"));
    const ActionPtr go = makeMoveTo(kChargingStation);
    const QJsonObject aj = go->toJson(&index);
    EXPECT_EQ(aj.value(QStringLiteral("place")).toString(), QStringLiteral("ChargingStation Area"));
    // Read back, they are the same condition and step, written the same way again.
    auto c2 = ConditionFactory::instance().create(cj, index, QStringLiteral("c"));
    ASSERT_TRUE(c2.ok()) << c2.error().toStdString();
    EXPECT_EQ(compact((*c2)->toJson(&index)), compact(cj));
    auto a2 = ActionFactory::instance().create(aj, index, QStringLiteral("a"));
    ASSERT_TRUE(a2.ok()) << a2.error().toStdString();
    EXPECT_EQ(compact((*a2)->toJson(&index)), compact(aj));

    // A whole behaviours file, exported in French, names the places and sensors as the house file does.
    BehaviourService service(*fx.db, *fx.store, index);
    ASSERT_TRUE(service.ensureBuiltInSkills().ok());
    TemplateSpec spec;
    spec.kind = TemplateSpec::Kind::State;
    spec.name = QStringLiteral("Charge");
    spec.conditions << c;
    spec.actions << go;
    ASSERT_TRUE(service.create(spec).ok());
    auto file = service.exportJson();
    ASSERT_TRUE(file.ok());
    const auto taught = [](const QByteArray& f) {
        return QJsonDocument(
                   QJsonDocument::fromJson(f).object().value(QStringLiteral("user_behaviours")).toArray())
            .toJson(QJsonDocument::Compact);
    };
    const QByteArray written = taught(*file);
    EXPECT_TRUE(written.contains("ChargingStation Area")) << written.constData();
    EXPECT_TRUE(written.contains("Sofa Seatplace 0")) << written.constData();
    EXPECT_FALSE(written.contains("Station de recharge")) << written.constData();
    EXPECT_FALSE(written.contains("Canap")) << written.constData();

    // Imported into another home in another language and exported again: the same behaviour, word for word.
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    test::HouseFixture other{test::at("2026-12-14 08:00")};
    std::unique_ptr<HouseIndex> otherOwned = test::openIndex(*other.db, *other.store);
    HouseIndex& otherIndex = *otherOwned;
    BehaviourService otherService(*other.db, *other.store, otherIndex);
    ASSERT_TRUE(otherService.ensureBuiltInSkills().ok());
    auto imported = otherService.importJson(*file, QStringLiteral("charge.json"));
    ASSERT_TRUE(imported.ok()) << imported.error().toStdString();
    auto again = otherService.exportJson();
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(taught(*again), written);
}

TEST_F(ShownNamesTest, TheBuiltInSkillsKeepTheirNames)
{
    // Skills are found by name: a label or a language must not make a second "go to" skill.
    BehaviourService service(*fx.db, *fx.store, index);
    ASSERT_TRUE(service.ensureBuiltInSkills().ok());
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    ASSERT_TRUE(service.ensureBuiltInSkills().ok());
    auto skills = service.skills();
    ASSERT_TRUE(skills.ok());
    QStringList names;
    for (const Behaviour& s : *skills)
        names << s.name;
    EXPECT_TRUE(names.contains(QStringLiteral("go to the ChargingStation Area")))
        << names.join('|').toStdString();
    EXPECT_EQ(names.filter(QStringLiteral("Charg")).size(), 1) << names.join('|').toStdString();
    EXPECT_EQ(names.filter(QStringLiteral("Ladestation")).size(), 0);
}

TEST_F(ShownNamesTest, AHouseWithoutLabelsShowsItsNames)
{
    HouseModel plain = test::robotHouse();
    for (HouseRoom& r : plain.rooms)
        r.labels.clear();
    for (HousePlace& p : plain.places)
        p.labels.clear();
    for (HouseSensor& s : plain.sensors)
        s.labels.clear();
    ASSERT_TRUE(houseinstaller::install(*fx.db, *fx.store, plain).ok());
    ASSERT_TRUE(index.refresh().ok());
    EXPECT_EQ(index.shownLocationName(kChargingStation), QStringLiteral("ChargingStation Area"));
    EXPECT_EQ(makeMoveTo(kChargingStation)->text(index), QStringLiteral("go to the ChargingStation Area"));
    EXPECT_EQ(index.shownSensorName(kSofaSeatSensor), QStringLiteral("Sofa Seatplace 0"));
}

TEST_F(ShownNamesTest, TheRobotsPlansSpeakInLabels)
{
    const planning::PlanWorld world = planbridge::world(index);
    EXPECT_EQ(world.nameOf(kChargingStation), QStringLiteral("Charging station"));
    EXPECT_EQ(world.placeByName(QStringLiteral("ChargingStation Area")), kChargingStation)
        << "planning files still name places as the house file does";
    planning::PlanStep step;
    step.op = planning::Op::MoveTo;
    step.arg = kChargingStation;
    EXPECT_EQ(planning::stepText(step, world), QStringLiteral("go to the Charging station"));
    step.arg = kInTheKitchen;
    EXPECT_EQ(planning::stepText(step, world), QStringLiteral("go into the Kitchen"));
}

TEST_F(ShownNamesTest, TheHistorySaysWhatTheRobotDidInLabels)
{
    ScriptedWorld world{*fx.store, fx.house, fx.clock};
    HouseRuntime runtime{*fx.db, *fx.store, fx.clock, world};
    ASSERT_TRUE(runtime.open().ok());
    QList<HistoryEntry> log;
    QObject::connect(&runtime.scheduler(), &Scheduler::recorded, [&log](const HistoryEntry& e) { log << e; });
    auto n = runtime.behaviours().importJson(
        R"({"format":"teachshow-behaviours","version":1,"behaviours":[{"name":"Charge","priority":30,
            "conditions":[{"kind":"sensor","sensor":"Sofa Seatplace 0","value":"Occupied"}],
            "actions":[{"do":"move_to","place":"ChargingStation Area"}]}]})",
        QStringLiteral("b.json"));
    ASSERT_TRUE(n.ok()) << n.error().toStdString();
    ScriptEvent sit;
    sit.action = ScriptEvent::Action::Set;
    sit.at = fx.clock.now() + kSecond;
    sit.sensorId = kSofaSeatSensor;
    sit.value = 1;
    sit.source = QStringLiteral("test");
    runtime.setEvents({sit});
    runtime.runUntil(fx.clock.now() + 2 * kMinute);
    QString all;
    for (const HistoryEntry& e : log)
        all += e.detail + QStringLiteral(" | ") + e.reason + QLatin1Char('\n');
    EXPECT_TRUE(all.contains(QStringLiteral("go to the Charging station"))) << all.toStdString();
    EXPECT_TRUE(all.contains(QStringLiteral("Sofa, seat 1"))) << all.toStdString();
    EXPECT_FALSE(all.contains(QStringLiteral("ChargingStation"))) << all.toStdString();
    EXPECT_FALSE(all.contains(QStringLiteral("Seatplace"))) << all.toStdString();
}

} // namespace
} // namespace ts
