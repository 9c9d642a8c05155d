// The things' pictures on the house (issue 12 item 1): each a tile a finger can hit, none on another,
// drawn as the thing it is, and hit exactly where drawn.
#include "core/house/shownnames.h"
#include "sim/houserenderer.h"
#include "sim/thingpainter.h"
#include "simfixture.h"

#include <QImage>
#include <QPainter>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::sim;

namespace {

struct ThingLayoutTest : test::SimFixture, testing::Test
{
    ViewTransform view(QSize size) const
    {
        ViewTransform v;
        v.fit(HouseRenderer::houseBounds(house), QSizeF(size));
        return v;
    }
};

} // namespace

TEST_F(ThingLayoutTest, EveryThingGetsAFingerSizedTileThatOverlapsNoOther)
{
    for (const bool names : {false, true}) {
        for (const QSize size : {QSize(560, 480), QSize(760, 560), QSize(1200, 900)}) {
            const ViewTransform v = view(size);
            const QList<PlacedThing> things =
                ThingLayout::layOut(*world, v, names, HouseRenderer::nameFont(v));
            ASSERT_EQ(things.size(), world->appliances().devices().size());
            for (qsizetype i = 0; i < things.size(); ++i) {
                const PlacedThing& a = things[i];
                EXPECT_GE(a.tile.width(), 44) << a.name.toStdString();
                EXPECT_GE(a.tile.height(), 44) << a.name.toStdString();
                EXPECT_TRUE(QRectF(QPointF(0, 0), v.viewport()).contains(a.tile) || a.doorway)
                    << a.name.toStdString();
                EXPECT_EQ(names, !a.nameBox.isEmpty());
                for (qsizetype k = i + 1; k < things.size(); ++k)
                    EXPECT_FALSE(a.tile.intersects(things[k].tile))
                        << a.name.toStdString() << " / " << things[k].name.toStdString() << " at "
                        << size.width();
                // What is drawn is what a click hits.
                EXPECT_EQ(ThingLayout::thingAt(things, a.tile.center()), a.sensorId) << a.name.toStdString();
            }
        }
    }
}

TEST_F(ThingLayoutTest, ThingsAreDrawnAsWhatTheyAre)
{
    auto look = [&](const char* name) {
        for (const Device& d : world->appliances().devices())
            if (d.name == QLatin1String(name))
                return lookOf(d);
        return QStringLiteral("(missing)");
    };
    EXPECT_EQ(look("TV"), QStringLiteral("tv"));
    EXPECT_EQ(look("Kettle"), QStringLiteral("kettle"));
    EXPECT_EQ(look("Microwave"), QStringLiteral("microwave"));
    EXPECT_EQ(look("Microwave door"), QStringLiteral("microwave"));
    EXPECT_EQ(look("Fridge"), QStringLiteral("fridge"));
    EXPECT_EQ(look("Cooker"), QStringLiteral("cooker"));
    EXPECT_EQ(look("Doorbell"), QStringLiteral("doorbell"));
    EXPECT_EQ(look("Table lamp"), QStringLiteral("lamp"));
    EXPECT_EQ(look("Living room lamp"), QStringLiteral("lamp"));
    EXPECT_EQ(look("Front door"), QStringLiteral("door"));
    EXPECT_EQ(look("Water Pipe Sink Hot"), QStringLiteral("tap"));
    EXPECT_EQ(look("Shower"), QStringLiteral("shower"));
    EXPECT_EQ(look("Toilet flush"), QStringLiteral("toilet"));
    EXPECT_EQ(look("Desk drawer top"), QStringLiteral("drawer"));
    EXPECT_EQ(look("Wardrobe door left"), QStringLiteral("cupboard"));
    EXPECT_EQ(look("Sockets"), QStringLiteral("plug"));
}

TEST_F(ThingLayoutTest, OnAndOffLookDifferent)
{
    // Every picture changes when its thing is switched (state is visible, not only by a glow around it).
    for (const QString& look : housefile::thingLooks()) {
        QImage off(60, 60, QImage::Format_ARGB32), on(60, 60, QImage::Format_ARGB32);
        off.fill(Qt::white);
        on.fill(Qt::white);
        {
            QPainter p(&off);
            paintThing(p, look, QRectF(8, 8, 44, 44), false, thingColour(QStringLiteral("power")), false);
        }
        {
            QPainter p(&on);
            paintThing(p, look, QRectF(8, 8, 44, 44), true, thingColour(QStringLiteral("power")), false);
        }
        int differ = 0;
        for (int y = 0; y < 60; ++y)
            for (int x = 0; x < 60; ++x)
                differ += off.pixel(x, y) != on.pixel(x, y);
        EXPECT_GT(differ, 100) << look.toStdString();
    }
}

TEST_F(ThingLayoutTest, TheRenderedPictureShowsTheTvOnWhereItsTileIs)
{
    const int tv = 49;
    HouseRenderer r;
    const QImage before = r.render(*world, 900);
    ASSERT_TRUE(world->toggle(tv).ok());
    const QImage after = r.render(*world, 900);
    const ViewTransform v = HouseRenderer::fittedView(house, before.size());
    QRectF tile;
    for (const PlacedThing& t : r.things(*world, v))
        if (t.sensorId == tv)
            tile = t.tile;
    ASSERT_FALSE(tile.isEmpty());
    int differ = 0;
    for (int y = int(tile.top()); y < int(tile.bottom()); ++y)
        for (int x = int(tile.left()); x < int(tile.right()); ++x)
            differ += before.pixel(x, y) != after.pixel(x, y);
    EXPECT_GT(differ, 200);
}
