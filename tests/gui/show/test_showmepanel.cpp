// The Show Me panel driven as a person would (offscreen): start, nest, finish, learn, test me with the
// bars turning green, "Why?", the recordings list, and every refusal changing nothing.
#include "gui/main/mainwindow.h"
#include "gui/show/confidencebar.h"
#include "gui/show/confidencechart.h"
#include "gui/show/recordinglistmodel.h"
#include "gui/show/rulesdialog.h"
#include "gui/show/showmepanel.h"
#include "gui/show/testview.h"
#include "showfixture.h"

#include <QAbstractItemModelTester>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPushButton>
#include <QSet>
#include <QTabWidget>
#include <QTest>
#include <QTreeWidget>
#include <gtest/gtest.h>

using namespace ts;
using test::ShowFixture;

namespace {

struct PanelTest : testing::Test
{
    ShowFixture f{test::at("2026-12-14 08:00")};
    gui::ShowMePanel panel{f.showMe()};

    template <typename T> T* find(const char* name) const
    {
        T* w = panel.findChild<T*>(QString::fromLatin1(name));
        EXPECT_NE(w, nullptr) << name;
        return w;
    }
    void click(const char* name) { QTest::mouseClick(find<QPushButton>(name), Qt::LeftButton); }
    void type(const QString& text)
    {
        auto* e = find<QLineEdit>("activityName");
        e->clear();
        e->insert(text);
    }
    int activityCount() { return int(f.showMe().activities().all().size()); }
    int recordingCount() { return int(f.showMe().recorder().recordings().size()); }
    int levelDepth() const
    {
        auto* tree = panel.findChild<QTreeWidget*>(QStringLiteral("levels"));
        int depth = 0;
        for (QTreeWidgetItem* i = tree->topLevelItem(0); i; i = i->childCount() ? i->child(0) : nullptr)
            ++depth;
        return depth;
    }
    void recordNegatives()
    {
        f.sit("Sofa Seat 1");
        f.set("TV", true);
        click("negativeButton");
        f.run(2 * kMinute);
        f.set("TV", false);
        f.stand();
        f.walkTo("In the Hall");
        f.run(kMinute);
        click("finishButton");
    }
};

} // namespace

