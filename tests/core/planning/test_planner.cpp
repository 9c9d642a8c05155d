#include "planworldfixture.h"

#include <gtest/gtest.h>

using namespace ts;
using namespace ts::planning;
using namespace ts::planning::test;

namespace {

struct PlannerTest : testing::Test
{
    PlanWorld world = smallHouse();
    PlanState state = startState();
    Domain domain;

    void SetUp() override
    {
        auto d = loadDomainFiles(shippedDomainFiles(), world);
        ASSERT_TRUE(d) << d.error().toStdString();
        domain = *d;
    }
    PlanResult plan(const QString& task, const QList<int>& args) const
    {
        return Planner(domain, world).plan(task, args, state);
    }
    static QList<Op> ops(const PlanResult& r)
    {
        QList<Op> out;
        for (const PlanStep& s : r.steps)
            out << s.op;
        return out;
    }
};

} // namespace

TEST_F(PlannerTest, ShipsTheFourDomains)
{
    EXPECT_EQ(shippedDomainFiles().size(), 3);
    for (const char* t : {"bring", "take", "clear", "serve"})
        EXPECT_GE(domain.task(QString::fromLatin1(t)), 0) << t;
}

TEST_F(PlannerTest, BringsFromElsewhereByDrivingThere)
{
    const PlanResult r = plan("bring", {kCup});
    ASSERT_TRUE(r.found) << r.reason.toStdString();
    EXPECT_EQ(ops(r), (QList<Op>{Op::MoveTo, Op::Grasp, Op::GoToPerson, Op::Offer}));
    EXPECT_EQ(r.steps[0].arg, kWorktop);
    EXPECT_EQ(r.steps[0].because, QStringLiteral("the cup was at the Kitchen Worktop"));
    EXPECT_EQ(r.steps[0].task, QStringLiteral("pick_up"));
    EXPECT_EQ(r.steps[0].method, QStringLiteral("drive and grasp"));
    EXPECT_EQ(r.steps[3].because, QStringLiteral("you asked for the cup"));
}

TEST_F(PlannerTest, DoesNotDriveWhenAlreadyWhereTheObjectIs)
{
    state.robotPlace = kSmallCupboard;
    const PlanResult r = plan("bring", {kPills});
    ASSERT_TRUE(r.found);
    EXPECT_EQ(ops(r), (QList<Op>{Op::Grasp, Op::GoToPerson, Op::Offer}));
    EXPECT_EQ(r.steps[0].because, QStringLiteral("the pills box was here at the Dining Room Small Cupboard"));
}

TEST_F(PlannerTest, HandsOverWithoutMovingWhenThePersonIsHere)
{
    state.robotPlace = kTable;
    state.personPlace = kTable;
    const PlanResult r = plan("bring", {kPaper});
    ASSERT_TRUE(r.found);
    EXPECT_EQ(ops(r), (QList<Op>{Op::Grasp, Op::Offer}));
}

TEST_F(PlannerTest, SaysWhyThereIsNoPlanInPlainWords)
{
    state.where[kCup] = 0; // nobody knows where it is
    const PlanResult r = plan("bring", {kCup});
    EXPECT_FALSE(r.found);
    EXPECT_EQ(r.reason, QStringLiteral("the cup is not anywhere I can reach"));
    state.where[kCup] = kSofaSeat; // a place the robot may not drive to, and nobody there to hand it over
    state.personRoom = kDiningRoom;
    state.personPlace = kTable;
    EXPECT_EQ(plan("bring", {kCup}).reason, QStringLiteral("the cup is not anywhere I can reach"));
}

TEST_F(PlannerTest, AnObjectTheArmCannotGraspIsPutOnTheTrayByThePerson)
{
    state.personRoom = kKitchen;
    state.robotPlace = kInKitchen;
    PlanResult r = plan("bring", {kMeal});
    ASSERT_TRUE(r.found);
    EXPECT_EQ(ops(r), (QList<Op>{Op::Receive, Op::GoToPerson, Op::Offer}));
    // Nobody in the kitchen: nobody can put it on the tray.
    state.personRoom = kLivingRoom;
    r = plan("bring", {kMeal});
    EXPECT_FALSE(r.found);
    EXPECT_EQ(r.reason, QStringLiteral("the meal is not anywhere I can reach"));
}

TEST_F(PlannerTest, TakesAnObjectToAPlace)
{
    PlanResult r = plan("take", {kCup, kTable});
    ASSERT_TRUE(r.found);
    EXPECT_EQ(ops(r), (QList<Op>{Op::MoveTo, Op::Grasp, Op::MoveTo, Op::Put}));
    EXPECT_EQ(r.steps[2].arg, kTable);
    r = plan("take", {kPlate, kTable});
    ASSERT_TRUE(r.found);
    EXPECT_TRUE(r.steps.isEmpty()) << "the plate is already on the table";
}

TEST_F(PlannerTest, ClearsTheTableInAsFewTripsAsTheTrayAllows)
{
    state.where[kCup] = kTable; // cup, plate and newspaper on the table; the tray holds two
    const PlanResult r = plan("clear", {kTable, kWorktop});
    ASSERT_TRUE(r.found) << r.reason.toStdString();
    int trips = 0;
    PlanState s = state;
    for (const PlanStep& st : r.steps) {
        trips += st.op == Op::MoveTo && st.arg == kWorktop ? 1 : 0;
        ASSERT_TRUE(Planner::apply(st, world, s));
    }
    EXPECT_EQ(trips, 2);
    EXPECT_EQ(s.placeOf(kCup), kWorktop);
    EXPECT_EQ(s.placeOf(kPlate), kWorktop);
    EXPECT_EQ(s.placeOf(kPaper), kWorktop);
    EXPECT_EQ(s.onTray(), 0);
}

