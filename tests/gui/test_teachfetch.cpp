// Fetch and carry taught through Teach Me (issue 15 items 4 and 5), as a person would (TeachDriver),
// then run in the session's simulated house: the paper's opening example (whenever the microwave is on
// the robot waits in the kitchen; when it goes off it carries the meal to the dining table), the review
// reading a plan's first steps or why there is none now, "Change it" on a fetching step, and "bring me"
// taught in the wizard with and without driving and with the cup moved on the way. The same runs from
// behaviour files are in tests/core/runtime/test_fetchcarry.cpp; these check what the wizard saves.

#include "core/behaviour/actionfactory.h"
#include "core/house/houseobjects.h"
#include "gui/i18n/language.h"
#include "gui/teach/reviewpage.h"
#include "guifixture.h"
#include "teachdriver.h"

#include <QComboBox>
#include <QHash>
#include <QListView>
#include <cmath>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;
using Kind = gui::SkillListModel::Kind;

namespace {

constexpr int kCup = 120, kPills = 123, kMeal = 126;

struct TeachFetchTest : testing::Test
{
    GuiFixture f{at("2026-12-14 12:00")};
    TeachDriver d{f.window()};
    QList<HistoryEntry> log;
    QHash<QString, QPointF> robotAt; ///< where the robot was when each step was recorded

    void SetUp() override
    {
        QObject::connect(&f.session().runtime().scheduler(), &Scheduler::recorded,
                         [this](const HistoryEntry& e) {
                             log << e;
                             robotAt.insert(e.detail, f.world().simRobot().position());
                         });
    }
    int place(const char* name) { return placeId(f.house.house, QString::fromLatin1(name)); }
    int sensor(const char* name) { return sensorId(f.house.house, QString::fromLatin1(name)); }
    double value(int id) const { return f.house.store->value(id).value_or(-99); }
    const HistoryEntry* find(const QString& detail) const
    {
        for (const HistoryEntry& e : log)
            if (e.detail.contains(detail))
                return &e;
        return nullptr;
    }
    const HistoryEntry* step(const QString& detail) const
    {
        for (const HistoryEntry& e : log)
            if (e.detail == detail)
                return &e;
        return nullptr;
    }
    int count(const QString& detail) const
    {
        int n = 0;
        for (const HistoryEntry& e : log)
            n += e.detail.contains(detail) ? 1 : 0;
        return n;
    }
    QString dump() const
    {
        QString s;
        for (const HistoryEntry& e : log)
            s += QStringLiteral("%1 %2 | %3\n").arg(historyEventName(e.event), e.detail, e.reason);
        return s;
    }
    /// How far the robot was from a place when the step was recorded.
    double distance(const QString& detail, int placeId) const
    {
        const HousePlace* p = f.house.house.place(placeId);
        const QPointF r = robotAt.value(detail, QPointF(1e6, 1e6));
        return p ? std::hypot(r.x() - p->x, r.y() - p->y) : 1e6;
    }
    QString review() const { return static_cast<gui::ReviewPage*>(d.wizard().currentPage())->summary(); }
    /// "Bring me the <object>" the moment the microwave door opens, taught and saved.
    void teachBring(const QString& object)
    {
        d.openNew();
        d.bring(object);
        ASSERT_TRUE(d.next()) << d.problem().toStdString();
        d.houseThing(QStringLiteral("Kitchen"), QStringLiteral("Microwave door"), QStringLiteral("Open"),
                     "timingHappens");
        d.learnCondition();
        ASSERT_TRUE(d.next()) << d.problem().toStdString();
        ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    }
    void robotTo(int placeId)
    {
        Robot& robot = f.session().runtime().source().robot();
        const quint64 id = robot.start(RobotCommand::moveTo(placeId));
        ASSERT_TRUE(f.session().runUntil([&] { return robot.status(id).finished(); }, 3 * kMinute));
        ASSERT_EQ(robot.status(id).state, CommandStatus::State::Succeeded);
    }
    void putDown(int object, int placeId)
    {
        ScriptEvent e;
        e.action = ScriptEvent::Action::PutDown;
        e.at = f.now();
        e.sensorId = object;
        e.placeId = placeId;
        Status s = f.world().apply(e);
        ASSERT_TRUE(s.ok()) << s.error().toStdString();
    }
};

} // namespace