TEST_F(PanelTest, ShowNestFinishLearnAndTestMeTurnsGreen)
{
    panel.show();
    recordNegatives();
    EXPECT_EQ(panel.problem(), QString());

    f.walkTo("Kitchen Worktop");
    type(QStringLiteral("Preparing food"));
    click("startButton");
    const Millis startedAt = f.now();
    ASSERT_TRUE(f.showMe().recorder().isRecording());
    EXPECT_TRUE(find<QPushButton>("finishButton")->isVisible());
    EXPECT_TRUE(find<QLabel>("nowShowing")->text().contains(QStringLiteral("Preparing food")));
    f.set("Microwave", true);
    f.run(kMinute);
    EXPECT_EQ(levelDepth(), 1);

    type(QStringLiteral("Making a hot drink"));
    QTest::keyClick(find<QLineEdit>("activityName"), Qt::Key_Return); // Enter starts it too
    const Millis nestedAt = f.now();
    EXPECT_EQ(levelDepth(), 2);
    f.set("Kettle", true);
    f.run(kMinute);
    auto* tree = find<QTreeWidget>("levels");
    auto minutes = [](Millis d) {
        return QStringLiteral("%1:%2").arg(d / kMinute).arg(d % kMinute / kSecond, 2, 10, QLatin1Char('0'));
    };
    EXPECT_EQ(tree->topLevelItem(0)->text(1), minutes(f.now() - startedAt)); // how long each level has run
    EXPECT_EQ(tree->topLevelItem(0)->child(0)->text(1), minutes(f.now() - nestedAt));
    EXPECT_GE(f.now() - nestedAt, kMinute);

    type(QStringLiteral("Boiling water"));
    click("startButton");
    EXPECT_EQ(levelDepth(), 3);
    // A fourth level is refused and changes nothing.
    const int before = activityCount();
    type(QStringLiteral("Pouring"));
    click("startButton");
    EXPECT_TRUE(panel.problem().contains(QStringLiteral("three")));
    EXPECT_EQ(levelDepth(), 3);
    EXPECT_EQ(activityCount(), before);

    f.run(30 * kSecond);
    click("finishButton");
    f.set("Kettle", false);
    click("finishButton");
    EXPECT_EQ(levelDepth(), 1);
    f.run(kMinute);
    f.set("Microwave", false);
    click("finishButton"); // the last level: learning starts by itself
    EXPECT_FALSE(f.showMe().recorder().isRecording());
    EXPECT_TRUE(panel.message().contains(QStringLiteral("I have learnt"))) << panel.message().toStdString();
    EXPECT_EQ(f.showMe().recogniser().modelCount(), 3);

    // Test me: doing it again turns its bar green; away from it, grey.
    click("testButton");
    ASSERT_TRUE(panel.isTesting());
    const int food = f.showMe().activities().findByName(QStringLiteral("Preparing food"))->id;
    gui::ConfidenceBar* bar = panel.testView()->bar(food);
    ASSERT_NE(bar, nullptr);
    f.walkTo("In the Hall");
    f.run(5 * kSecond);
    EXPECT_FALSE(bar->isRecognised());
    f.walkTo("Kitchen Worktop");
    f.set("Microwave", true);
    f.run(2 * kSecond);
    EXPECT_TRUE(bar->isRecognised());
    EXPECT_GT(bar->confidence(), 0.5);
    EXPECT_FALSE(panel.testView()->chart()->series().isEmpty());
    QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("why_%1").arg(food)), Qt::LeftButton);
    auto* why = panel.findChild<QLabel*>(QStringLiteral("whyText"));
    ASSERT_NE(why, nullptr);
    EXPECT_TRUE(why->text().contains(QStringLiteral("Preparing food"))) << why->text().toStdString();
    EXPECT_TRUE(why->text().contains(QStringLiteral("IF "))) << why->text().toStdString();
    QStringList whyLines; // "  • IF ... THEN ... [n%]", each rule once
    for (const QString& line : why->text().split(QLatin1Char('\n')))
        if (line.startsWith(QStringLiteral("  • ")))
            whyLines << line.mid(4);
    ASSERT_FALSE(whyLines.isEmpty());
    EXPECT_EQ(whyLines.size(), QSet<QString>(whyLines.begin(), whyLines.end()).size())
        << why->text().toStdString();
    QTest::mouseClick(panel.testView()->findChild<QPushButton*>(QStringLiteral("backButton")),
                      Qt::LeftButton);
    EXPECT_FALSE(panel.isTesting());

    // The rules in plain words, the technical words only in the details.
    gui::RulesDialog rules(f.showMe());
    EXPECT_TRUE(rules.text().contains(QStringLiteral("Preparing food")));
    EXPECT_TRUE(rules.text().contains(QStringLiteral("IF ")));
    // "Why?" quotes the very lines "Read the rules" shows (issue 17 item 3, issue 12 item 10), and each
    // activity's rules end in one OTHERWISE.
    for (const QString& line : whyLines)
        EXPECT_TRUE(rules.text().contains(QStringLiteral("    ") + line + QLatin1Char('\n')) ||
                    rules.text().endsWith(QStringLiteral("    ") + line))
            << line.toStdString() << "\n"
            << rules.text().toStdString();
    EXPECT_EQ(rules.text().count(QStringLiteral("OTHERWISE")), 3) << rules.text().toStdString();
    EXPECT_FALSE(rules.text().contains(QStringLiteral("C4.5")));
    rules.setDetails(true);
    EXPECT_TRUE(rules.text().contains(QStringLiteral("C4.5")));
}

TEST_F(PanelTest, BadNamesAreRefusedAndChangeNothing)
{
    const int activities = activityCount(), recordings = recordingCount();
    for (const QString& name : {QString(), QStringLiteral("   \t "), QString(10000, QLatin1Char('x'))}) {
        type(name);
        click("startButton");
        EXPECT_FALSE(panel.problem().isEmpty()) << name.size();
        EXPECT_FALSE(f.showMe().recorder().isRecording());
        EXPECT_EQ(activityCount(), activities);
        EXPECT_EQ(recordingCount(), recordings);
    }
    type(QString(10000, QLatin1Char('x')));
    click("startButton");
    EXPECT_TRUE(panel.problem().contains(QStringLiteral("too long")));

    // A name that exists already (in any case) is refused, and the way to add to it is offered.
    type(QStringLiteral("Preparing food"));
    click("startButton");
    f.run(10 * kSecond);
    click("finishButton");
    const int withOne = activityCount();
    type(QStringLiteral("preparing FOOD "));
    click("startButton");
    EXPECT_TRUE(panel.problem().contains(QStringLiteral("already"))) << panel.problem().toStdString();
    EXPECT_TRUE(panel.problem().contains(QStringLiteral("Show me more")));
    EXPECT_FALSE(f.showMe().recorder().isRecording());
    EXPECT_EQ(activityCount(), withOne);
}

