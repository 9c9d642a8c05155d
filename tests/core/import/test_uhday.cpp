// The original robot house's own behaviours, imported from its 2013 dump, run over a scripted day in
// the scripted house (tests/data/uh/day.script.json): the doorbell, the kettle left on, the tablet's
// "where shall I go" with the sofa, the table and the kitchen, the tray, the afternoon reminders and
// their resets. Each expected action is checked at its expected time, as the original's semantics
// have it (DESIGN.md section 8): priorities, resets at 80 that re-arm, interruptible behaviours
// pre-empted by higher ones. The ZUYD apartment's behaviours are imported switched on too and run in the
// same day (the doorbell's choices on the tablet, the drink reminders, the faces); where a check is about
// the UH house alone it looks at the UH behaviours only.
#include "../behaviour/scenariohelper.h"
#include "core/import/uhdump.h"
#include "core/import/uhimporter.h"
#include "core/import/uhmapping.h"
#include "core/store/sensor.h"

#include <gtest/gtest.h>

namespace ts::test {
namespace {

struct UhDayTest : testing::Test
{
    static void SetUpTestSuite()
    {
        run = new ScenarioRun(at("2026-12-14 08:00")); // a Monday
        auto d = uh::loadDump(QStringLiteral(TEACHSHOW_TEST_DATA "/uh/robot-house-2013.sql"));
        ASSERT_TRUE(d.ok()) << d.error().toStdString();
        const uh::Mapping mapping = uh::mapDump(*d, *run->index, *run->fx.store);
        for (const uh::MappedSequence& s : mapping.sequences)
            if (s.original.house != 1)
                for (const uh::Planned& b : s.behaviours)
                    zuyd.insert(b.name);
        auto saved = uh::save(mapping, *run->fx.db, *run->fx.store, *run->index);
        ASSERT_TRUE(saved.ok()) << saved.error().toStdString();
        ASSERT_TRUE(run->runtime->scheduler().reload().ok());
        run->run(QStringLiteral(TEACHSHOW_TEST_DATA "/uh/day.script.json"), 9 * kHour + 5 * kMinute);
    }
    static void TearDownTestSuite()
    {
        delete run;
        run = nullptr;
    }
    static ScenarioRun* run;
    static QSet<QString> zuyd; ///< the ZUYD apartment's behaviours

