#include "sim/houserenderer.h"
#include "simfixture.h"

#include <QImage>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::sim;

namespace {

// The robot's head (seen from above) is this colour, and it covers the robot's centre.
const QColor kRobotHead(0xCF, 0xD8, 0xDC);
// The person's head covers their centre when standing.
const QColor kPersonHead(0xF3, 0xD2, 0xB5);

bool near(QRgb a, const QColor& b, int tolerance = 14)
{
    return std::abs(qRed(a) - b.red()) <= tolerance && std::abs(qGreen(a) - b.green()) <= tolerance &&
           std::abs(qBlue(a) - b.blue()) <= tolerance;
}

struct RenderTest : test::SimFixture, testing::Test
{
    QRgb pixelAt(const QImage& image, const QPointF& world) const
    {
        const ViewTransform v = HouseRenderer::fittedView(house, image.size());
        const QPoint px = v.toPixel(world).toPoint();
        return image.pixel(px);
    }
};

} // namespace

TEST_F(RenderTest, TheRobotIsDrawnWhereItIs)
{
    const QPointF start = world->simRobot().position();
    QImage before = HouseRenderer().render(*world, 1000);
    ASSERT_FALSE(before.isNull());
    EXPECT_TRUE(near(pixelAt(before, start), kRobotHead)) << std::hex << pixelAt(before, start);

    const CommandStatus st = runCommand(world->robot().start(RobotCommand::moveTo(44))); // the bedroom
    ASSERT_EQ(st.state, CommandStatus::State::Succeeded);
    const QPointF now = world->simRobot().position();
    QImage after = HouseRenderer().render(*world, 1000);
    EXPECT_TRUE(near(pixelAt(after, now), kRobotHead)) << std::hex << pixelAt(after, now);
    EXPECT_FALSE(near(pixelAt(after, start), kRobotHead)); // no longer at the charging station
}

TEST_F(RenderTest, ThePersonAndAnActiveApplianceShow)
{
    ASSERT_TRUE(world->person().dragTo({1.0, -1.0}));
    const HouseSensor* kettle = house.sensor(51);
    QImage off = HouseRenderer().render(*world, 1000);
    EXPECT_TRUE(near(pixelAt(off, {1.0, -1.0}), kPersonHead)) << std::hex << pixelAt(off, {1.0, -1.0});
    ASSERT_TRUE(world->click({kettle->x, kettle->y}));
    HouseRenderer renderer;
    QImage on = renderer.render(*world, 1000);
    // The kettle's picture (wherever its tile had to go): a white tile when off, amber-tinted when on.
    QRectF tile;
    for (const PlacedThing& t : renderer.things(*world, HouseRenderer::fittedView(house, on.size())))
        if (t.sensorId == kettle->id)
            tile = t.tile;
    ASSERT_FALSE(tile.isEmpty());
    const QPoint inside(int(tile.left() + 4), int(tile.center().y()));
    const QRgb a = off.pixel(inside), b = on.pixel(inside);
    EXPECT_TRUE(near(a, QColor(255, 255, 255), 12)) << std::hex << a;
    EXPECT_TRUE(near(b, QColor(251, 229, 196), 12)) << std::hex << b;
}

TEST_F(RenderTest, TheViewMapsClicksBackToTheHouse)
{
    ViewTransform v = HouseRenderer::fittedView(house, QSize(1200, 900));
    const QPointF p(2.0, -1.0);
    EXPECT_LT(test::distance(v.toWorld(v.toPixel(p)), p), 1e-9);
    const QPointF anchor = v.toPixel(p);
    v.zoomBy(2.0, anchor);
    EXPECT_LT(test::distance(v.toWorld(anchor), p), 1e-9); // the point under the mouse stays put
    EXPECT_NEAR(v.zoom(), 2.0, 1e-12);
    v.panBy({30, -20});
    EXPECT_LT(test::distance(v.toPixel(p), anchor + QPointF(30, -20)), 1e-9);
    EXPECT_LT(test::distance(v.transform().map(p), v.toPixel(p)), 1e-9);
}