TEST_F(PanelTest, EmptyAndOneClassRecordingsAreRefused)
{
    // Start and finish at once (no moment passed): refused, and the new activity is not kept.
    type(QStringLiteral("Preparing food"));
    click("startButton");
    click("finishButton");
    EXPECT_TRUE(panel.problem().contains(QStringLiteral("Nothing was recorded")))
        << panel.problem().toStdString();
    EXPECT_EQ(activityCount(), 0);
    EXPECT_EQ(recordingCount(), 0);
    EXPECT_FALSE(f.showMe().recorder().isRecording());

    // Only one activity, nothing else: learning refuses and points at "what I am NOT doing".
    type(QStringLiteral("Preparing food"));
    click("startButton");
    f.run(kMinute);
    click("finishButton");
    EXPECT_TRUE(panel.problem().contains(QStringLiteral("NOT doing"))) << panel.problem().toStdString();
    EXPECT_EQ(f.showMe().recogniser().modelCount(), 0);
    EXPECT_TRUE(find<QPushButton>("negativeButton")->isEnabled());

    // "Learn it" with nothing of an activity recorded.
    ShowFixture empty(test::at("2026-12-14 08:00"));
    gui::ShowMePanel other(empty.showMe());
    QTest::mouseClick(other.findChild<QPushButton*>(QStringLiteral("learnButton")), Qt::LeftButton);
    EXPECT_TRUE(other.problem().contains(QStringLiteral("nothing to learn")))
        << other.problem().toStdString();
}

TEST_F(PanelTest, RecordingsAreListedRenamedAndDeletedAfterOneQuestion)
{
    QAbstractItemModelTester tester(panel.recordings(),
                                    QAbstractItemModelTester::FailureReportingMode::Warning);
    recordNegatives();
    type(QStringLiteral("Preparing food"));
    click("startButton");
    f.run(kMinute);
    click("finishButton");
    type(QStringLiteral("Watching TV"));
    click("startButton");
    f.run(kMinute);
    click("finishButton");
    gui::RecordingListModel* model = panel.recordings();
    ASSERT_EQ(model->rowCount(), 3);
    EXPECT_TRUE(model->index(0).data().toString().contains(QStringLiteral("NOT doing")));
    EXPECT_TRUE(model->index(1).data().toString().startsWith(QStringLiteral("Preparing food")));

    auto* list = find<QListView>("recordingList");
    list->setCurrentIndex(model->index(1));
    // Renaming to a name in use is refused.
    panel.askName = [](const QString&) { return QStringLiteral("watching tv"); };
    click("renameButton");
    EXPECT_TRUE(panel.problem().contains(QStringLiteral("already"))) << panel.problem().toStdString();
    EXPECT_TRUE(f.showMe().activities().findByName(QStringLiteral("Preparing food")).has_value());
    panel.askName = [](const QString&) { return QStringLiteral("Cooking dinner"); };
    click("renameButton");
    EXPECT_TRUE(f.showMe().activities().findByName(QStringLiteral("Cooking dinner")).has_value());
    EXPECT_TRUE(model->index(1).data().toString().startsWith(QStringLiteral("Cooking dinner")));

    // Deleting asks once; "No" keeps it.
    int asked = 0;
    panel.confirm = [&](const QString&) { return ++asked > 1; };
    list->setCurrentIndex(model->index(2));
    click("deleteButton");
    EXPECT_EQ(asked, 1);
    EXPECT_EQ(model->rowCount(), 3);
    list->setCurrentIndex(model->index(2));
    click("deleteButton");
    EXPECT_EQ(asked, 2);
    EXPECT_EQ(model->rowCount(), 2);
}

TEST_F(PanelTest, WhatWasLearntIsUsedAgainAfterARestartAndThePanelJoinsTheWindow)
{
    recordNegatives();
    f.walkTo("Kitchen Worktop");
    type(QStringLiteral("Preparing food"));
    click("startButton");
    f.set("Microwave", true);
    f.run(kMinute);
    click("finishButton");
    ASSERT_EQ(f.showMe().recogniser().modelCount(), 1);

    // A new Show Me over the same database (the program started again) knows it at once.
    gui::ShowMe again(f.session());
    EXPECT_EQ(again.recogniser().modelCount(), 1);

    gui::MainWindow window(f.session());
    auto* p = new gui::ShowMePanel(again);
    const int tab = window.addPanel(p, QStringLiteral("Show me"));
    EXPECT_EQ(window.panels()->widget(tab), p);
}
