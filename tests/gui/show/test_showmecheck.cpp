// After learning, Show Me says how well it recognises each activity, checked on the person's own
// demonstrations (issue 17 item 4), with the shortened rules in "Read the rules"; and the seats of
// one sofa are one place unless the demonstrations tell them apart (item 5). Recorded in the Box2D
// house through the panel and the session, as a person does it.
#include "core/learning/showmeconfig.h"
#include "gui/show/rulesdialog.h"
#include "gui/show/showmepanel.h"
#include "showfixture.h"

#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPushButton>
#include <QTest>
#include <gtest/gtest.h>

using namespace ts;
using test::ShowFixture;

namespace {

struct CheckTest : testing::Test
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
    /// What the person is NOT doing: by the sofa (standing), at the dining table, in the hall.
    void recordOtherThings()
    {
        click("negativeButton");
        f.walkTo("Living Room Sofa Area");
        f.run(kMinute);
        f.sit("Dining Chair 0");
        f.run(kMinute);
        f.stand();
        f.walkTo("In the Hall");
        f.run(kMinute);
        click("finishButton");
    }
    /// Shows `name` with the microwave on at the worktop; `again` through "Show me more of this".
    void showCooking(bool again)
    {
        f.walkTo("Kitchen Worktop");
        if (again) {
            auto* list = find<QListView>("recordingList");
            for (int row = 0; row < list->model()->rowCount(); ++row)
                if (list->model()->index(row, 0).data().toString().contains(QStringLiteral("Cooking")))
                    list->setCurrentIndex(list->model()->index(row, 0));
            click("moreButton");
        } else {
            type(QStringLiteral("Cooking"));
            click("startButton");
        }
        ASSERT_TRUE(f.showMe().recorder().isRecording());
        f.set("Microwave", true);
        f.run(2 * kMinute);
        f.set("Microwave", false);
        click("finishButton"); // learning starts by itself
        f.walkTo("In the Hall");
    }
    QString checkText() const
    {
        auto* l = panel.findChild<QLabel*>(QStringLiteral("selfCheck"));
        return l && !l->isHidden() ? l->text() : QString();
    }
    /// Shows `name` sitting on `seat` with nothing switched on, and stands up after.
    void showSitting(const QString& name, const QString& seat)
    {
        f.sit(seat);
        ASSERT_TRUE(f.showMe().start(name).ok());
        f.run(2 * kMinute);
        ASSERT_TRUE(f.showMe().finishLevel().ok());
        f.stand();
        f.walkTo("In the Hall");
    }
};

} // namespace

TEST_F(CheckTest, AfterLearningItSaysHowWellItRecognisesEachActivity)
{
    panel.show();
    recordOtherThings();
    showCooking(false);
    EXPECT_TRUE(panel.message().contains(QStringLiteral("I have learnt"))) << panel.message().toStdString();
    // One recording: it says plainly that it needs another to tell.
    EXPECT_TRUE(checkText().contains(QStringLiteral("“Cooking”: I cannot tell yet how well I recognise it")))
        << checkText().toStdString();
    EXPECT_TRUE(checkText().contains(QStringLiteral("Please show it to me once more")));

    showCooking(true);
    EXPECT_TRUE(panel.message().contains(QStringLiteral("I have learnt"))) << panel.message().toStdString();
    ASSERT_TRUE(f.showMe().selfCheck().has_value());
    EXPECT_EQ(f.showMe().selfCheck()->folds, 3); // each recording left out once
    const learn::ActivityCheck& c = f.showMe().selfCheck()->activities.at(0);
    EXPECT_EQ(c.recordings, 2);
    EXPECT_GT(c.moments, 200); // both recordings' moments, each answered once
    // The microwave tells it apart, whichever recording it learnt from.
    EXPECT_EQ(c.recognised, c.moments);
    EXPECT_EQ(c.falseAlarms, 0);
    EXPECT_TRUE(
        checkText().contains(QStringLiteral("“Cooking”: I recognised it every time on what you showed me.")))
        << checkText().toStdString();

    // The shortened rules: "Read the rules" shows at most 30 for it, in words.
    gui::RulesDialog rules(f.showMe());
    const QStringList lines = rules.text().split(QLatin1Char('\n'));
    const qsizetype ifs = std::count_if(lines.begin(), lines.end(), [](const QString& l) {
        return l.trimmed().startsWith(QStringLiteral("IF "));
    });
    EXPECT_GE(ifs, 1);
    EXPECT_LE(ifs, learn::showme::kMaxRules);
    EXPECT_TRUE(rules.text().contains(QStringLiteral("Microwave"))) << rules.text().toStdString();

    // Forgetting the activity forgets what the check said of it.
    ASSERT_TRUE(f.showMe().forget(f.showMe().activities().findByName(QStringLiteral("Cooking"))->id).ok());
    EXPECT_EQ(checkText(), QString());
}

TEST_F(CheckTest, ShownOnSeatThreeOfTheSofaItIsRecognisedOnSeatOne)
{
    recordOtherThings();
    showSitting(QStringLiteral("Relaxing on the sofa"), QStringLiteral("Sofa Seat 2"));
    ASSERT_TRUE(f.showMe().learnAll().ok());
    f.sit("Sofa Seat 0");
    f.run(5 * kSecond);
    EXPECT_TRUE(f.activityOn(QStringLiteral("Relaxing on the sofa")));
    f.stand();
    f.sit("Sofa Seat 4"); // the other side of the L-shaped sofa
    f.run(5 * kSecond);
    EXPECT_TRUE(f.activityOn(QStringLiteral("Relaxing on the sofa")));
    f.stand();
    f.sit("Dining Chair 0");
    f.run(5 * kSecond);
    EXPECT_FALSE(f.activityOn(QStringLiteral("Relaxing on the sofa")));
    // The rules speak of the sofa, not of one seat.
    gui::RulesDialog rules(f.showMe());
    EXPECT_TRUE(rules.text().contains(QStringLiteral("IF Sofa = "))) << rules.text().toStdString();
    EXPECT_FALSE(rules.text().contains(QStringLiteral("Seat"))) << rules.text().toStdString();
}

TEST_F(CheckTest, TwoSeatsShownAsTwoActivitiesAreKeptApart)
{
    recordOtherThings();
    showSitting(QStringLiteral("Reading"), QStringLiteral("Sofa Seat 0"));
    showSitting(QStringLiteral("Having a nap"), QStringLiteral("Sofa Seat 3"));
    ASSERT_TRUE(f.showMe().learnAll().ok());
    f.sit("Sofa Seat 0");
    f.run(5 * kSecond);
    EXPECT_TRUE(f.activityOn(QStringLiteral("Reading")));
    EXPECT_FALSE(f.activityOn(QStringLiteral("Having a nap")));
    f.stand();
    f.sit("Sofa Seat 3");
    f.run(5 * kSecond);
    EXPECT_TRUE(f.activityOn(QStringLiteral("Having a nap")));
    EXPECT_FALSE(f.activityOn(QStringLiteral("Reading")));
}
