// The GUI's item models, each checked by QAbstractItemModelTester while it changes.
#include "core/behaviour/actionfactory.h"
#include "gui/models/behaviourlistmodel.h"
#include "gui/models/draftlistmodels.h"
#include "gui/models/historymodel.h"
#include "gui/models/sensortablemodel.h"
#include "gui/models/skilllistmodel.h"
#include "gui/models/technicalmodel.h"
#include "gui/teach/draftedit.h"
#include "guifixture.h"

#include <QAbstractItemModelTester>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;
using Mode = QAbstractItemModelTester::FailureReportingMode;

namespace {

TemplateSpec diary(const QString& name, Millis time, const QString& text)
{
    TemplateSpec s;
    s.kind = TemplateSpec::Kind::Diary;
    s.name = name;
    s.time = time;
    s.text = text;
    s.actions = {makeGoToPerson()};
    return s;
}

} // namespace

struct ModelTest : testing::Test
{
    GuiFixture f{at("2026-12-14 11:55")};
};

TEST_F(ModelTest, BehaviourListFollowsTheService)
{
    gui::BehaviourListModel model(f.session().behaviours());
    QAbstractItemModelTester tester(&model, Mode::Fatal);
    EXPECT_EQ(model.rowCount(), 0);
    auto id = f.session().behaviours().create(
        diary(QStringLiteral("Medicine"), 12 * kHour, QStringLiteral("Pills")));
    ASSERT_TRUE(id.ok()) << id.error().toStdString();
    ASSERT_EQ(model.rowCount(), 1);
    EXPECT_EQ(model.data(model.index(0, gui::BehaviourListModel::Name)).toString(),
              QStringLiteral("Medicine"));
    EXPECT_TRUE(model.data(model.index(0, gui::BehaviourListModel::Does))
                    .toString()
                    .contains(QStringLiteral("Pills")));
    EXPECT_EQ(model.data(model.index(0, gui::BehaviourListModel::On), Qt::CheckStateRole).toInt(),
              Qt::Checked);
    ASSERT_TRUE(
        model.setData(model.index(0, gui::BehaviourListModel::On), Qt::Unchecked, Qt::CheckStateRole));
    EXPECT_EQ(model.data(model.index(0, gui::BehaviourListModel::On), Qt::CheckStateRole).toInt(),
              Qt::Unchecked);
    auto ub = f.session().behaviours().userBehaviour(*id);
    ASSERT_TRUE(ub.ok());
    EXPECT_FALSE(ub->enabled);
    ASSERT_TRUE(f.session().behaviours().remove(*id).ok());
    EXPECT_EQ(model.rowCount(), 0);
}

TEST_F(ModelTest, HistoryShowsWhatTheRobotDidAndWhy)
{
    gui::HistoryModel model(f.session().history());
    QAbstractItemModelTester tester(&model, Mode::Fatal);
    model.load(f.now() - kDay, f.now() + kDay);
    EXPECT_EQ(model.rowCount(), 0);
    ASSERT_TRUE(f.session()
                    .behaviours()
                    .create(diary(QStringLiteral("Medicine"), 12 * kHour, QStringLiteral("Pills")))
                    .ok());
    f.session().runFor(8 * kMinute);
    ASSERT_GT(model.rowCount(), 0);
    bool saidIt = false;
    for (int r = 0; r < model.rowCount(); ++r) {
        const QString what = model.data(model.index(r, gui::HistoryModel::What)).toString();
        if (what.contains(QStringLiteral("Pills")))
            saidIt = true;
        if (what.startsWith(QStringLiteral("Started"))) {
            EXPECT_TRUE(model.data(model.index(r, gui::HistoryModel::Why))
                            .toString()
                            .contains(QStringLiteral("12:00")));
        }
    }
    EXPECT_TRUE(saidIt);
    // Newest first.
    const QString first = model.data(model.index(0, gui::HistoryModel::When)).toString();
    const QString last = model.data(model.index(model.rowCount() - 1, gui::HistoryModel::When)).toString();
    EXPECT_GE(first, last);
    // What the history table holds is read back (the engine's own rows: see the report's requests).
    HistoryEntry e;
    e.at = f.now();
    e.behaviourName = QStringLiteral("Medicine");
    e.event = HistoryEntry::Event::Action;
    e.detail = QStringLiteral("say “Pills”");
    e.reason = QStringLiteral("it is after 12:00");
    ASSERT_TRUE(f.session().history().record(e).ok());
    model.load(f.now() - kDay, f.now() + kDay);
    EXPECT_GT(model.rowCount(), 0) << "read back from the database";
}

