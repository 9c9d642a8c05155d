// The clearance grid stays bounded (issue 11, item 11): a house at +-1000 m took 6.3 GB after 200 s.
// House files now refuse more than 100 m across (the catalogue's house-41); a house made in code that
// is larger gets coarser cells, and building its map and planning in it runs in a child process
// limited to 1 GB and 60 s of CPU (before: 6.3 GB). The grid's values are unchanged for the robot house.
#include "sim/clearancemap.h"
#include "sim/pathplanner.h"
#include "support/testdb.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

using namespace ts;
using namespace ts::sim;

namespace {

TEST(ClearanceBounded, AHouseTwoKilometresAcrossGetsABoundedGrid)
{
    HouseModel house = test::robotHouse();
    house.walls.append({QPointF(-1000, -1000), QPointF(1000, -1000), 0.1});
    house.walls.append({QPointF(1000, -1000), QPointF(1000, 1000), 0.1});
    const auto child = [&] {
        const rlimit mem{rlim_t(1024) << 20, rlim_t(1024) << 20};
        const rlimit cpu{60, 60};
        setrlimit(RLIMIT_AS, &mem);
        setrlimit(RLIMIT_CPU, &cpu);
        const ClearanceMap map = ClearanceMap::forHouse(house);
        PathPlanner planner(map);
        PlanOptions o;
        o.reusable = true;
        const Plan plan = planner.plan({200, 200}, {600, 600}, o);
        const bool bounded = qint64(map.width()) * map.height() <= 4'000'000;
        std::exit(bounded && plan.ok() ? 0 : 1);
    };
    EXPECT_EXIT(child(), testing::ExitedWithCode(0), "");
}

TEST(ClearanceBounded, EachCellIsTheExactDistanceInTheRobotHouse)
{
    const HouseModel house = test::robotHouse();
    const ClearanceMap map = ClearanceMap::forHouse(house);
    EXPECT_DOUBLE_EQ(map.cellSize(), 0.05);
    for (int y = 0; y < map.height(); y += 3)
        for (int x = 0; x < map.width(); x += 3)
            ASSERT_EQ(map.clearance({x, y}), map.exactClearance({x, y})) << x << "," << y;
}

} // namespace
