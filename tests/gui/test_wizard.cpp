// The wizard's refusals in plain words, undo and redo, editing, forgetting, testing, skills and the
// technical view.
#include "gui/house/housewidget.h"
#include "gui/main/behaviourpanel.h"
#include "gui/models/behaviourlistmodel.h"
#include "gui/models/technicalmodel.h"
#include "gui/teach/reviewpage.h"
#include "guifixture.h"
#include "teachdriver.h"

#include <QAction>
#include <QCheckBox>
#include <QLineEdit>
#include <QListView>
#include <QMessageBox>
#include <QTableView>
#include <QTest>
#include <QTimer>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;
using gui::WhenPage;

struct WizardTest : testing::Test
{
    GuiFixture f{at("2026-12-14 10:00")};
    TeachDriver d{f.window()};

    /// Teaches the paper's medicine reminder at `time`; returns its id.
    int teachMedicine(const QString& time = QStringLiteral("17:00"))
    {
        d.openNew();
        d.comeToMe();
        d.say(QStringLiteral("It's time for your medicine"));
        EXPECT_TRUE(d.next()) << d.problem().toStdString();
        d.diaryAt(time, {}, 1);
        d.learnCondition();
        EXPECT_TRUE(d.next()) << d.problem().toStdString();
        EXPECT_TRUE(d.finish()) << d.problem().toStdString();
        return d.wizard().savedId();
    }
};

TEST_F(WizardTest, NoStepIsRefusedInPlainWords)
{
    d.openNew();
    EXPECT_FALSE(d.next());
    EXPECT_TRUE(d.problem().contains(QStringLiteral("at least one thing"))) << d.problem().toStdString();
    EXPECT_EQ(d.wizard().currentId(), gui::TeachWizard::What);
}

TEST_F(WizardTest, NoWordsToSayAreRefused)
{
    d.openNew();
    d.pick(gui::SkillListModel::Kind::Say);
    d.learnStep();
    EXPECT_TRUE(d.problem().contains(QStringLiteral("type the words"))) << d.problem().toStdString();
    EXPECT_TRUE(d.wizard().draft().draft().steps.isEmpty());
}

TEST_F(WizardTest, ATimeThatDoesNotExistIsRefused)
{
    d.openNew();
    d.say(QStringLiteral("Hello"));
    ASSERT_TRUE(d.next());
    d.diaryAt(QStringLiteral("25:61"));
    d.learnCondition();
    EXPECT_TRUE(d.problem().contains(QStringLiteral("There is no time “25:61”")))
        << d.problem().toStdString();
    EXPECT_TRUE(d.wizard().draft().draft().conditions.isEmpty());
    EXPECT_FALSE(d.next()) << "nothing saved, the page stays";
    EXPECT_EQ(d.wizard().currentId(), gui::TeachWizard::When);
}

TEST_F(WizardTest, NoConditionIsRefused)
{
    d.openNew();
    d.say(QStringLiteral("Hello"));
    ASSERT_TRUE(d.next());
    d.category(WhenPage::House);
    EXPECT_FALSE(d.next());
    EXPECT_TRUE(d.problem().contains(QStringLiteral("Tell me when"))) << d.problem().toStdString();
}

TEST_F(WizardTest, APlaceTheRobotCannotGoToIsRefused)
{
    d.openNew();
    d.wizard().placePicked(0); // the person clicked somewhere that is no place
    EXPECT_TRUE(d.problem().contains(QStringLiteral("not a place I can go to"))) << d.problem().toStdString();
    const int bed = placeId(f.house.house, QStringLiteral("Bed")); // the person's place, not the robot's
    d.wizard().placePicked(bed);
    EXPECT_FALSE(d.problem().isEmpty());
    EXPECT_TRUE(d.wizard().draft().draft().steps.isEmpty());
}

TEST_F(WizardTest, PickingAPlaceOnTheHouseFillsTheStep)
{
    d.openNew();
    d.pick(gui::SkillListModel::Kind::GoToPlace);
    d.clickNamed("pickPlace");
    ASSERT_TRUE(f.window().house()->isPicking());
    const int table = placeId(f.house.house, QStringLiteral("Dining Room Table"));
    const HousePlace* p = f.house.house.place(table);
    ASSERT_NE(p, nullptr);
    f.window().house()->clickAt(f.window().house()->toPixel(QPointF(p->x, p->y)));
    EXPECT_FALSE(f.window().house()->isPicking());
    d.learnStep();
    ASSERT_EQ(d.wizard().draft().draft().steps.size(), 1);
    EXPECT_EQ(d.wizard().draft().draft().steps[0]->toJson().value(QStringLiteral("place")).toInt(), table);
}

