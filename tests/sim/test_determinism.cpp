#include "simfixture.h"

#include <gtest/gtest.h>

using namespace ts;
using namespace ts::sim;

namespace {

/// A busy hour: the person walks, sits and switches things every few minutes; the robot is sent
/// around, comes to the person, talks and moves its tray.
struct ScriptedHour
{
    explicit ScriptedHour(quint64 seed) : fixture(options(seed)) {}
    static SimOptions options(quint64 seed)
    {
        SimOptions o;
        o.seed = seed;
        return o;
    }

    quint64 run()
    {
        test::SimFixture& f = fixture;
        const Millis t0 = f.clock.now();
        QList<ScriptEvent> events;
        auto add = [&](int minute, ScriptEvent::Action a, int id, double value = 0) {
            ScriptEvent e = f.event(a, id, value);
            e.at = t0 + minute * kMinute;
            events.append(e);
        };
        using A = ScriptEvent::Action;
        const int walks[] = {46, 15, 44, 43, 7, 41, 14, 40};
        for (int i = 0; i < 8; ++i) {
            add(i * 7, A::Walk, walks[i]);
            add(i * 7 + 2, A::Set, 51, i % 2); // kettle
            add(i * 7 + 3, A::Press, 59);      // doorbell
            add(i * 7 + 4, i % 2 ? A::Lie : A::Sit, i % 2 ? 57 : 50 + i % 5);
            add(i * 7 + 6, A::Stand, 0);
        }
        f.runner->addEvents(events);
        const int goals[] = {40, 44, 15, 42, 14, 43};
        for (int m = 0; m < 60; m += 5) {
            f.runner->runUntil(t0 + m * kMinute);
            Robot& r = f.world->robot();
            if (m % 15 == 10)
                r.start(RobotCommand::moveToPerson());
            else
                r.start(RobotCommand::moveTo(goals[(m / 5) % 6]));
            r.start(RobotCommand::say(QStringLiteral("It is %1 minutes past").arg(m)));
            r.start(RobotCommand::tray(m % 10 == 0));
        }
        f.runner->runUntil(t0 + kHour);
        logRows = f.store->logSize();
        return f.world->stateHash();
    }

    test::SimFixture fixture;
    qint64 logRows = 0;
};

} // namespace

TEST(Determinism, TheSameScriptAndSeedGiveTheSameHour)
{
    ScriptedHour a(7), b(7);
    const quint64 ha = a.run();
    const quint64 hb = b.run();
    EXPECT_EQ(ha, hb);
    EXPECT_EQ(a.logRows, b.logRows);
    EXPECT_GT(a.logRows, 200); // it was a busy hour
    EXPECT_EQ(a.fixture.world->ticks(), 30u * 3600u);
    EXPECT_EQ(a.fixture.clock.now() - test::at("2026-12-14 08:00"), kHour);
    EXPECT_TRUE(a.fixture.runner->problems().isEmpty())
        << a.fixture.runner->problems().join('\n').toStdString();
}

TEST(Determinism, AnotherSeedGivesAnotherHour)
{
    ScriptedHour a(7), c(8);
    EXPECT_NE(a.run(), c.run()); // the person walks at a slightly different pace
}
