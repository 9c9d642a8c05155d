// The house a carer can see (issue 12 items 1 and 7): clicking the picture of the TV switches it (and
// does not walk the resident onto it), the "Things in this room" list switches things from the
// keyboard, names show under the pictures on request, and the wizard's lists use the names a carer
// knows, sorted, with every thing under "The whole house".
#include "gui/house/housewidget.h"
#include "gui/house/thingspanel.h"
#include "gui/models/thingsmodel.h"
#include "guifixture.h"
#include "teachdriver.h"

#include <QAbstractItemModelTester>
#include <QCheckBox>
#include <QComboBox>
#include <QListView>
#include <QTest>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;

namespace {

struct HouseThingsTest : testing::Test
{
    HouseThingsTest()
    {
        f.window().resize(1366, 768);
        f.window().show();
        QCoreApplication::processEvents();
    }
    gui::HouseWidget& house() { return *f.window().house(); }
    gui::ThingsPanel& panel() { return *f.window().findChild<gui::ThingsPanel*>(QStringLiteral("things")); }
    double value(int id) { return f.house.store->value(id).value_or(-1); }

    GuiFixture f{at("2026-12-14 10:00")};
};

QStringList items(const QComboBox* c)
{
    QStringList list;
    for (int i = 0; i < c->count(); ++i)
        list << c->itemText(i);
    return list;
}

} // namespace

TEST_F(HouseThingsTest, ClickingTheTvPictureSwitchesItAndDoesNotWalkTheResidentThere)
{
    const int tv = sensorId(f.house.house, QStringLiteral("TV"));
    const QRectF tile = house().thingTile(tv);
    ASSERT_FALSE(tile.isEmpty());
    EXPECT_GE(tile.width(), 44);
    EXPECT_GE(tile.height(), 44);
    const QPointF before = f.world().person().position();
    // A press and release near the tile's edge: the whole picture is the target, not a dot in it.
    QTest::mouseClick(&house(), Qt::LeftButton, {}, (tile.topLeft() + QPointF(4, 4)).toPoint());
    f.session().runFor(5 * kSecond);
    EXPECT_EQ(value(tv), 1);
    const QPointF after = f.world().person().position();
    EXPECT_LT(std::hypot(after.x() - before.x(), after.y() - before.y()), 0.05) << "the resident walked";
    QTest::mouseClick(&house(), Qt::LeftButton, {}, tile.center().toPoint());
    f.session().runFor(kSecond);
    EXPECT_EQ(value(tv), 0);
}

TEST_F(HouseThingsTest, TheKettleMicrowaveAndDoorbellEachHaveTheirOwnPicture)
{
    for (const char* name :
         {"Kettle", "Microwave", "Doorbell", "Fridge", "Cooker", "Toaster", "Coffee Machine"}) {
        const int id = sensorId(f.house.house, QLatin1String(name));
        const QRectF tile = house().thingTile(id);
        ASSERT_FALSE(tile.isEmpty()) << name;
        EXPECT_EQ(house().thingAt(tile.center()), id) << name;
    }
}

TEST_F(HouseThingsTest, TheListSwitchesThingsFromTheKeyboard)
{
    QAbstractItemModelTester tester(panel().model(), QAbstractItemModelTester::FailureReportingMode::Fatal);
    QComboBox* rooms = panel().rooms();
    EXPECT_EQ(rooms->itemText(0), QStringLiteral("The whole house"));
    const int living = rooms->findText(QStringLiteral("Living room"));
    ASSERT_GE(living, 0) << items(rooms).join(QStringLiteral(", ")).toStdString();
    rooms->setCurrentIndex(living);
    gui::ThingsModel* model = panel().model();
    const int tv = sensorId(f.house.house, QStringLiteral("TV"));
    const int row = model->rowOf(tv);
    ASSERT_GE(row, 0);
    const QModelIndex index = model->index(row);
    EXPECT_EQ(index.data(Qt::AccessibleTextRole).toString(), QStringLiteral("TV: Off"));
    QListView* list = panel().list();
    list->setFocus();
    list->setCurrentIndex(index);
    QTest::keyClick(list, Qt::Key_Space);
    f.session().runFor(kSecond);
    EXPECT_EQ(value(tv), 1);
    EXPECT_EQ(index.data(Qt::CheckStateRole).toInt(), Qt::Checked);
    EXPECT_EQ(index.data(Qt::AccessibleTextRole).toString(), QStringLiteral("TV: On"));
    // A click on the picture is seen in the list too.
    QTest::mouseClick(&house(), Qt::LeftButton, {}, house().thingTile(tv).center().toPoint());
    EXPECT_EQ(value(tv), 0);
    EXPECT_EQ(model->index(model->rowOf(tv)).data(Qt::CheckStateRole).toInt(), Qt::Unchecked);
}

