// A window that keeps still (issue 12 item 2): at 1366x768 the toolbar's buttons do not move when the
// weekday's name changes, the house keeps its size when the robot says something long, and the window
// is no larger than the screen. (Every screen in every language: tests/gui/i18n/test_fit.cpp.)
#include "gui/house/housewidget.h"
#include "gui/main/screenshots.h"
#include "gui/main/timecontrols.h"
#include "guifixture.h"

#include <QPushButton>
#include <QTest>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;

namespace {

struct WindowFitTest : testing::Test
{
    WindowFitTest()
    {
        f.window().resize(1366, 768);
        f.window().show();
        settle();
    }
    static void settle()
    {
        for (int i = 0; i < 4; ++i)
            QCoreApplication::processEvents();
    }
    GuiFixture f{at("2026-12-14 10:00")}; // a Monday
};

} // namespace

TEST_F(WindowFitTest, TheWindowIsNoLargerThanTheSmallestScreen)
{
    EXPECT_LE(f.window().width(), 1366)
        << "left " << f.window().house()->parentWidget()->minimumSizeHint().width() << " time "
        << f.window().timeControls()->minimumSizeHint().width() << " right "
        << f.window().panels()->parentWidget()->minimumSizeHint().width() << " "
        << f.window().panels()->parentWidget()->minimumWidth();
    EXPECT_LE(f.window().height(), 768);
    EXPECT_LE(f.window().minimumSizeHint().width(), 1366);
    EXPECT_LE(f.window().minimumSizeHint().height(), 768);
}

TEST_F(WindowFitTest, ToolbarButtonsStayPutWhenTheWeekdayChanges)
{
    auto* pause = f.window().findChild<QPushButton*>(QStringLiteral("pause"));
    ASSERT_NE(pause, nullptr);
    const QPoint monday = pause->mapTo(&f.window(), QPoint(0, 0));
    ASSERT_TRUE(f.session().jumpTo(at("2026-12-16 10:00"))); // Wednesday, the longest English name
    f.session().runFor(kSecond);
    settle();
    EXPECT_EQ(pause->mapTo(&f.window(), QPoint(0, 0)), monday);
    ASSERT_TRUE(f.session().jumpTo(at("2026-12-19 10:00"))); // Saturday
    f.session().runFor(kSecond);
    settle();
    EXPECT_EQ(pause->mapTo(&f.window(), QPoint(0, 0)), monday);
}

TEST_F(WindowFitTest, TheHouseKeepsItsSizeWhenALongSentenceIsSaid)
{
    const QSize before = f.window().house()->size();
    emit f.session().said(
        QStringLiteral("Good afternoon. It is time for your medicine: two of the yellow pills with "
                       "a glass of water, and then please sit down on the sofa for a while, because "
                       "Irene is coming to visit you at three and she will bring the shopping and "
                       "the newspaper, so do not go out before she arrives."));
    settle();
    EXPECT_EQ(f.window().house()->size(), before);
}

TEST(ScreenSize, ReadsWidthByHeightAndRefusesNonsense)
{
    auto ok = gui::parseScreenSize(QStringLiteral("1366x768"));
    ASSERT_TRUE(ok.ok());
    EXPECT_EQ(*ok, QSize(1366, 768));
    EXPECT_EQ(*gui::parseScreenSize(QStringLiteral(" 1920X1080 ")), QSize(1920, 1080));
    auto bad = gui::parseScreenSize(QStringLiteral("big"));
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error(),
              QStringLiteral("--screen: \"big\" is not a screen size; give width x height in pixels, such "
                             "as 1366x768"));
    auto tiny = gui::parseScreenSize(QStringLiteral("10x10"));
    ASSERT_FALSE(tiny.ok());
    EXPECT_TRUE(tiny.error().contains(QStringLiteral("640x480 to 7680x4320")));
}
