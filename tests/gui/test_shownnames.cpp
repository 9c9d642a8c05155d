// Issue 12, item 7: core's own sentences in the names a carer understands. A behaviour taught in the
// wizard reads "go to the Charging station" on the review page and in "What I did" (its lines, their
// reasons and the detail), never the house file's "ChargingStation Area" or "Sofa Seatplace 0"; and the
// helpers of a repeated reminder ("…-again") are not named outside the technical view.

#include "gui/history/historypanel.h"
#include "gui/history/whydialog.h"
#include "gui/models/historymodel.h"
#include "gui/teach/reviewpage.h"
#include "guifixture.h"
#include "teachdriver.h"

#include <QLabel>
#include <QListWidget>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;

namespace {

const QStringList kInternal{QStringLiteral("ChargingStation"),
                            QStringLiteral("Seatplace"),
                            QStringLiteral("Living Room Sofa Area"),
                            QStringLiteral("-again"),
                            QStringLiteral("-reset"),
                            QStringLiteral("-noticed"),
                            QStringLiteral("Cond-")};

/// Every line of "What I did" as a carer reads it: what, why and the detail shown when it is chosen.
QString whatIDid(gui::MainWindow& w)
{
    gui::HistoryModel* m = w.historyPanel()->model();
    QString out;
    for (int r = 0; r < m->rowCount(); ++r)
        out += m->whatText(r) + QStringLiteral(" | ") + m->whyText(r) + QStringLiteral(" | ") +
               m->fullReason(r) + QLatin1Char('\n');
    return out;
}

void expectNothingInternal(const QString& text)
{
    for (const QString& name : kInternal)
        EXPECT_FALSE(text.contains(name)) << "“" << name.toStdString() << "” in:\n" << text.toStdString();
}

} // namespace

TEST(ShownNamesTest, TheReviewPageAndWhatIDidSayTheLabels)
{
    GuiFixture f(at("2026-12-14 10:00"));
    TeachDriver d(f.window());
    d.openNew();
    d.goTo(QStringLiteral("Charging station"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.houseThing(QStringLiteral("Living room"), QStringLiteral("Sofa, seat 1"), QStringLiteral("Occupied"));
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();

    const QString review = d.wizard().reviewPage()->findChild<QLabel*>(QStringLiteral("summary"))->text();
    EXPECT_TRUE(review.contains(QStringLiteral("go to the Charging station"))) << review.toStdString();
    EXPECT_TRUE(review.contains(QStringLiteral("Sofa, seat 1"))) << review.toStdString();
    expectNothingInternal(review);
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();

    f.apply(ScriptEvent::Action::Sit, placeId(f.house.house, QStringLiteral("Sofa Seat 0")));
    f.session().runFor(2 * kMinute);
    const QString history = whatIDid(f.window());
    EXPECT_TRUE(history.contains(QStringLiteral("go to the Charging station"))) << history.toStdString();
    EXPECT_TRUE(history.contains(QStringLiteral("because the Sofa, seat 1 is Occupied")))
        << history.toStdString();
    expectNothingInternal(history);

    // "Why?" reads the conditions in the labels too.
    const int id = f.session().behaviours().userBehaviours()->last().id;
    gui::WhyDialog* why = f.window().historyPanel()->openWhy();
    ASSERT_NE(why, nullptr);
    why->ask(id, f.now());
    QString checks;
    for (int i = 0; i < why->checks()->count(); ++i)
        checks += why->checks()->item(i)->text() + QLatin1Char('\n');
    EXPECT_TRUE(checks.contains(QStringLiteral("Sofa, seat 1"))) << checks.toStdString();
    expectNothingInternal(checks + why->verdict()->text());
    why->close();
}

TEST(ShownNamesTest, ARepeatedRemindersHelpersAreNotNamed)
{
    GuiFixture f(at("2026-12-14 11:58"));
    TeachDriver d(f.window());
    d.openNew();
    d.goTo(QStringLiteral("Charging station"));
    d.say(QStringLiteral("Take your pills"));
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.diaryAt(QStringLiteral("12pm"), {}, 1);
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    expectNothingInternal(d.wizard().reviewPage()->findChild<QLabel*>(QStringLiteral("summary"))->text());
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();
    f.session().runFor(5 * kMinute); // said at 12:00, not answered, said again at 12:01 and on

    ASSERT_GE(f.timesSaid(QStringLiteral("Take your pills")), 2);
    const QString history = whatIDid(f.window());
    EXPECT_TRUE(history.contains(QStringLiteral("Started “"))) << history.toStdString();
    EXPECT_TRUE(history.contains(QStringLiteral("again")))
        << "the repeat is there: " << history.toStdString();
    EXPECT_TRUE(history.contains(QStringLiteral("go to the Charging station"))) << history.toStdString();
    expectNothingInternal(history);
}
