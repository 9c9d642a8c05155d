// The Show Me panel fits (issue 12 item 2): in the program's window at 1366x768, in each of the seven
// languages and at Bigger text, "Learn it" and "Test me" are in sight without scrolling, before and
// after learning, and learning does not make the window grow (it grew to 1699 px wide).
#include "gui/i18n/language.h"
#include "gui/main/mainwindow.h"
#include "gui/main/windowhost.h"
#include "gui/show/showmepanel.h"
#include "gui/style/style.h"
#include "showfixture.h"

#include <QAction>
#include <QApplication>
#include <QMenuBar>
#include <QPushButton>
#include <QTabWidget>
#include <QTest>
#include <gtest/gtest.h>

using namespace ts;
using test::ShowFixture;

namespace {

struct FitTest : testing::Test
{
    FitTest()
    {
        host = std::make_unique<gui::WindowHost>(f.session(), f.showMe(), language, QStringLiteral("none"));
        host->show();
        front();
    }
    ~FitTest() override
    {
        host.reset();
        EXPECT_TRUE(language.set(QStringLiteral("en")).ok());
        gui::style::apply(*qApp, 1.0);
    }
    gui::MainWindow& window() { return *host->window(); }
    gui::ShowMePanel* panel() { return window().findChild<gui::ShowMePanel*>(); }
    static void settle()
    {
        for (int i = 0; i < 6; ++i)
            QCoreApplication::processEvents();
    }
    /// The window at the smallest screen we design for, with Show Me in front.
    void front()
    {
        window().resize(1366, 768);
        window().panels()->setCurrentWidget(panel());
        settle();
    }
    void biggerText()
    {
        for (QAction* a : window().findChildren<QAction*>())
            if (a->shortcuts().contains(QKeySequence(QKeySequence::ZoomIn))) {
                a->trigger();
                settle();
                return;
            }
        ADD_FAILURE() << "no Bigger text";
    }
    /// The window is no larger than the screen and the button is wholly in sight: shown, inside the
    /// window, and not cut off by a scrolling area or anything else around it.
    void expectInSight(const char* where)
    {
        EXPECT_LE(window().width(), 1366) << where;
        EXPECT_LE(window().height(), 768) << where;
        for (const char* name : {"learnButton", "testButton"}) {
            auto* b = panel()->findChild<QPushButton*>(QString::fromLatin1(name));
            ASSERT_NE(b, nullptr) << name;
            EXPECT_TRUE(b->isVisibleTo(&window())) << where << " " << name;
            const QRect r(b->mapTo(&window(), QPoint(0, 0)), b->size());
            EXPECT_TRUE(window().rect().contains(r)) << where << " " << name;
            EXPECT_EQ(b->visibleRegion().boundingRect(), b->rect()) << where << " " << name;
        }
    }
    /// What the person is not doing, and cooking twice at the worktop, through the panel's buttons.
    void showAndLearn()
    {
        auto click = [&](const char* name) {
            QTest::mouseClick(panel()->findChild<QPushButton*>(QString::fromLatin1(name)), Qt::LeftButton);
        };
        click("negativeButton");
        f.walkTo("In the Hall");
        f.run(kMinute);
        click("finishButton");
        for (int i = 0; i < 2; ++i) { // the second time as "Show me more of this" does
            f.walkTo("Kitchen Worktop");
            ASSERT_TRUE(f.showMe().start(QStringLiteral("Preparing food with a long name")).ok());
            f.set("Microwave", true);
            f.run(kMinute);
            f.set("Microwave", false);
            click("finishButton"); // learning starts by itself, the check after it
        }
        settle();
    }

    ShowFixture f{test::at("2026-12-14 08:00")};
    gui::Language language;
    std::unique_ptr<gui::WindowHost> host;
};

} // namespace

TEST_F(FitTest, LearnItAndTestMeAreInSightAndLearningDoesNotWidenTheWindow)
{
    expectInSight("before learning");
    const QSize before = window().size();
    showAndLearn();
    ASSERT_TRUE(f.showMe().selfCheck().has_value());
    front();
    expectInSight("after learning");
    EXPECT_EQ(window().size(), before);
}

TEST_F(FitTest, InEveryLanguageAndAtBiggerText)
{
    showAndLearn(); // the longest the panel gets: messages, the check's sentences
    for (const gui::LanguageInfo& l : gui::Language::available()) {
        ASSERT_TRUE(language.set(l.code).ok());
        settle();
        front();
        expectInSight(l.code.toUtf8().constData());
        biggerText();
        front();
        expectInSight((l.code + QStringLiteral(" bigger")).toUtf8().constData());
        gui::style::apply(*qApp, 1.0);
    }
}
