// The house's objects in the simulation (issue 15): the simulated robot grasps, carries and puts down
// through the arm, the drawing shows them where they are (on the worktop, on the tray), and the person's
// clicks pick them up and put them down.
#include "core/house/houseobjects.h"
#include "sim/houserenderer.h"
#include "simfixture.h"

#include <QDir>
#include <gtest/gtest.h>

namespace ts {
namespace {

constexpr int kCup = 120, kWorktop = 46, kTable = 15;

struct SimObjectsTest : testing::Test
{
    test::SimFixture fx;
    double where(int object) const { return fx.world->arm().where(object); }
    quint64 start(RobotCommand c) { return fx.world->robot().start(c); }
};

TEST_F(SimObjectsTest, TheRobotFetchesTheCupAndCarriesItOnItsTray)
{
    ASSERT_EQ(fx.runCommand(start(RobotCommand::moveTo(kWorktop))).state, CommandStatus::State::Succeeded);
    fx.runFor(kSecond);
    ASSERT_EQ(fx.store->value(sensorid::kRobotPlace), double(kWorktop));
    const QPointF before = fx.world->objectPoint(kCup);
    ASSERT_EQ(fx.runCommand(start(RobotCommand::handle(RobotCommand::Kind::Grasp, kCup))).state,
              CommandStatus::State::Succeeded);
    EXPECT_EQ(where(kCup), houseobjects::kOnTray);
    EXPECT_EQ(fx.store->value(sensorid::kTrayFull), 1.0);
    EXPECT_LT(test::distance(fx.world->objectPoint(kCup), fx.world->simRobot().position()), 0.3);
    EXPECT_GT(test::distance(fx.world->objectPoint(kCup), before), 0.2);
    const quint64 drive = start(RobotCommand::moveTo(kTable));
    fx.runFor(5 * kSecond);
    EXPECT_LT(test::distance(fx.world->objectPoint(kCup), fx.world->simRobot().position()), 0.3)
        << "it travels with the robot";
    if (const QByteArray dir = qgetenv("TEACHSHOW_SCREENSHOTS"); !dir.isEmpty())
        sim::HouseRenderer()
            .render(*fx.world, 1200)
            .save(QDir(QString::fromLocal8Bit(dir)).filePath(QStringLiteral("house-carried-cup.png")));
    ASSERT_EQ(fx.runCommand(drive).state, CommandStatus::State::Succeeded);
    fx.runFor(kSecond);
    ASSERT_EQ(fx.runCommand(start(RobotCommand::handle(RobotCommand::Kind::Put, kCup))).state,
              CommandStatus::State::Succeeded);
    EXPECT_EQ(where(kCup), double(kTable));
    EXPECT_EQ(fx.store->value(sensorid::kTrayFull), 0.0);
}

TEST_F(SimObjectsTest, GraspingWhatIsNotThereFailsSayingWhere)
{
    const CommandStatus s = fx.runCommand(start(RobotCommand::handle(RobotCommand::Kind::Grasp, kCup)));
    EXPECT_EQ(s.state, CommandStatus::State::Failed);
    EXPECT_EQ(s.reason, QStringLiteral("the cup is not here: it is at the Kitchen worktop"));
}

TEST_F(SimObjectsTest, ThePersonPicksUpAndPutsDownByClicking)
{
    const QPointF cup = fx.world->objectPoint(kCup);
    EXPECT_EQ(fx.world->hitTest(cup).kind, sim::Hit::Kind::Object);
    ASSERT_TRUE(fx.world->click(cup));
    EXPECT_EQ(where(kCup), houseobjects::kWithPerson);
    const HouseFurniture* table = fx.house.furnitureByKey(QStringLiteral("dining_table"));
    const QPointF onTable((table->x0 + table->x1) / 2, (table->y0 + table->y1) / 2);
    EXPECT_EQ(fx.world->hitTest(onTable).kind, sim::Hit::Kind::Surface);
    ASSERT_TRUE(fx.world->click(onTable));
    EXPECT_EQ(where(kCup), double(kTable)) << "the dining table's place";
    const QPointF drawn = fx.world->objectPoint(kCup);
    EXPECT_TRUE(drawn.x() >= table->x0 && drawn.x() <= table->x1 && drawn.y() >= table->y0 &&
                drawn.y() <= table->y1);
    // Nothing in hand: clicking a table does nothing to objects.
    EXPECT_NE(fx.world->hitTest(onTable + QPointF(0.4, 0)).kind, sim::Hit::Kind::Surface);
}

TEST_F(SimObjectsTest, TheDrawingShowsTheCupWhereItIs)
{
    const sim::HouseRenderer renderer;
    const QImage atStart = renderer.render(*fx.world, 1200);
    ASSERT_TRUE(fx.world->arm().pickUp(kCup));
    ASSERT_TRUE(fx.world->arm().putDown(kCup, int(houseobjects::kOnTray)));
    fx.runFor(kSecond);
    const QImage carried = renderer.render(*fx.world, 1200);
    const sim::ViewTransform v = sim::HouseRenderer::fittedView(fx.house, atStart.size());
    const QPoint worktop =
        v.toPixel(houseobjects::restingPoint(fx.house, kWorktop, QStringLiteral("worktop_top"))).toPoint();
    const QPoint onTray = v.toPixel(fx.world->objectPoint(kCup)).toPoint();
    EXPECT_NE(atStart.pixel(worktop), carried.pixel(worktop)) << "the cup left the worktop";
    EXPECT_NE(atStart.pixel(onTray), carried.pixel(onTray)) << "and is drawn on the tray";
    if (const QByteArray dir = qgetenv("TEACHSHOW_SCREENSHOTS"); !dir.isEmpty())
        atStart.save(QDir(QString::fromLocal8Bit(dir)).filePath(QStringLiteral("house-objects.png")));
}

} // namespace
} // namespace ts
