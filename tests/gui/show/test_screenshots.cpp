// Screenshots of the Show Me panel for docs/screenshots/ (recording, nested, test me with a green
// bar). Written only when TEACHSHOW_SCREENSHOTS names a folder; the shots' conditions are checked
// every run, so the pictures show what the test says they show.
#include "gui/main/mainwindow.h"
#include "gui/show/confidencebar.h"
#include "gui/show/showmepanel.h"
#include "gui/show/testview.h"
#include "showfixture.h"

#include <QDir>
#include <QLineEdit>
#include <QPushButton>
#include <QTabWidget>
#include <QTest>
#include <gtest/gtest.h>

using namespace ts;

namespace {
void shoot(QWidget& w, const char* name)
{
    const QString dir = qEnvironmentVariable("TEACHSHOW_SCREENSHOTS");
    QCoreApplication::processEvents();
    const QImage image = w.grab().toImage();
    EXPECT_FALSE(image.isNull());
    if (!dir.isEmpty()) {
        EXPECT_TRUE(image.save(QDir(dir).filePath(QString::fromLatin1(name))));
    }
}
} // namespace

TEST(ShowMeScreens, RecordingNestedAndTestMe)
{
    test::ShowFixture f(test::at("2026-12-14 08:00"));
    gui::MainWindow window(f.session());
    auto* panel = new gui::ShowMePanel(f.showMe());
    window.showPanel(window.panels()->widget(window.addPanel(panel, QStringLiteral("Show me"))));
    window.resize(1600, 1000);
    window.show();
    auto click = [&](const char* name) {
        QTest::mouseClick(panel->findChild<QPushButton*>(QString::fromLatin1(name)), Qt::LeftButton);
    };
    auto type = [&](const QString& text) {
        auto* e = panel->findChild<QLineEdit*>(QStringLiteral("activityName"));
        e->clear();
        e->insert(text);
    };

    f.sit("Sofa Seat 1");
    f.set("TV", true);
    click("negativeButton");
    f.run(2 * kMinute);
    f.set("TV", false);
    f.stand();
    f.walkTo("In the Hall");
    click("finishButton");

    f.walkTo("Kitchen Worktop");
    type(QStringLiteral("Preparing food"));
    click("startButton");
    f.set("Microwave", true);
    f.run(95 * kSecond);
    ASSERT_TRUE(f.showMe().recorder().isRecording());
    shoot(window, "showme-recording.png");

    type(QStringLiteral("Making a hot drink"));
    click("startButton");
    f.set("Kettle", true);
    f.run(40 * kSecond);
    ASSERT_EQ(f.showMe().recorder().labels().size(), 2);
    shoot(window, "showme-nested.png");

    click("finishButton");
    f.set("Kettle", false);
    f.run(kMinute);
    f.set("Microwave", false);
    click("finishButton");
    ASSERT_EQ(f.showMe().recogniser().modelCount(), 2);

    click("testButton");
    f.walkTo("In the Hall");
    f.run(kMinute);
    f.walkTo("Kitchen Worktop");
    f.set("Microwave", true);
    f.run(kMinute);
    const int food = f.showMe().activities().findByName(QStringLiteral("Preparing food"))->id;
    ASSERT_TRUE(panel->testView()->bar(food)->isRecognised());
    QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("why_%1").arg(food)), Qt::LeftButton);
    shoot(window, "showme-testme.png");
}