TEST_F(WizardTest, UndoAndRedoWithTheKeyboard)
{
    d.openNew();
    d.say(QStringLiteral("One"));
    d.say(QStringLiteral("Two"));
    ASSERT_EQ(d.wizard().draft().draft().steps.size(), 2);
    // The keys go where the person is typing: the (now empty) words box.
    d.wizard().activateWindow();
    QApplication::setActiveWindow(&d.wizard());
    auto* words = d.find<QLineEdit>("wordsEdit");
    words->setFocus();
    QTest::keyClick(words, Qt::Key_Z, Qt::ControlModifier);
    EXPECT_EQ(d.wizard().draft().draft().steps.size(), 1);
    QTest::keyClick(words, Qt::Key_Z, Qt::ControlModifier);
    EXPECT_TRUE(d.wizard().draft().draft().steps.isEmpty());
    QTest::keyClick(words, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    ASSERT_EQ(d.wizard().draft().draft().steps.size(), 1);
    EXPECT_EQ(gui::sayText(d.wizard().draft().draft().steps[0]), QStringLiteral("One"));
    auto* steps = d.find<QListView>("stepList");
    EXPECT_EQ(steps->model()->rowCount(), 1) << "the list follows undo";
}

TEST_F(WizardTest, StepsCanBeMovedAndRemoved)
{
    d.openNew();
    d.say(QStringLiteral("One"));
    d.say(QStringLiteral("Two"));
    // "Two" is selected after learning it.
    d.clickNamed("stepUp");
    EXPECT_EQ(gui::sayText(d.wizard().draft().draft().steps[0]), QStringLiteral("Two"));
    d.clickNamed("stepRemove");
    ASSERT_EQ(d.wizard().draft().draft().steps.size(), 1);
    EXPECT_EQ(gui::sayText(d.wizard().draft().draft().steps[0]), QStringLiteral("One"));
}

TEST_F(WizardTest, ReviewShowsThePaperSentenceAndTechnicalDetails)
{
    d.openNew();
    d.comeToMe();
    d.say(QStringLiteral("It's time for your medicine"));
    ASSERT_TRUE(d.next());
    d.diaryAt(QStringLiteral("17:00"), {}, 1);
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    const QString summary = d.wizard().reviewPage()->summary();
    EXPECT_TRUE(summary.contains(QStringLiteral("17:00"))) << summary.toStdString();
    EXPECT_TRUE(summary.contains(QStringLiteral("It's time for your medicine"))) << summary.toStdString();
    EXPECT_FALSE(summary.contains(QStringLiteral("SELECT")));
    d.tick("technicalSwitch");
    auto* technical = d.wizard().reviewPage()->findChild<QWidget*>(QStringLiteral("technicalText"));
    ASSERT_NE(technical, nullptr);
    EXPECT_TRUE(technical->isVisible());
}

TEST_F(WizardTest, GoingBackKeepsWhatWasTaught)
{
    d.openNew();
    d.say(QStringLiteral("Hello"));
    ASSERT_TRUE(d.next());
    d.diaryAt(QStringLiteral("9am"));
    d.learnCondition();
    ASSERT_TRUE(d.next());
    d.click(d.wizard().button(QWizard::BackButton));
    d.click(d.wizard().button(QWizard::BackButton));
    EXPECT_EQ(d.wizard().currentId(), gui::TeachWizard::What);
    d.say(QStringLiteral("Good morning"));
    ASSERT_TRUE(d.next());
    ASSERT_TRUE(d.next());
    EXPECT_TRUE(d.wizard().reviewPage()->summary().contains(QStringLiteral("Good morning")));
    EXPECT_EQ(d.wizard().draft().draft().conditions.size(), 1);
}

TEST_F(WizardTest, EditingReopensFilledInAndChangesTheSameBehaviour)
{
    const int id = teachMedicine(QStringLiteral("17:00"));
    ASSERT_GT(id, 0);
    d.openEdit(id);
    EXPECT_EQ(d.wizard().draft().draft().steps.size(), 2);
    ASSERT_EQ(d.wizard().draft().draft().conditions.size(), 1);
    EXPECT_EQ(d.wizard().draft().draft().conditions[0].time, 17 * kHour);
    ASSERT_TRUE(d.next());
    auto* list = d.find<QListView>("conditionList");
    list->setCurrentIndex(list->model()->index(0, 0));
    d.clickNamed("conditionRemove");
    d.diaryAt(QStringLiteral("18:30"), {}, 1);
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    auto all = f.session().behaviours().userBehaviours();
    ASSERT_TRUE(all.ok());
    ASSERT_EQ(all->size(), 1);
    EXPECT_EQ(all->first().id, id);
    EXPECT_EQ(all->first().spec.time.value_or(0), 18 * kHour + 30 * kMinute);
}

TEST_F(WizardTest, ForgetAsksOnceAndDeletesTheWholeGroup)
{
    const int id = teachMedicine();
    auto ub = f.session().behaviours().userBehaviour(id);
    ASSERT_TRUE(ub.ok());
    EXPECT_GE(ub->behaviourIds.size(), 2) << "the diary template makes a reminder and its reset";
    gui::BehaviourPanel* panel = f.window().behaviourPanel();
    panel->select(id);
    int asked = 0;
    QTimer::singleShot(0, [&] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
            ++asked;
            box->button(QMessageBox::Yes)->click();
        }
    });
    d.clickNamed("forgetBehaviour");
    EXPECT_EQ(asked, 1);
    auto all = f.session().behaviours().userBehaviours();
    ASSERT_TRUE(all.ok());
    EXPECT_TRUE(all->isEmpty());
    auto behaviours = f.session().behaviours().behaviours();
    ASSERT_TRUE(behaviours.ok());
    for (const Behaviour& b : *behaviours)
        EXPECT_NE(b.userBehaviourId, id) << b.name.toStdString();
    EXPECT_EQ(panel->model()->rowCount(), 0);
}

