// File > Settings: how long the detailed sensor log is kept, chosen with the keyboard alone, saved in the
// house's database and still chosen after the program is closed and started again.
#include "core/house/houseinstaller.h"
#include "gui/main/mainwindow.h"
#include "gui/main/settingsdialog.h"
#include "gui/session/session.h"
#include "support/testdb.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

namespace ts {
namespace {

/// The program as it starts: a database file, the house installed, a session and the window.
struct Program
{
    explicit Program(const QString& path)
        : db(Database::open(path).value()), clock(Clock::stepped(test::at("2026-12-14 08:00"))),
          house(test::robotHouse())
    {
    }
    bool start()
    {
        store = ts::test::openStore(*db, clock);
        if (!houseinstaller::install(*db, *store, house).ok())
            return false;
        session = std::make_unique<gui::Session>(*db, *store, clock, house);
        if (!session->open().ok())
            return false;
        window = std::make_unique<gui::MainWindow>(*session, QStringLiteral("none"));
        window->show();
        return true;
    }
    gui::SettingsDialog* openSettings()
    {
        QAction* a = window->findChild<QAction*>(QStringLiteral("settingsAction"));
        EXPECT_NE(a, nullptr);
        EXPECT_FALSE(a->shortcut().isEmpty()) << "reachable from the keyboard";
        a->trigger();
        return window->findChild<gui::SettingsDialog*>(QStringLiteral("settingsDialog"));
    }

    std::unique_ptr<Database> db;
    Clock clock;
    HouseModel house;
    std::unique_ptr<SensorStore> store;
    std::unique_ptr<gui::Session> session;
    std::unique_ptr<gui::MainWindow> window;
};

TEST(SettingsTest, TheChosenPeriodIsKeptAcrossARestart)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("house.db"));
    {
        Program p(path);
        ASSERT_TRUE(p.start());
        EXPECT_EQ(p.session->retention().period(), 0) << "kept for ever until someone chooses";
        gui::SettingsDialog* d = p.openSettings();
        ASSERT_NE(d, nullptr);
        auto* keep = d->findChild<QComboBox*>(QStringLiteral("keepLog"));
        ASSERT_NE(keep, nullptr);
        EXPECT_EQ(keep->currentData().toLongLong(), 0);
        EXPECT_EQ(keep->count(), 5);
        // Keyboard only: the list has the focus; Home goes to "7 days", Down to "30 days", Enter is OK.
        QApplication::setActiveWindow(d);
        keep->setFocus();
        QTest::keyClick(keep, Qt::Key_Home);
        QTest::keyClick(keep, Qt::Key_Down);
        EXPECT_EQ(d->chosenPeriod(), 30 * kDay);
        QTest::keyClick(d, Qt::Key_Return);
        EXPECT_FALSE(d->isVisible());
        EXPECT_EQ(p.session->retention().period(), 30 * kDay);
    }
    {
        Program again(path);
        ASSERT_TRUE(again.start());
        EXPECT_EQ(again.session->retention().period(), 30 * kDay);
        gui::SettingsDialog* d = again.openSettings();
        ASSERT_NE(d, nullptr);
        EXPECT_EQ(d->findChild<QComboBox*>(QStringLiteral("keepLog"))->currentText(),
                  gui::SettingsDialog::tr("%n days", nullptr, 30));
        // Cancel (Escape) changes nothing.
        auto* keep = d->findChild<QComboBox*>(QStringLiteral("keepLog"));
        keep->setFocus();
        QTest::keyClick(keep, Qt::Key_End);
        QTest::keyClick(d, Qt::Key_Escape);
        EXPECT_EQ(again.session->retention().period(), 30 * kDay);
    }
}

} // namespace
} // namespace ts