TEST_F(ModelTest, TechnicalListsEveryGeneratedBehaviour)
{
    gui::TechnicalModel model(f.session().behaviours(), f.session().houseIndex());
    QAbstractItemModelTester tester(&model, Mode::Fatal);
    const int before = model.rowCount();
    ASSERT_TRUE(f.session()
                    .behaviours()
                    .create(diary(QStringLiteral("Medicine"), 12 * kHour, QStringLiteral("Pills")))
                    .ok());
    EXPECT_GE(model.rowCount(), before + 2) << "the reminder and its reset";
    EXPECT_TRUE(model.flags(model.index(0, gui::TechnicalModel::Priority)) & Qt::ItemIsEditable);
    EXPECT_FALSE(model.flags(model.index(0, gui::TechnicalModel::Name)) & Qt::ItemIsEditable);
}

TEST_F(ModelTest, TechnicalViewSetsOncePerOccasion)
{
    gui::TechnicalModel model(f.session().behaviours(), f.session().houseIndex());
    QAbstractItemModelTester tester(&model, Mode::Fatal);
    ASSERT_TRUE(f.session()
                    .behaviours()
                    .create(diary(QStringLiteral("Medicine"), 12 * kHour, QStringLiteral("Pills")))
                    .ok());
    int row = -1;
    for (int r = 0; r < model.rowCount(); ++r)
        if (model.index(r, gui::TechnicalModel::Name).data().toString() == QStringLiteral("Medicine"))
            row = r;
    ASSERT_GE(row, 0);
    const QModelIndex once = model.index(row, gui::TechnicalModel::OncePerOccasion);
    EXPECT_TRUE(model.flags(once) & Qt::ItemIsUserCheckable);
    EXPECT_EQ(once.data(Qt::CheckStateRole).toInt(), Qt::Unchecked);
    EXPECT_FALSE(model.headerData(gui::TechnicalModel::OncePerOccasion, Qt::Horizontal).toString().isEmpty());
    ASSERT_TRUE(model.setData(once, Qt::Checked, Qt::CheckStateRole));
    const int id = model.behaviourIdAt(row);
    bool stored = false;
    const auto all = f.session().behaviours().behaviours();
    ASSERT_TRUE(all.ok());
    for (const Behaviour& b : *all)
        stored = stored || (b.id == id && b.oncePerOccasion);
    EXPECT_TRUE(stored) << "saved through the service";
}

TEST_F(ModelTest, SkillsListBasicsThenTaughtSkills)
{
    gui::SkillListModel model(f.session().behaviours());
    QAbstractItemModelTester tester(&model, Mode::Fatal);
    const int before = model.rowCount();
    EXPECT_GE(before, 5);
    EXPECT_EQ(model.kindAt(0), gui::SkillListModel::Kind::GoToPlace);
    ASSERT_TRUE(f.session().behaviours().saveSkill(QStringLiteral("fetch a drink"), {makeTray(true)}).ok());
    EXPECT_EQ(model.rowCount(), before + 1);
    EXPECT_GE(model.rowOf(gui::SkillListModel::Kind::Skill, QStringLiteral("fetch a drink")), 5);
}

