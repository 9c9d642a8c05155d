#include "sim/clearancemap.h"
#include "sim/pathplanner.h"
#include "support/testdb.h"

#include <gtest/gtest.h>

using namespace ts;
using namespace ts::sim;

namespace {

struct PlannerTest : testing::Test
{
    HouseModel house = test::robotHouse();
    ClearanceMap map = ClearanceMap::forHouse(house);
    PathPlanner planner{map};

    QPointF place(int id) const { return {house.place(id)->x, house.place(id)->y}; }
};

} // namespace

TEST_F(PlannerTest, ClearanceIsTheDistanceToTheNearestWall)
{
    // The middle of the 1 m wide corridor (y -3.4 .. -2.4, walls 0.1 thick) is 0.45 m from either wall.
    EXPECT_NEAR(map.clearanceAt({1.6, -2.9}), 0.45, map.cellSize());
    EXPECT_EQ(map.clearanceAt({-3.0, -0.85}), 0.f); // inside the kitchen worktop
}

TEST_F(PlannerTest, PathsKeepTheRobotClearOfEverything)
{
    PlanOptions o;
    o.radius = 0.3;
    const Plan plan = planner.plan(place(5), place(44), o); // charging station to the bedroom
    ASSERT_TRUE(plan.ok());
    EXPECT_GT(plan.length(), 8.0); // it has to go down the corridor, not through the stairs
    for (qsizetype i = 1; i < plan.points.size(); ++i)
        EXPECT_TRUE(planner.lineClear(plan.points[i - 1], plan.points[i], 0.3, {})) << "segment " << i;
}

TEST_F(PlannerTest, SmoothingLeavesFewCorners)
{
    PlanOptions o;
    const Plan plan = planner.plan(place(14), place(15), o); // sofa area to the dining table: open floor
    ASSERT_TRUE(plan.ok());
    EXPECT_LE(plan.points.size(), 3);
}

TEST_F(PlannerTest, ABlockerInTheOnlyDoorwayMeansNoWay)
{
    PlanOptions o;
    o.blockers.append(Disk{{-1.6, -1.95}, 0.25}); // someone in the kitchen doorway
    const Plan plan = planner.plan(place(7), place(40), o);
    EXPECT_EQ(plan.failure, Plan::Failure::NoWay);
    o.blockers.clear();
    EXPECT_TRUE(planner.plan(place(7), place(40), o).ok());
}

TEST_F(PlannerTest, TooWideABodyCannotPassTheBathroomDoor)
{
    PlanOptions o;
    o.radius = 0.45;
    const Plan plan = planner.plan(place(43), {-1.0, -4.5}, o);
    EXPECT_FALSE(plan.ok());
}

TEST_F(PlannerTest, AGoalFieldAnswersLaterPlansAsCheaplyAsAStar)
{
    PlanOptions o;
    o.reusable = true;
    const Plan first = planner.plan(place(5), place(40), o);
    const Plan fromElsewhere = planner.plan(place(44), place(40), o);
    EXPECT_EQ(planner.searches(), 1u); // one field for the kitchen
    EXPECT_EQ(planner.cacheHits(), 1u);
    ASSERT_TRUE(first.ok());
    ASSERT_TRUE(fromElsewhere.ok());
    for (qsizetype i = 1; i < fromElsewhere.points.size(); ++i)
        EXPECT_TRUE(planner.lineClear(fromElsewhere.points[i - 1], fromElsewhere.points[i], 0.3, {}));
    planner.setCaching(false);
    const Plan fresh = planner.plan(place(44), place(40), o);
    EXPECT_EQ(planner.searches(), 2u);
    ASSERT_TRUE(fresh.ok());
    EXPECT_NEAR(fromElsewhere.length(), fresh.length(), 0.02 * fresh.length());
}

TEST_F(PlannerTest, AFieldKnowsWhereTheGoalCannotBeReachedFrom)
{
    PlanOptions o;
    o.reusable = true;
    o.radius = 0.42; // fits in the bathroom but not through its door
    EXPECT_EQ(planner.plan({-1.0, -4.5}, place(15), o).failure, Plan::Failure::NoWay);
    EXPECT_EQ(planner.plan({-1.3, -5.2}, place(15), o).failure, Plan::Failure::NoWay);
    EXPECT_EQ(planner.cacheHits(), 1u);
}
