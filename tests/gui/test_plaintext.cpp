// Issue 12, item 9: typed markup is shown as typed. Words with <b>, <i>, a file:// image and a link
// are taught through the wizard; the review page, "The robot said" and the detail of "What I did" show
// them as plain text (a label left to guess would render them as HTML: bold, an image from the disk, a
// link to click).

#include "gui/history/historypanel.h"
#include "gui/models/historymodel.h"
#include "gui/teach/reviewpage.h"
#include "guifixture.h"
#include "teachdriver.h"

#include <QLabel>
#include <QTableView>
#include <QTextDocument>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::test;

namespace {

const QString kMarkup = QStringLiteral(
    "<b>Bold</b> <i>tilted</i> <img src=\"file:///etc/hosts\"> <a href=\"https://example.com\">a link</a>");

/// The label shows `text` exactly as typed: plain text, and the words are on it unchanged.
void expectShownAsTyped(const QLabel* label, const char* where)
{
    ASSERT_NE(label, nullptr) << where;
    EXPECT_TRUE(Qt::mightBeRichText(label->text()))
        << where << ": the test's text would not be taken as HTML";
    EXPECT_EQ(label->textFormat(), Qt::PlainText) << where << " renders markup";
    EXPECT_TRUE(label->text().contains(kMarkup)) << where << ": " << label->text().toStdString();
}

} // namespace

TEST(PlainTextTest, TypedMarkupShowsAsTypedEverywhere)
{
    GuiFixture f(at("2026-12-14 11:55"));
    TeachDriver d(f.window());
    d.openNew();
    d.say(kMarkup);
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    d.diaryAt(QStringLiteral("12pm"));
    d.learnCondition();
    ASSERT_TRUE(d.next()) << d.problem().toStdString();
    expectShownAsTyped(d.wizard().reviewPage()->findChild<QLabel*>(QStringLiteral("summary")),
                       "the review page");
    ASSERT_TRUE(d.finish()) << d.problem().toStdString();

    ASSERT_TRUE(f.session().runUntil([&] { return f.timesSaid(kMarkup) == 1; }, 10 * kMinute));
    expectShownAsTyped(f.window().findChild<QLabel*>(QStringLiteral("said")), "“The robot said”");

    // "What I did": choose the line of the words said; its detail quotes them.
    gui::HistoryPanel* history = f.window().historyPanel();
    gui::HistoryModel* m = history->model();
    int row = -1;
    for (int r = 0; r < m->rowCount() && row < 0; ++r)
        if (m->whatText(r).contains(QStringLiteral("<b>Bold</b>")))
            row = r;
    ASSERT_GE(row, 0) << "the words are not in “What I did”";
    history->view()->setCurrentIndex(m->index(row, 0));
    expectShownAsTyped(history->reasonLabel(), "the detail of “What I did”");
}
