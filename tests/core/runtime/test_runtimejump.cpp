// The house runtime's fast headless time (options.jumping): a quiet day takes a handful of steps and
// gives the stepped history at the same times; a run never ends past its end; something listening to
// every tick keeps it stepping; a gesture and a tick in which a sensor changed are stepped through.
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/conditionfactory.h"
#include "core/runtime/houseruntime.h"
#include "core/scenario/scriptedworld.h"
#include "support/testdb.h"

#include <QJsonDocument>
#include <gtest/gtest.h>

namespace ts {
namespace {

/// One scripted house run by a runtime, jumping or not, with behaviours given directly.
struct Jumper
{
    explicit Jumper(bool jumping, Millis start = test::at("2026-12-14 08:00")) : fx(start)
    {
        HouseRuntimeOptions options = defaultRuntimeOptions();
        options.jumping = jumping;
        runtime = std::make_unique<HouseRuntime>(*fx.db, *fx.store, fx.clock, world, options);
        EXPECT_TRUE(runtime->open().ok());
        QObject::connect(&runtime->scheduler(), &Scheduler::recorded, [this](const HistoryEntry& e) {
            got.append({e.at, e.detail});
        });
    }
    ConditionPtr cond(const char* json)
    {
        auto c = ConditionFactory::instance().create(QJsonDocument::fromJson(json).object(),
                                                     runtime->houseIndex(), QStringLiteral("c"));
        EXPECT_TRUE(c.ok()) << c.error().toStdString();
        return *c;
    }
    void set(QList<ConditionPtr> pre, QList<ActionPtr> actions)
    {
        Behaviour b;
        b.id = 1;
        b.name = QStringLiteral("b1");
        b.preconditions = pre;
        b.actions = actions;
        runtime->scheduler().setBehaviours({b});
    }

    test::HouseFixture fx;
    ScriptedWorld world{*fx.store, fx.house, fx.clock};
    std::unique_ptr<HouseRuntime> runtime;
    QList<std::pair<Millis, QString>> got;
};

// A day with one reminder at 14:00: jumping takes a handful of steps instead of ~864,000, and gives
// the same history, at the same times, as stepping.
TEST(RuntimeJumpTest, ADayGivesTheSteppedHistoryWithFewSteps)
{
    QList<std::pair<Millis, QString>> stepped;
    for (const bool jumping : {false, true}) {
        Jumper j(jumping);
        j.set({j.cond(R"({"kind":"time","at":"14:00"})")},
              {makeSay(QStringLiteral("Time for tea")), makeWait(kMinute)});
        j.runtime->runUntil(j.fx.clock.now() + kDay);
        EXPECT_EQ(j.fx.clock.now(), test::at("2026-12-15 08:00"));
        EXPECT_EQ(j.runtime->ticks() + j.runtime->skippedTicks(), kDay / Scheduler::kTickPeriod + 1);
        if (!jumping) {
            stepped = j.got;
            EXPECT_EQ(j.runtime->skippedTicks(), 0);
            continue;
        }
        EXPECT_EQ(j.got, stepped);
        EXPECT_LT(j.runtime->steps(), 1000);
        EXPECT_GT(j.runtime->skippedTicks(), 170'000);
    }
    ASSERT_GE(stepped.size(), 3);
    EXPECT_EQ(stepped.first().first, test::at("2026-12-14 14:00"));
}

// A run may end between two ticks, right after one that started something: it ends there, not at the
// next tick.
TEST(RuntimeJumpTest, AJumpNeverGoesPastTheEndOfTheRun)
{
    Jumper j(true);
    j.set({j.cond(R"({"kind":"time","at":"08:00"})")}, {makeSay(QStringLiteral("Good morning"))});
    const Millis end = j.fx.clock.now() + 250;
    j.runtime->runUntil(end);
    EXPECT_EQ(j.fx.clock.now(), end);
    ASSERT_FALSE(j.got.isEmpty());
    j.runtime->runUntil(end + kHour);
    EXPECT_EQ(j.fx.clock.now(), end + kHour);
    EXPECT_GT(j.runtime->skippedTicks(), 0);
}

// Show Me's recorder samples every tick: while anything listens to ticking() the runtime steps.
TEST(RuntimeJumpTest, ATickListenerKeepsItStepping)
{
    Jumper j(true);
    QList<Millis> ticks;
    QObject::connect(j.runtime.get(), &HouseRuntime::ticking, [&](Millis now) { ticks << now; });
    j.runtime->runUntil(j.fx.clock.now() + kHour);
    EXPECT_EQ(j.runtime->skippedTicks(), 0);
    EXPECT_EQ(ticks.size(), kHour / Scheduler::kTickPeriod + 1);
}

// Log retention thins once a house day, at the first tick of the day: a jump over midnight stops at it.
TEST(RuntimeJumpTest, RetentionsDayIsAWakeTime)
{
    Jumper j(true, test::at("2026-12-14 20:00"));
    ASSERT_TRUE(j.runtime->retention().setPeriod(7 * kDay).ok());
    EXPECT_EQ(j.runtime->retention().nextDue(), test::at("2026-12-15 00:00"));
    j.runtime->runUntil(test::at("2026-12-15 06:00"));
    EXPECT_EQ(j.runtime->retention().nextDue(), test::at("2026-12-16 00:00"));
    EXPECT_GE(j.runtime->jumps(), 2) << "it stopped at midnight, then went on";
}

// A gesture ends by time alone (2 s) in the robot's signal parts; the behaviour's next step waits for
// it, so the jump stops there and "say" comes 2 s after the nod, as stepping has it.
TEST(RuntimeJumpTest, AGestureIsWaitedForAtItsEnd)
{
    QList<std::pair<Millis, QString>> stepped;
    for (const bool jumping : {false, true}) {
        Jumper j(jumping);
        j.set({j.cond(R"({"kind":"time","at":"09:00"})")},
              {makeGesture(Gesture::Nod, true), makeSay(QStringLiteral("Hello")), makeWait(kHour)});
        j.runtime->runUntil(test::at("2026-12-14 12:00"));
        if (!jumping) {
            stepped = j.got;
            continue;
        }
        EXPECT_EQ(j.got, stepped);
        EXPECT_GT(j.runtime->skippedTicks(), 0);
    }
    ASSERT_GE(stepped.size(), 3);
    EXPECT_EQ(stepped.at(2).first, test::at("2026-12-14 09:00:02")) << stepped.at(2).second.toStdString();
}

} // namespace
} // namespace ts