    /// Times of the actions whose text contains `text` (of `behaviour`, when given), in [from, to).
    static QList<Millis> actions(const QString& text, const char* from, const char* to,
                                 const QString& behaviour = {})
    {
        QList<Millis> out;
        for (const HistoryEntry& e : run->entries(HistoryEntry::Event::Action, text, behaviour))
            if (e.at >= at(from) && e.at < at(to))
                out << e.at;
        return out;
    }
    static QString around(const char* from, const char* to, bool uhOnly = false)
    {
        QString s;
        for (const HistoryEntry& e : run->log)
            if (e.at >= at(from) && e.at < at(to) && !(uhOnly && zuyd.contains(e.behaviourName)))
                s += QStringLiteral("%1 %2 %3: %4\n")
                         .arg(housetime::format(e.at), e.behaviourName, historyEventName(e.event), e.detail);
        return s;
    }
};
ScenarioRun* UhDayTest::run = nullptr;
QSet<QString> UhDayTest::zuyd;

TEST_F(UhDayTest, TheScriptRunsWithoutProblems)
{
    EXPECT_TRUE(run->problems.isEmpty()) << run->problems.join(QLatin1Char('\n')).toStdString();
}

TEST_F(UhDayTest, AtTheStartA3SaysItsLineAndNods)
{
    // a3 (priority 36): every day, its flag armed: at once.
    const auto said = actions(QStringLiteral("say “Ok have it your way”"), "2026-12-14 08:00",
                              "2026-12-14 08:00:05", QStringLiteral("a3"));
    ASSERT_EQ(said.size(), 1) << around("2026-12-14 08:00", "2026-12-14 08:01").toStdString();
    EXPECT_EQ(actions(QStringLiteral("lean back"), "2026-12-14 08:00", "2026-12-14 08:00:10").size(), 1);
    EXPECT_EQ(actions(QStringLiteral("look down"), "2026-12-14 08:00", "2026-12-14 08:00:10").size(), 1);
    // Its reset wants the flag false for a day: not again today.
    EXPECT_EQ(actions(QStringLiteral("say “Ok have it your way”"), "2026-12-14 08:00:05", "2026-12-14 17:05")
                  .size(),
              0);
    // The tablet's question (priority 0) comes after, once.
    EXPECT_EQ(run->entries(HistoryEntry::Event::Started, {}, QStringLiteral("locationGUI")).first().at >=
                  said.first(),
              true);
}

TEST_F(UhDayTest, TheDoorbellOnceAndAgainAfterItsResetAt80)
{
    const auto first =
        actions(QStringLiteral("say “doorbell has rung”"), "2026-12-14 09:00", "2026-12-14 09:00:10");
    ASSERT_EQ(first.size(), 1) << around("2026-12-14 09:00", "2026-12-14 09:01").toStdString();
    // Before it speaks: come to me (light white, go to the person, light yellow) and the nod (6 s).
    EXPECT_GE(first.first(), at("2026-12-14 09:00:06"));
    EXPECT_EQ(actions(QStringLiteral("go to where I am"), "2026-12-14 09:00", "2026-12-14 09:00:02").size(),
              1);
    // Rung again at 09:00:30: not re-armed yet (reset after 60 s of false).
    EXPECT_EQ(
        actions(QStringLiteral("say “doorbell has rung”"), "2026-12-14 09:00:10", "2026-12-14 09:03").size(),
        0);
    // The reset (priority 80) re-armed it a minute after: the third ring is answered.
    const auto resets =
        run->entries(HistoryEntry::Event::Started, {}, QStringLiteral("reset-answerdoorbell"));
    const auto disarmed = actions(QStringLiteral("remember that “answerdoorbell” is False"),
                                  "2026-12-14 09:00", "2026-12-14 09:00:15");
    ASSERT_FALSE(resets.isEmpty());
    ASSERT_EQ(disarmed.size(), 1);
    EXPECT_GE(resets.first().at, disarmed.first() + kMinute);
    EXPECT_LE(resets.first().at, disarmed.first() + kMinute + Scheduler::kTickPeriod);
    EXPECT_EQ(
        actions(QStringLiteral("say “doorbell has rung”"), "2026-12-14 09:03", "2026-12-14 09:03:10").size(),
        1);
}

TEST_F(UhDayTest, TheKettleLeftOnFiveMinutesAndTheInstantReset)
{
    // checkKettle (two minutes) was not scheduled in 2013: nothing at 10:02.
    EXPECT_EQ(around("2026-12-14 10:00:01", "2026-12-14 10:05", true), QString());
    // checkFridge: the fridge, kettle or dishwasher on for 5 minutes.
    const auto said =
        actions(QStringLiteral("say “The fridge door is open!”"), "2026-12-14 10:05", "2026-12-14 10:07");
    ASSERT_GE(said.size(), 2) << around("2026-12-14 10:05", "2026-12-14 10:07").toStdString();
    EXPECT_LE(said.first(), at("2026-12-14 10:05:10"));
    // Its reset re-arms "after 0 seconds" (as in 2013): said again while the kettle stays on, not after.
    EXPECT_LT(said.last(), at("2026-12-14 10:06:05"));
    EXPECT_EQ(
        actions(QStringLiteral("go to the Living Room"), "2026-12-14 10:05", "2026-12-14 10:05:02").size(),
        1);
}

TEST_F(UhDayTest, TheTabletSendsItToTheSofaTheKitchenAndTheTable)
{
    // "setGotoSofaCond": the sofa, then the tray up.
    const auto sofa = actions(QStringLiteral("go to the Sofa"), "2026-12-14 11:00", "2026-12-14 11:00:05",
                              QStringLiteral("gotoSofaOnCond"));
    ASSERT_EQ(sofa.size(), 1) << around("2026-12-14 11:00", "2026-12-14 11:01").toStdString();
    const auto up = actions(QStringLiteral("raise the tray"), "2026-12-14 11:00", "2026-12-14 11:01",
                            QStringLiteral("gotoSofaOnCond"));
    ASSERT_EQ(up.size(), 1);
    EXPECT_GT(up.first(), sofa.first());
    // With a cup on the tray the kitchen trip does not lower it (lowerTray's guard).
    EXPECT_EQ(actions(QStringLiteral("skip “lowerTray”"), "2026-12-14 11:15", "2026-12-14 11:15:05").size(),
              1)
        << around("2026-12-14 11:15", "2026-12-14 11:16").toStdString();
    EXPECT_EQ(
        actions(QStringLiteral("go to the Kitchen door"), "2026-12-14 11:15", "2026-12-14 11:15:05").size(),
        1);
    EXPECT_EQ(actions(QStringLiteral("lower the tray"), "2026-12-14 11:15", "2026-12-14 11:20").size(), 0);
    // Empty again: to the table it lowers the tray first, and raises it there.
    const auto down = actions(QStringLiteral("lower the tray"), "2026-12-14 11:25", "2026-12-14 11:26");
    const auto table =
        actions(QStringLiteral("go to the Coffee table"), "2026-12-14 11:25", "2026-12-14 11:26");
    const auto raised = actions(QStringLiteral("raise the tray"), "2026-12-14 11:25", "2026-12-14 11:27");
    ASSERT_EQ(down.size(), 1) << around("2026-12-14 11:25", "2026-12-14 11:27").toStdString();
    // (On its way the ZUYD face's reset, priority 60, may pre-empt it once: it sets off again.)
    ASSERT_GE(table.size(), 1) << around("2026-12-14 11:25", "2026-12-14 11:27").toStdString();
    ASSERT_LE(table.size(), 2);
    if (table.size() == 2) {
        EXPECT_EQ(run->entries(HistoryEntry::Event::Preempted, {}, QStringLiteral("gotoTableOnCond")).size(),
                  1);
    }
    ASSERT_EQ(raised.size(), 1);
    EXPECT_LT(down.first(), table.first());
    EXPECT_LT(table.last(), raised.first());
    // Each answer is asked for again afterwards.
    EXPECT_GE(run->entries(HistoryEntry::Event::Started, {}, QStringLiteral("locationGUI")).size(), 4);
}

TEST_F(UhDayTest, TheZuydDoorbellOffersItsTwoChoicesWithASurprisedFace)
{
    // s2_doorbell (decision 137): surprised, and the tablet's two buttons; the face back to basic once it
    // has been surprised 30 s and nothing that cannot be interrupted is running (the doorbell's own
    // sequence).
    const auto answer = actions(QStringLiteral("offer “Answer the Door” on the screen"), "2026-12-14 09:00",
                                "2026-12-14 09:00:30", QStringLiteral("s2_doorbell"));
    ASSERT_EQ(answer.size(), 1) << around("2026-12-14 09:00", "2026-12-14 09:01").toStdString();
    EXPECT_EQ(actions(QStringLiteral("offer “Ignore the Doorbell” on the screen"), "2026-12-14 09:00",
                      "2026-12-14 09:00:30", QStringLiteral("s2_doorbell"))
                  .size(),
              1);
    const auto surprised =
        actions(QStringLiteral("show a surprised face"), "2026-12-14 09:00", "2026-12-14 09:00:30");
    ASSERT_EQ(surprised.size(), 1);
    const auto basic = actions(QStringLiteral("show a basic face"), "2026-12-14 09:00:30",
                               "2026-12-14 09:01:30", QStringLiteral("s2-SurprisedToBasic-Timeout"));
    ASSERT_EQ(basic.size(), 1) << around("2026-12-14 09:00", "2026-12-14 09:02").toStdString();
    EXPECT_GE(basic.first(), surprised.first() + 30 * kSecond);
    EXPECT_LE(basic.first(), surprised.first() + 90 * kSecond);
}

TEST_F(UhDayTest, AHigherPriorityPreemptsAnInterruptibleOne)
{
    // At 14:59:55 the robot sets off for the kitchen (35); a1 (38) at 15:00 pre-empts it.
    const auto pre = run->entries(HistoryEntry::Event::Preempted, {}, QStringLiteral("gotoKitchenOnCond"));
    ASSERT_FALSE(pre.isEmpty()) << around("2026-12-14 14:59:50", "2026-12-14 15:01").toStdString();
    EXPECT_EQ(pre.last().at, at("2026-12-14 15:00"));
    const auto said = actions(QStringLiteral("say “Whats up”"), "2026-12-14 15:00", "2026-12-14 15:00:02",
                              QStringLiteral("a1"));
    ASSERT_EQ(said.size(), 1);
    // Then the kitchen trip starts again and ends there.
    const auto again = run->entries(HistoryEntry::Event::Completed, {}, QStringLiteral("gotoKitchenOnCond"));
    ASSERT_FALSE(again.isEmpty());
    EXPECT_GT(again.last().at, said.first());
    EXPECT_LT(again.last().at, at("2026-12-14 15:01"));
    // a2 at 15:20, once.
    EXPECT_EQ(actions(QStringLiteral("say “Thats not very nice”"), "2026-12-14 15:20", "2026-12-14 15:20:02")
                  .size(),
              1);
    EXPECT_EQ(
        actions(QStringLiteral("say “Thats not very nice”"), "2026-12-14 08:00", "2026-12-14 15:20").size(),
        0);
    EXPECT_EQ(actions(QStringLiteral("say “Thats not very nice”"), "2026-12-14 15:20:02", "2026-12-14 17:05")
                  .size(),
              0);
}

TEST_F(UhDayTest, TheMedicineAtFiveAtTheSofa)
{
    EXPECT_EQ(
        actions(QStringLiteral("say “It's time for your medicine”"), "2026-12-14 08:00", "2026-12-14 17:00")
            .size(),
        0);
    const auto said =
        actions(QStringLiteral("say “It's time for your medicine”"), "2026-12-14 17:00", "2026-12-14 17:05");
    ASSERT_FALSE(said.isEmpty()) << around("2026-12-14 17:00", "2026-12-14 17:01").toStdString();
    EXPECT_LE(said.first(), at("2026-12-14 17:00:15"));
    // Its skill lowers the empty tray (4 s), then goes to the sofa area, then speaks.
    const auto there = actions(QStringLiteral("go to the Sofa"), "2026-12-14 17:00", "2026-12-14 17:00:10");
    ASSERT_EQ(there.size(), 1);
    EXPECT_LT(there.first(), said.first());
    // Its reset (80) re-arms "after 0 seconds", as the 2013 database had it: it is said again and again.
    EXPECT_GE(said.size(), 10);
}

} // namespace
} // namespace ts::test
