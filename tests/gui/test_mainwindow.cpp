// The main window: time controls, clicks on the house, large type and big targets, plain words.
#include "gui/house/housewidget.h"
#include "gui/main/timecontrols.h"
#include "guifixture.h"
#include "teachdriver.h"

#include <QAbstractButton>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTabWidget>
#include <QTest>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;

struct MainWindowTest : testing::Test
{
    GuiFixture f{at("2026-12-14 10:00")};
};

TEST_F(MainWindowTest, PauseAndSpeedsDriveTheClock)
{
    auto* pause = f.window().findChild<QPushButton*>(QStringLiteral("pause"));
    auto* fast = f.window().findChild<QPushButton*>(QStringLiteral("speed600"));
    ASSERT_NE(pause, nullptr);
    ASSERT_NE(fast, nullptr);
    QTest::mouseClick(fast, Qt::LeftButton);
    EXPECT_EQ(f.session().speed(), 600);
    QTest::mouseClick(pause, Qt::LeftButton);
    EXPECT_TRUE(f.session().isPaused());
    QTest::mouseClick(pause, Qt::LeftButton);
    EXPECT_FALSE(f.session().isPaused());
}

TEST_F(MainWindowTest, GoToATimeMovesTheClockOn)
{
    auto* time = f.window().findChild<QLineEdit*>(QStringLiteral("jumpTime"));
    ASSERT_NE(time, nullptr);
    QTest::keyClicks(time, QStringLiteral("11:59"));
    QTest::mouseClick(f.window().findChild<QPushButton*>(QStringLiteral("jump")), Qt::LeftButton);
    EXPECT_GE(f.now(), at("2026-12-14 11:59"));
    EXPECT_LT(f.now(), at("2026-12-14 12:00"));
    time->clear();
    QTest::keyClicks(time, QStringLiteral("9am"));
    QTest::mouseClick(f.window().findChild<QPushButton*>(QStringLiteral("jump")), Qt::LeftButton);
    EXPECT_GE(f.now(), at("2026-12-15 09:00")) << "a time already past today is tomorrow's";
    const Millis before = f.now();
    time->clear();
    QTest::keyClicks(time, QStringLiteral("27:00"));
    EXPECT_FALSE(f.window().timeControls()->jump());
    EXPECT_EQ(f.now(), before);
}

TEST_F(MainWindowTest, ClickingAnApplianceSwitchesIt)
{
    const int tv = sensorId(f.house.house, QStringLiteral("TV"));
    const sim::Device* device = f.world().appliances().device(tv);
    ASSERT_NE(device, nullptr);
    EXPECT_EQ(f.house.store->value(tv).value_or(-1), 0);
    f.window().house()->clickAt(f.window().house()->toPixel(device->at));
    f.session().runFor(kSecond);
    EXPECT_EQ(f.house.store->value(tv).value_or(-1), 1);
}

TEST_F(MainWindowTest, ClickingTheFloorWalksThePersonThere)
{
    // The middle of the bedroom: open floor (a click on a thing's picture switches the thing instead).
    const int bedroom = placeId(f.house.house, QStringLiteral("In the Bedroom"));
    const HousePlace* p = f.house.house.place(bedroom);
    ASSERT_NE(p, nullptr);
    const QPointF target(p->x, p->y);
    ASSERT_EQ(f.window().house()->thingAt(f.window().house()->toPixel(target)), 0);
    f.window().house()->clickAt(f.window().house()->toPixel(target));
    f.session().runFor(40 * kSecond);
    const QPointF at = f.world().person().position();
    EXPECT_LT(std::hypot(at.x() - target.x(), at.y() - target.y()), 0.6);
}

TEST_F(MainWindowTest, BigTargetsAndLargeType)
{
    EXPECT_GE(QApplication::font().pointSizeF(), 14.0);
    TeachDriver d(f.window());
    d.openNew();
    for (QWidget* top : {static_cast<QWidget*>(&f.window()), static_cast<QWidget*>(&d.wizard())}) {
        for (QPushButton* b : top->findChildren<QPushButton*>()) {
            if (!b->isVisible())
                continue;
            EXPECT_GE(b->height(), 44) << b->objectName().toStdString() << " " << b->text().toStdString();
        }
    }
}

TEST_F(MainWindowTest, NoJargonOnTheMainPath)
{
    TeachDriver d(f.window());
    d.openNew();
    const QStringList jargon = {QStringLiteral("precondition"), QStringLiteral("SQL"),
                                QStringLiteral("sensor id"), QStringLiteral("semantic")};
    auto check = [&](QWidget* root) {
        for (QLabel* l : root->findChildren<QLabel*>()) {
            if (!l->isVisible())
                continue;
            for (const QString& word : jargon)
                EXPECT_FALSE(l->text().contains(word, Qt::CaseInsensitive)) << l->text().toStdString();
        }
        for (QAbstractButton* b : root->findChildren<QAbstractButton*>()) {
            if (!b->isVisible())
                continue;
            for (const QString& word : jargon)
                EXPECT_FALSE(b->text().contains(word, Qt::CaseInsensitive)) << b->text().toStdString();
        }
    };
    check(&f.window());
    for (int page : {gui::TeachWizard::What, gui::TeachWizard::When}) {
        if (page == gui::TeachWizard::When) {
            d.say(QStringLiteral("Hello"));
            ASSERT_TRUE(d.next());
        }
        check(d.wizard().currentPage());
    }
}

TEST_F(MainWindowTest, APanelCanBeAdded)
{
    auto* panel = new QLabel(QStringLiteral("Show Me"));
    const int index = f.window().addPanel(panel, QStringLiteral("Show Me"));
    EXPECT_EQ(f.window().panels()->widget(index), panel);
}
