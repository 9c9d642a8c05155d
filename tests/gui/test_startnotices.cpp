// What the house says as it starts (a technician's planning file left out, nothing that can be fetched,
// its time moved backwards) reaches the window's person: a box that leaves the window usable, shown once,
// not again when the window is rebuilt for another language. Before, only `teachshow simulate` printed it.
#include "gui/i18n/language.h"
#include "gui/main/mainwindow.h"
#include "gui/main/windowhost.h"
#include "gui/session/session.h"
#include "gui/show/showme.h"
#include "support/testdb.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QMessageBox>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace ts::gui {
namespace {

QList<QMessageBox*> startBoxes()
{
    QList<QMessageBox*> out;
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w);
            box && box->objectName() == QLatin1String("startNotices"))
            if (box->isVisible())
                out << box;
    return out;
}

struct StartNoticesTest : testing::Test
{
    /// The window as the program opens it, with `planning` (a folder of technicians' domain files).
    void open(const QString& planning)
    {
        SessionOptions options;
        options.runtime.planningFolder = planning;
        session = std::make_unique<Session>(*house.db, *house.store, house.clock, house.house, options);
        ASSERT_TRUE(session->open().ok());
        showMe = std::make_unique<ShowMe>(*session);
        host = std::make_unique<WindowHost>(*session, *showMe, language, QStringLiteral("none"));
        host->show();
    }
    ~StartNoticesTest() override
    {
        host.reset();
        EXPECT_TRUE(language.set(QStringLiteral("en")).ok());
    }

    test::HouseFixture house{test::at("2026-12-14 09:00")};
    QTemporaryDir dir;
    Language language;
    std::unique_ptr<Session> session;
    std::unique_ptr<ShowMe> showMe;
    std::unique_ptr<WindowHost> host;
};

TEST_F(StartNoticesTest, APlanningFileLeftOutIsToldInTheWindowOnce)
{
    ASSERT_TRUE(QDir().mkpath(dir.filePath(QStringLiteral("planning"))));
    QFile bad(dir.filePath(QStringLiteral("planning/kitchen <b>tasks.json")));
    ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
    bad.write("{ \"domain\": ");
    bad.close();
    open(dir.filePath(QStringLiteral("planning")));
    ASSERT_FALSE(session->runtime().notices().isEmpty());

    const QList<QMessageBox*> boxes = startBoxes();
    ASSERT_EQ(boxes.size(), 1);
    QMessageBox* box = boxes.first();
    EXPECT_TRUE(box->text().contains(QStringLiteral("A planning file was left out")))
        << box->text().toStdString();
    EXPECT_TRUE(box->text().contains(QStringLiteral("kitchen <b>tasks.json"))) << "the name as written";
    EXPECT_EQ(box->textFormat(), Qt::PlainText);
    EXPECT_FALSE(box->isModal()) << "the house runs and the window answers meanwhile";
    EXPECT_EQ(box->parentWidget(), host->window());

    box->close(); // as the person does with OK or Escape
    QApplication::processEvents();
    EXPECT_TRUE(language.set(QStringLiteral("fr")).ok()); // the window is rebuilt
    QApplication::processEvents();
    EXPECT_TRUE(startBoxes().isEmpty()) << "said once, not at every rebuild";
}

TEST_F(StartNoticesTest, AFolderOfBadFilesFitsTheScreen)
{
    ASSERT_TRUE(QDir().mkpath(dir.filePath(QStringLiteral("planning"))));
    for (int i = 0; i < 40; ++i) {
        QFile bad(dir.filePath(QStringLiteral("planning/broken %1.json").arg(i, 2, 10, QLatin1Char('0'))));
        ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
        bad.write("[");
    }
    open(dir.filePath(QStringLiteral("planning")));
    ASSERT_EQ(session->runtime().notices().size(), 40);
    const QList<QMessageBox*> boxes = startBoxes();
    ASSERT_EQ(boxes.size(), 1);
    const QString text = boxes.first()->text();
    EXPECT_TRUE(text.contains(QStringLiteral("broken 00.json"))) << text.toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("broken 04.json"))) << "four are shown";
    EXPECT_TRUE(text.contains(QStringLiteral("… and 36 more (teachshow simulate lists them all).")))
        << text.toStdString();
    EXPECT_LE(boxes.first()->sizeHint().height(), 768) << "it fits the smallest screen";
}

TEST_F(StartNoticesTest, NothingToSayShowsNoBox)
{
    open(dir.filePath(QStringLiteral("no planning folder here")));
    EXPECT_TRUE(session->runtime().notices().isEmpty());
    EXPECT_TRUE(startBoxes().isEmpty());
    EXPECT_EQ(host->window()->showStartNotices({}), nullptr);
}

} // namespace
} // namespace ts::gui