TEST_F(WizardTest, SwitchingOffStopsIt)
{
    const int id = teachMedicine(QStringLiteral("10:05"));
    gui::BehaviourListModel* model = f.window().behaviourPanel()->model();
    const int row = model->rowOf(id);
    ASSERT_GE(row, 0);
    ASSERT_TRUE(
        model->setData(model->index(row, gui::BehaviourListModel::On), Qt::Unchecked, Qt::CheckStateRole));
    f.session().runFor(10 * kMinute);
    EXPECT_EQ(f.timesSaid(QStringLiteral("It's time for your medicine")), 0);
    ASSERT_TRUE(model->setData(model->index(model->rowOf(id), gui::BehaviourListModel::On), Qt::Checked,
                               Qt::CheckStateRole));
    f.session().runFor(kMinute);
    EXPECT_EQ(f.timesSaid(QStringLiteral("It's time for your medicine")), 1);
}

TEST_F(WizardTest, TestItDoesItNow)
{
    const int id = teachMedicine(QStringLiteral("17:00"));
    f.window().behaviourPanel()->select(id);
    d.clickNamed("testBehaviour");
    f.session().runFor(2 * kMinute);
    EXPECT_EQ(f.timesSaid(QStringLiteral("It's time for your medicine")), 1)
        << "said now, hours before 17:00";
}

TEST_F(WizardTest, OnlyWhenIAskBecomesASkillOfferedNextTime)
{
    d.openNew();
    d.goTo(QStringLiteral("Kitchen door")); // the place "Kitchen Entrance", as a carer reads it
    d.tray(true);
    ASSERT_TRUE(d.next());
    d.category(WhenPage::Asked);
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    auto* name = d.find<QLineEdit>("nameEdit");
    name->setText(QStringLiteral("fetch a drink"));
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    d.openNew();
    auto* list = d.find<QListView>("skillList");
    auto* model = static_cast<gui::SkillListModel*>(list->model());
    EXPECT_GE(model->rowOf(gui::SkillListModel::Kind::Skill, QStringLiteral("fetch a drink")), 0)
        << "the robot offers what it was taught (co-learning)";
}

TEST_F(WizardTest, TechnicalViewChangesPriorityAndInterruptible)
{
    const int id = teachMedicine();
    QAction* technical = f.window().findChild<QAction*>(QStringLiteral("technicalAction"));
    ASSERT_NE(technical, nullptr);
    technical->trigger();
    auto* table = f.window().findChild<QTableView*>(QStringLiteral("technicalTable"));
    ASSERT_NE(table, nullptr);
    auto* model = static_cast<gui::TechnicalModel*>(table->model());
    auto generated = f.session().behaviours().generatedBehaviours(id);
    ASSERT_TRUE(generated.ok());
    ASSERT_FALSE(generated->isEmpty());
    const int bid = generated->first().id;
    int row = -1;
    for (int r = 0; r < model->rowCount(); ++r)
        if (model->behaviourIdAt(r) == bid)
            row = r;
    ASSERT_GE(row, 0);
    EXPECT_TRUE(model->data(model->index(row, gui::TechnicalModel::Preconditions))
                    .toString()
                    .contains(QStringLiteral("SELECT")));
    ASSERT_TRUE(model->setData(model->index(row, gui::TechnicalModel::Priority), 55, Qt::EditRole))
        << model->lastProblem().toStdString();
    row = -1;
    for (int r = 0; r < model->rowCount(); ++r)
        if (model->behaviourIdAt(r) == bid)
            row = r;
    ASSERT_TRUE(model->setData(model->index(row, gui::TechnicalModel::Interruptible), Qt::Unchecked,
                               Qt::CheckStateRole));
    auto after = f.session().behaviours().generatedBehaviours(id);
    ASSERT_TRUE(after.ok());
    for (const Behaviour& b : *after)
        if (b.id == bid) {
            EXPECT_EQ(b.priority, 55);
            EXPECT_FALSE(b.interruptible);
        }
}