TEST_F(TeachFetchTest, ThePapersOpeningExampleTaughtInTheWizardAndRun)
{
    // The resident is in the kitchen, about to cook.
    f.apply(ScriptEvent::Action::Walk, place("In the Kitchen"));
    f.session().runFor(20 * kSecond);
    // Whenever the microwave is on: go to the kitchen and wait there.
    d.openNew();
    d.goTo(QStringLiteral("Kitchen Entrance"));
    d.waitMinutes(10);
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.houseThing(QStringLiteral("Kitchen"), QStringLiteral("Microwave"), QStringLiteral("On"));
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    // The moment it goes off: carry the meal to the dining table.
    d.openNew();
    d.serve(QStringLiteral("meal"), QStringLiteral("Dining Room Table"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.houseThing(QStringLiteral("Kitchen"), QStringLiteral("Microwave"), QStringLiteral("Off"),
                 "timingHappens");
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    // The review reads the plan as it would be now (the meal cannot be grasped: the person puts it on).
    const QString plan = review();
    EXPECT_TRUE(
        plan.contains(QStringLiteral("“Carry the meal to the Dining table”: as the house is now I "
                                     "will go into the Kitchen, ask you to put the meal on my tray, go "
                                     "to the Dining table and hand you the meal on my tray.")))
        << plan.toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    auto saved = f.session().behaviours().userBehaviours();
    ASSERT_TRUE(saved.ok());
    ASSERT_EQ(saved->size(), 2);
    EXPECT_EQ(saved->last().spec.kind, TemplateSpec::Kind::Whenever);
    ASSERT_EQ(saved->last().spec.actions.size(), 1);
    EXPECT_EQ(saved->last().spec.actions.first()->kind(), QStringLiteral("serve"));

    // The microwave on for three minutes.
    const int entrance = place("Kitchen Entrance"), table = place("Dining Room Table");
    f.apply(ScriptEvent::Action::Set, sensor("Microwave"), 1);
    EXPECT_TRUE(f.session().runUntil([&] { return f.robotAt(entrance); }, 2 * kMinute))
        << dump().toStdString();
    f.session().runFor(3 * kMinute);
    EXPECT_TRUE(f.robotAt(entrance)) << "it waits in the kitchen while the microwave is on";
    EXPECT_EQ(value(kMeal), double(place("In the Kitchen")));
    EXPECT_FALSE(find(QStringLiteral("plan to carry the meal")));
    f.apply(ScriptEvent::Action::Set, sensor("Microwave"), 0);
    // The robot comes for the meal; once it is on the tray the resident goes to the table.
    ASSERT_TRUE(f.session().runUntil([&] { return value(kMeal) == houseobjects::kOnTray; }, 3 * kMinute))
        << dump().toStdString();
    f.apply(ScriptEvent::Action::Walk, table);
    ASSERT_TRUE(f.session().runUntil([&] { return value(kMeal) == houseobjects::kWithPerson; }, 5 * kMinute))
        << dump().toStdString();

    ASSERT_TRUE(find(QStringLiteral("plan to carry the meal to the Dining table"))) << dump().toStdString();
    const HistoryEntry* ask = step(QStringLiteral("ask for the meal to be put on the tray"));
    ASSERT_TRUE(ask) << dump().toStdString();
    EXPECT_TRUE(ask->reason.contains(QStringLiteral("my arm cannot pick up the meal")))
        << ask->reason.toStdString();
    const HistoryEntry* drive = step(QStringLiteral("go to the Dining table"));
    ASSERT_TRUE(drive) << dump().toStdString();
    EXPECT_TRUE(step(QStringLiteral("offer the meal on the tray"))) << dump().toStdString();
    // The meal is handed over at the table (where the resident stands, so the robot stops beside it).
    EXPECT_LT(distance(QStringLiteral("offer the meal on the tray"), table), 1.0);
    EXPECT_EQ(value(sensorid::kPersonPlace), double(table)) << "the resident has the meal at the table";
    EXPECT_EQ(count(QStringLiteral("plan to carry the meal")), 1) << dump().toStdString();
    for (const HistoryEntry& e : log)
        EXPECT_NE(e.event, HistoryEntry::Event::Failed) << dump().toStdString();
}

TEST_F(TeachFetchTest, BringMeThePillsBoxWhenTheRobotIsAlreadyThere)
{
    f.apply(ScriptEvent::Action::Sit, place("Sofa Seat 0"));
    robotTo(place("Dining Room Small Cupboard"));
    d.openNew();
    d.bring(QStringLiteral("pills box"));
    ASSERT_TRUE(d.next());
    d.houseThing(QStringLiteral("Kitchen"), QStringLiteral("Microwave door"), QStringLiteral("Open"),
                 "timingHappens");
    d.learnCondition();
    ASSERT_TRUE(d.next());
    EXPECT_TRUE(review().contains(
        QStringLiteral("“Bring me the pills box”: as the house is now I will pick up "
                       "the pills box, come to you and hand you the pills box on my tray.")))
        << review().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    f.apply(ScriptEvent::Action::Set, sensor("Microwave door"), 1);
    ASSERT_TRUE(f.session().runUntil([&] { return value(kPills) == houseobjects::kWithPerson; }, 4 * kMinute))
        << dump().toStdString();
    const HistoryEntry* grasp = step(QStringLiteral("pick up the pills box onto the tray"));
    ASSERT_TRUE(grasp) << dump().toStdString();
    EXPECT_EQ(grasp->reason, QStringLiteral("because the pills box was here at the Small cupboard"));
    EXPECT_FALSE(find(QStringLiteral("go to the Small cupboard"))) << "no driving: " << dump().toStdString();
}

TEST_F(TeachFetchTest, BringMeThePillsBoxFromElsewhere)
{
    f.apply(ScriptEvent::Action::Sit, place("Sofa Seat 0"));
    teachBring(QStringLiteral("pills box"));
    f.apply(ScriptEvent::Action::Set, sensor("Microwave door"), 1);
    ASSERT_TRUE(f.session().runUntil([&] { return value(kPills) == houseobjects::kWithPerson; }, 4 * kMinute))
        << dump().toStdString();
    const HistoryEntry* drive = step(QStringLiteral("go to the Small cupboard"));
    ASSERT_TRUE(drive) << dump().toStdString();
    EXPECT_EQ(drive->reason, QStringLiteral("because the pills box was at the Small cupboard"));
    EXPECT_TRUE(step(QStringLiteral("offer the pills box on the tray"))) << dump().toStdString();
}

TEST_F(TeachFetchTest, TheCupMovedOnTheWayIsFetchedFromWhereItIsThen)
{
    f.apply(ScriptEvent::Action::Sit, place("Sofa Seat 0"));
    teachBring(QStringLiteral("cup"));
    f.apply(ScriptEvent::Action::Set, sensor("Microwave door"), 1);
    ASSERT_TRUE(f.session().runUntil(
        [&] { return find(QStringLiteral("plan to bring me the cup")) != nullptr; }, kMinute));
    f.session().runFor(2 * kSecond); // on its way to the worktop
    EXPECT_FALSE(f.robotAt(place("Kitchen Worktop")));
    putDown(kCup, place("Dining Room Table"));
    ASSERT_TRUE(f.session().runUntil([&] { return value(kCup) == houseobjects::kWithPerson; }, 4 * kMinute))
        << dump().toStdString();
    const HistoryEntry* again = find(QStringLiteral("plan again to bring me the cup (the house changed)"));
    ASSERT_TRUE(again) << dump().toStdString();
    const HistoryEntry* drive = step(QStringLiteral("go to the Dining table"));
    ASSERT_TRUE(drive) << dump().toStdString();
    EXPECT_EQ(drive->reason, QStringLiteral("because the cup was at the Dining table"));
}

TEST_F(TeachFetchTest, NoPlanNowIsSaidInPlainWordsAndItCanStillBeSaved)
{
    ASSERT_TRUE(f.house.store->set(kCup, place("Sofa Seat 0")).ok()); // where the robot cannot go
    d.openNew();
    d.bring(QStringLiteral("cup"));
    ASSERT_TRUE(d.next());
    d.houseThing(QStringLiteral("Kitchen"), QStringLiteral("Microwave door"), QStringLiteral("Open"),
                 "timingHappens");
    d.learnCondition();
    ASSERT_TRUE(d.next());
    EXPECT_TRUE(
        review().contains(QStringLiteral("“Bring me the cup”: as the house is now I could not, because the "
                                         "cup is not anywhere I can reach. You can save it all the same")))
        << review().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    auto saved = f.session().behaviours().userBehaviours();
    ASSERT_TRUE(saved.ok());
    ASSERT_EQ(saved->size(), 1);
    EXPECT_EQ(saved->first().spec.actions.first()->kind(), QStringLiteral("bring"));
}

TEST_F(TeachFetchTest, TheWhatPageOffersFetchingWithTheHousesObjectsAndPlaces)
{
    d.openNew();
    auto* list = d.find<QListView>("skillList");
    auto* model = static_cast<gui::SkillListModel*>(list->model());
    for (Kind k : {Kind::Bring, Kind::Take, Kind::Serve})
        EXPECT_GE(model->rowOf(k), 0) << int(k);
    EXPECT_EQ(model->data(model->index(model->rowOf(Kind::Bring))).toString(),
              QStringLiteral("Bring me something"));
    d.pick(Kind::Take);
    auto* objects = d.find<QComboBox>("objectCombo");
    auto* places = d.find<QComboBox>("fetchPlaceCombo");
    QStringList names;
    for (int i = 0; i < objects->count(); ++i)
        names << objects->itemText(i);
    for (const char* o : {"cup", "plate", "glass of water", "pills box", "newspaper", "TV remote", "meal"})
        EXPECT_TRUE(names.contains(QString::fromLatin1(o))) << o;
    EXPECT_GE(places->findText(QStringLiteral("Kitchen worktop")), 0) << "the places by their labels";
    EXPECT_LT(places->findText(QStringLiteral("Sofa, seat 1")), 0) << "only where the robot can go";
    // Reachable by the keyboard: each list has a label with a shortcut, and Tab goes from one to the other.
    EXPECT_EQ(objects->nextInFocusChain(), places);
    d.pick(Kind::Serve);
    EXPECT_GE(places->findText(QStringLiteral("Dining table")), 0);
    EXPECT_LT(places->findText(QStringLiteral("Kitchen worktop")), 0) << "carried to a table";
}

TEST_F(TeachFetchTest, ChangeItEditsAFetchingStepWhereItIs)
{
    d.openNew();
    d.say(QStringLiteral("I will get it"));
    d.take(QStringLiteral("cup"), QStringLiteral("Dining Room Table"));
    auto* steps = d.find<QListView>("stepList");
    ASSERT_EQ(steps->model()->rowCount(), 2);
    steps->setCurrentIndex(steps->model()->index(1, 0));
    // The step's choices are shown again ...
    auto* objects = d.find<QComboBox>("objectCombo");
    auto* places = d.find<QComboBox>("fetchPlaceCombo");
    EXPECT_EQ(objects->currentText(), QStringLiteral("cup"));
    EXPECT_EQ(places->currentText(), QStringLiteral("Dining table"));
    // ... and changed where the step is.
    d.choose("objectCombo", QStringLiteral("glass of water"));
    d.choose("fetchPlaceCombo", QStringLiteral("Living Room Table"));
    d.clickNamed("stepChange");
    ASSERT_EQ(steps->model()->rowCount(), 2);
    EXPECT_EQ(steps->model()->index(1, 0).data().toString(),
              QStringLiteral("2. take the glass of water to the Coffee table"));
    const auto& draft = d.wizard().draft().draft();
    ASSERT_EQ(draft.steps.size(), 2);
    EXPECT_EQ(draft.steps.at(0)->kind(), QStringLiteral("say"));
    const auto task = plannedTask(draft.steps.at(1));
    ASSERT_TRUE(task);
    EXPECT_EQ(task->object, 122);
    EXPECT_EQ(task->place, place("Living Room Table"));
    // Undo puts the cup back.
    d.wizard().draft().undoStack()->undo();
    EXPECT_EQ(plannedTask(d.wizard().draft().draft().steps.at(1))->object, kCup);
}

// In French the objects are named as a French carer names them, in the list, in the sentences, in what
// the robot says and in why it did each step: the house file's labels and the shipped plans' translated
// sentences. Before, "m'apporter pills box" and "parce que the pills box was here at the Small cupboard".
TEST_F(TeachFetchTest, InFrenchTheObjectsAndThePlansReasonsAreFrench)
{
    gui::Language language;
    ASSERT_TRUE(language.set(QStringLiteral("fr")).ok());
    struct Back
    {
        gui::Language& l;
        ~Back() { EXPECT_TRUE(l.set(QStringLiteral("en")).ok()); }
    } back{language};

    d.openNew();
    d.pick(Kind::Bring);
    auto* objects = d.find<QComboBox>("objectCombo");
    QStringList names;
    for (int i = 0; i < objects->count(); ++i)
        names << objects->itemText(i);
    EXPECT_TRUE(names.contains(QStringLiteral("la boîte à pilules"))) << names.join(", ").toStdString();
    // Sorted by the word, not the article: l'assiette, la boîte, le journal, le repas, la tasse, ...
    EXPECT_LT(names.indexOf(QStringLiteral("l’assiette")),
              names.indexOf(QStringLiteral("la boîte à pilules")));
    EXPECT_LT(names.indexOf(QStringLiteral("le repas")), names.indexOf(QStringLiteral("la tasse")));
    d.wizard().close();

    f.apply(ScriptEvent::Action::Sit, place("Sofa Seat 0"));
    robotTo(place("Dining Room Small Cupboard"));
    auto made = f.session().behaviours().importJson(
        R"({"format":"teachshow-behaviours","version":1,"behaviours":[{"name":"Pilules","priority":30,
            "conditions":[{"kind":"sensor","sensor":"Microwave door","value":"Open"}],
            "actions":[{"do":"bring","object":"pills box"}]}]})",
        QStringLiteral("b.json"));
    ASSERT_TRUE(made.ok()) << made.error().toStdString();
    f.apply(ScriptEvent::Action::Set, sensor("Microwave door"), 1);
    ASSERT_TRUE(f.session().runUntil([&] { return value(kPills) == houseobjects::kWithPerson; }, 4 * kMinute))
        << dump().toStdString();
    EXPECT_TRUE(step(QStringLiteral("m'apporter la boîte à pilules"))) << dump().toStdString();
    const HistoryEntry* grasp = step(QStringLiteral("mettre la boîte à pilules sur le plateau"));
    ASSERT_TRUE(grasp) << dump().toStdString();
    EXPECT_EQ(grasp->reason, QStringLiteral("parce que la boîte à pilules était ici, à Petit placard"));
    EXPECT_GT(f.saidAt(QStringLiteral("Voici la boîte à pilules.")), 0) << dump().toStdString();
    EXPECT_FALSE(dump().contains(QStringLiteral("pills box"))) << dump().toStdString();
}