TEST_F(HouseThingsTest, TheWholeHouseListsEveryThingSortedDoorbellIncluded)
{
    QComboBox* rooms = panel().rooms();
    rooms->setCurrentIndex(0);
    gui::ThingsModel* model = panel().model();
    EXPECT_EQ(model->rowCount(), f.world().appliances().devices().size());
    EXPECT_GE(model->rowOf(sensorId(f.house.house, QStringLiteral("Doorbell"))), 0);
    for (int r = 1; r < model->rowCount(); ++r)
        EXPECT_LE(model->index(r - 1).data().toString().localeAwareCompare(model->index(r).data().toString()),
                  0);
    QStringList roomNames = items(rooms).mid(1);
    QStringList sorted = roomNames;
    std::sort(sorted.begin(), sorted.end(),
              [](const QString& a, const QString& b) { return a.localeAwareCompare(b) < 0; });
    EXPECT_EQ(roomNames, sorted);
}

TEST_F(HouseThingsTest, NamesShowUnderThePicturesWhenAsked)
{
    QCheckBox* names = panel().namesSwitch();
    names->setChecked(false);
    EXPECT_FALSE(house().showNames());
    names->setFocus();
    QTest::keyClick(names, Qt::Key_Space);
    EXPECT_TRUE(house().showNames());
    EXPECT_EQ(names->focusPolicy() & Qt::TabFocus, Qt::TabFocus);
    const QImage shown = house().grab().toImage();
    names->setChecked(false);
    const QImage hidden = house().grab().toImage();
    EXPECT_NE(shown, hidden);
}

TEST_F(HouseThingsTest, TheWizardUsesTheNamesACarerKnowsSorted)
{
    TeachDriver d(f.window());
    d.openNew();
    d.say(QStringLiteral("Hello"));
    ASSERT_TRUE(d.next());
    d.category(gui::WhenPage::House);
    auto* room = d.wizard().currentPage()->findChild<QComboBox*>(QStringLiteral("roomCombo"));
    auto* sensor = d.wizard().currentPage()->findChild<QComboBox*>(QStringLiteral("sensorCombo"));
    ASSERT_TRUE(room && sensor);
    EXPECT_EQ(room->itemText(0), QStringLiteral("The whole house"));
    room->setCurrentIndex(0);
    const QStringList all = items(sensor);
    EXPECT_TRUE(all.contains(QStringLiteral("Doorbell"))) << all.join(QStringLiteral(", ")).toStdString();
    EXPECT_TRUE(all.contains(QStringLiteral("TV")));
    EXPECT_GE(all.size(), 50);
    QStringList sorted = all;
    std::sort(sorted.begin(), sorted.end(),
              [](const QString& a, const QString& b) { return a.localeAwareCompare(b) < 0; });
    EXPECT_EQ(all, sorted);
    auto* where = d.wizard().currentPage()->findChild<QComboBox*>(QStringLiteral("whereCombo"));
    ASSERT_NE(where, nullptr);
    const QStringList shown = all + items(where) + items(room);
    for (const QString& s : shown)
        for (const char* internal : {"Seatplace", "ChargingStation", "Sofa Seat ", "TV location", "Pipe"})
            EXPECT_FALSE(s.contains(QLatin1String(internal))) << s.toStdString();
}
