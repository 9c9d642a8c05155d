// "Tell a carer" in the window (issue 13 item 2): the message goes to the outbox, and View > Messages to
// carers (Ctrl+M) shows it with when, to whom, what and why. The window's house ticks every 500 ms of
// house time, as `teachshow simulate` and `teachshow run` do (it ticked every 528 ms).
#include "gui/history/messagesdialog.h"
#include "gui/models/outboxmodel.h"
#include "guifixture.h"

#include <QAbstractItemModelTester>
#include <QAction>
#include <QTableView>
#include <gtest/gtest.h>

namespace ts {
namespace {

const QByteArray kTellAnna =
    R"({"format":"teachshow-behaviours","version":1,"user_behaviours":[{"template":"whenever",
    "name":"TV on","trigger":{"kind":"sensor","sensor":"TV","value":"On"},
    "actions":[{"do":"tell_carer","contact":"Anna","message":"The TV is on"}]}]})";

TEST(MessagesTest, TellACarerWorksInTheWindowAndTheMessagesShow)
{
    test::GuiFixture f(test::at("2026-12-14 10:00"));
    auto n = f.session().behaviours().importJson(kTellAnna, QStringLiteral("b.json"));
    ASSERT_TRUE(n.ok()) << n.error().toStdString();
    QList<HistoryEntry> failed;
    QObject::connect(&f.session().scheduler(), &Scheduler::recorded, [&](const HistoryEntry& e) {
        if (e.event == HistoryEntry::Event::Failed)
            failed << e;
    });

    QAction* action = f.window().findChild<QAction*>(QStringLiteral("messagesAction"));
    ASSERT_NE(action, nullptr);
    EXPECT_FALSE(action->shortcut().isEmpty()) << "reachable from the keyboard";
    action->trigger();
    auto* dialog = f.window().findChild<gui::MessagesDialog*>(QStringLiteral("messagesDialog"));
    ASSERT_NE(dialog, nullptr);
    QAbstractItemModelTester tester(dialog->model(), QAbstractItemModelTester::FailureReportingMode::Fatal);
    EXPECT_EQ(dialog->model()->rowCount(), 0);

    f.apply(ScriptEvent::Action::Set, test::sensorId(f.house.house, QStringLiteral("TV")), 1);
    f.session().runFor(kMinute);
    EXPECT_TRUE(failed.isEmpty()) << failed.first().reason.toStdString();
    auto messages = f.session().outbox().messages();
    ASSERT_TRUE(messages.ok());
    ASSERT_EQ(messages->size(), 1) << "once per occasion";
    ASSERT_EQ(dialog->model()->rowCount(), 1) << "the open view follows the house";
    auto cell = [&](int column) { return dialog->model()->index(0, column).data().toString(); };
    EXPECT_EQ(cell(gui::OutboxModel::To), QStringLiteral("Anna"));
    EXPECT_EQ(cell(gui::OutboxModel::Message), QStringLiteral("The TV is on"));
    EXPECT_TRUE(cell(gui::OutboxModel::Why).contains(QStringLiteral("TV on")))
        << cell(gui::OutboxModel::Why).toStdString();
    EXPECT_FALSE(cell(gui::OutboxModel::When).isEmpty());
    EXPECT_FALSE(cell(gui::OutboxModel::Sent).isEmpty());
    EXPECT_TRUE(dialog->table()->focusPolicy() & Qt::TabFocus);
}

TEST(MessagesTest, TheWindowsHouseTicksEveryHalfSecond)
{
    test::GuiFixture f(test::at("2026-12-14 10:00"));
    QList<Millis> ticks;
    QObject::connect(&f.session(), &gui::Session::ticked, [&](Millis now) { ticks << now; });
    const Millis start = f.now();
    f.session().runFor(10 * kSecond);
    f.session().runUntil([] { return false; }, 3 * kSecond);
    ASSERT_TRUE(f.session().jumpTo(f.now() + kHour));
    f.session().runFor(5 * kSecond);
    ASSERT_GT(ticks.size(), 30);
    EXPECT_EQ(ticks.first(), start);
    for (qsizetype i = 1; i < ticks.size(); ++i) {
        const Millis gap = ticks[i] - ticks[i - 1];
        if (gap > kMinute)
            continue; // the jump
        ASSERT_EQ(gap, Scheduler::kTickPeriod) << "tick " << i;
    }
}

} // namespace
} // namespace ts