TEST_F(PlannerTest, ServesTheMealOnTheTrayWhenTheArmCannotHoldIt)
{
    state.robotPlace = kInKitchen;
    state.personRoom = kKitchen;
    const PlanResult r = plan("serve", {kMeal, kTable});
    ASSERT_TRUE(r.found) << r.reason.toStdString();
    EXPECT_EQ(ops(r), (QList<Op>{Op::Receive, Op::MoveTo, Op::Offer}));
    EXPECT_EQ(r.steps[1].arg, kTable);
    // A cup can wait on the table.
    EXPECT_EQ(ops(plan("serve", {kCup, kTable})), (QList<Op>{Op::MoveTo, Op::Grasp, Op::MoveTo, Op::Put}));
}

TEST_F(PlannerTest, APlanNoLongerHoldsWhenTheObjectWasMoved)
{
    const PlanResult r = plan("bring", {kCup});
    ASSERT_TRUE(r.found);
    EXPECT_TRUE(Planner::holds(r.steps, world, state));
    PlanState moved = state;
    moved.where[kCup] = kTable;
    EXPECT_FALSE(Planner::holds(r.steps, world, moved));
    moved.robotPlace = kSmallCupboard;
    const PlanResult again = Planner(domain, world).plan("bring", {kCup}, moved);
    ASSERT_TRUE(again.found);
    EXPECT_EQ(again.steps[0].arg, kTable);
}

TEST_F(PlannerTest, TheStateGivenIsNotChangedAndPlansRepeat)
{
    const PlanState before = state;
    const PlanResult a = plan("clear", {kTable, kWorktop});
    const PlanResult b = plan("clear", {kTable, kWorktop});
    EXPECT_TRUE(state == before);
    ASSERT_EQ(a.steps.size(), b.steps.size());
    for (int i = 0; i < a.steps.size(); ++i) {
        EXPECT_EQ(a.steps[i].op, b.steps[i].op);
        EXPECT_EQ(a.steps[i].arg, b.steps[i].arg);
    }
}

TEST_F(PlannerTest, PlanningAgainAfterEveryActionEnds)
{
    // The paper calls the planner again after every action: the domains must not start over.
    PlanState s = state;
    int plans = 0;
    for (PlanResult r = plan("bring", {kCup}); r.found && !r.steps.isEmpty();
         r = Planner(domain, world).plan("bring", {kCup}, s)) {
        ASSERT_TRUE(Planner::apply(r.steps.first(), world, s));
        ASSERT_LT(++plans, 10) << "the plan never gets shorter";
    }
    EXPECT_EQ(s.placeOf(kCup), kWithPerson);
    EXPECT_EQ(plans, 4);
}

TEST_F(PlannerTest, AnUnknownTaskOrWrongArgumentsIsRefused)
{
    EXPECT_FALSE(plan("juggle", {}).found);
    EXPECT_EQ(plan("juggle", {}).reason, QStringLiteral("I do not know how to juggle"));
    EXPECT_FALSE(plan("bring", {}).found);
}

TEST_F(PlannerTest, ADomainThatRecursesForeverStops)
{
    auto d = loadDomain(json(R"({"format":"teachshow-planning","version":1,"tasks":[
        {"task":"spin","methods":[{"name":"again","do":[["!go_to_person"],["spin"]]}]}]})"),
                        world, "spin.json");
    ASSERT_TRUE(d) << d.error().toStdString();
    const PlanResult r = Planner(*d, world).plan("spin", {}, state);
    EXPECT_FALSE(r.found);
    EXPECT_TRUE(r.reason.contains(QStringLiteral("too long"))) << r.reason.toStdString();
}

TEST_F(PlannerTest, OperatorsCheckWhatTheRobotCanDo)
{
    PlanState s = state;
    EXPECT_FALSE(Planner::apply({Op::Grasp, kCup, {}, {}, {}}, world, s))
        << "the robot is not at the worktop";
    s.robotPlace = kInKitchen;
    EXPECT_FALSE(Planner::apply({Op::Grasp, kMeal, {}, {}, {}}, world, s)) << "too hot for the arm";
    EXPECT_FALSE(Planner::apply({Op::MoveTo, kSofaSeat, {}, {}, {}}, world, s)) << "not a robot place";
    s.robotPlace = kWorktop;
    EXPECT_TRUE(Planner::apply({Op::Grasp, kCup, {}, {}, {}}, world, s));
    EXPECT_TRUE(Planner::apply({Op::Grasp, kGlass, {}, {}, {}}, world, s));
    s.where[kPlate] = kWorktop;
    EXPECT_FALSE(Planner::apply({Op::Grasp, kPlate, {}, {}, {}}, world, s)) << "the tray is full";
    EXPECT_TRUE(Planner::apply({Op::Put, kCup, {}, {}, {}}, world, s));
    EXPECT_EQ(s.placeOf(kCup), kWorktop);
    EXPECT_FALSE(Planner::apply({Op::Offer, kCup, {}, {}, {}}, world, s)) << "no longer on the tray";
}

TEST_F(PlannerTest, StepsReadAsSentences)
{
    EXPECT_EQ(stepText({Op::MoveTo, kWorktop, {}, {}, {}}, world),
              QStringLiteral("go to the Kitchen Worktop"));
    EXPECT_EQ(stepText({Op::MoveTo, kInKitchen, {}, {}, {}}, world), QStringLiteral("go into the Kitchen"));
    EXPECT_EQ(stepText({Op::Grasp, kCup, {}, {}, {}}, world),
              QStringLiteral("pick up the cup onto the tray"));
    EXPECT_EQ(stepText({Op::Offer, kPills, {}, {}, {}}, world),
              QStringLiteral("offer the pills box on the tray"));
}