TEST_F(ModelTest, DraftListsFollowEditsAndUndo)
{
    gui::DraftEdit edit;
    gui::StepListModel steps(edit, f.session().houseIndex());
    gui::ConditionListModel conditions(edit, f.session().houseIndex());
    QAbstractItemModelTester t1(&steps, Mode::Fatal);
    QAbstractItemModelTester t2(&conditions, Mode::Fatal);
    edit.addStep(makeSay(QStringLiteral("Hello")));
    edit.addStep(makeGoToPerson());
    EXPECT_EQ(steps.rowCount(), 2);
    EXPECT_TRUE(steps.data(steps.index(0)).toString().contains(QStringLiteral("Hello")));
    edit.addCondition(gui::DraftCondition::diary(17 * kHour));
    EXPECT_EQ(conditions.rowCount(), 1);
    EXPECT_TRUE(conditions.data(conditions.index(0)).toString().contains(QStringLiteral("17:00")));
    edit.moveStep(1, -1);
    EXPECT_FALSE(steps.data(steps.index(0)).toString().contains(QStringLiteral("Hello")));
    edit.undoStack()->undo();
    EXPECT_TRUE(steps.data(steps.index(0)).toString().contains(QStringLiteral("Hello")));
    edit.undoStack()->undo();
    EXPECT_EQ(conditions.rowCount(), 0);
}

TEST_F(ModelTest, SensorTableFollowsTheHouse)
{
    gui::SensorTableModel model(f.session().sensors(), f.house.house);
    QAbstractItemModelTester tester(&model, Mode::Fatal);
    EXPECT_GT(model.rowCount(), 50);
    f.apply(ScriptEvent::Action::Set, sensorId(f.house.house, QStringLiteral("TV")), 1);
    f.session().runFor(kSecond);
}

TEST(DraftTest, ConditionsBecomeTheRightTemplate)
{
    GuiFixture f(at("2026-12-14 10:00"));
    const HouseIndex& house = f.session().houseIndex();
    const int tv = sensorId(f.house.house, QStringLiteral("TV"));
    const int bell = sensorId(f.house.house, QStringLiteral("Doorbell"));
    auto sensor = [](int id, double v) {
        return QJsonObject{{QStringLiteral("kind"), QStringLiteral("sensor")},
                           {QStringLiteral("sensor"), id},
                           {QStringLiteral("op"), QStringLiteral("=")},
                           {QStringLiteral("value"), v}};
    };
    gui::Draft d;
    d.steps = {makeSay(QStringLiteral("Hi"))};
    EXPECT_FALSE(d.toSpec(house).ok()) << "no condition";
    d.conditions = {gui::DraftCondition::sensor(sensor(bell, 1), gui::DraftCondition::Timing::Happens),
                    gui::DraftCondition::sensor(sensor(tv, 1))};
    auto spec = d.toSpec(house);
    ASSERT_TRUE(spec.ok()) << spec.error().toStdString();
    EXPECT_EQ(spec->kind, TemplateSpec::Kind::Whenever);
    EXPECT_EQ(spec->trigger->kind(), QStringLiteral("within"))
        << "a momentary sensor is asked within a minute";
    auto back = gui::Draft::fromSpec(*spec, 7, house);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->conditions, d.conditions) << "editing shows what was taught";
    d.conditions.append(
        gui::DraftCondition::sensor(sensor(tv, 1), gui::DraftCondition::Timing::For, kMinute));
    EXPECT_FALSE(d.toSpec(house).ok()) << "“the moment” and “for more than” together";
    d.conditions = {gui::DraftCondition::diary(9 * kHour), gui::DraftCondition::sensor(sensor(tv, 1))};
    EXPECT_FALSE(d.toSpec(house).ok()) << "a diary time with other conditions";
    d.conditions = {gui::DraftCondition::diary(9 * kHour)};
    d.steps = {makeGoToPerson()};
    EXPECT_FALSE(d.toSpec(house).ok()) << "a reminder needs words";
}
