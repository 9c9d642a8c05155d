// Once per occasion (issue 11, item 5): the documented "taps left running" behaviour, which has no
// memory of its own, tells the carer once while the taps run, not every 500 ms; it tells again
// after the taps were off and on again; and the outbox holds back the same message to the same
// contact for 10 minutes whatever a behaviour does.
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/behaviourstore.h"
#include "core/behaviour/houseindex.h"
#include "core/behaviour/outbox.h"
#include "core/behaviour/scheduler.h"
#include "core/scenario/scriptedworld.h"
#include "support/testdb.h"
#include "support/testindex.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

namespace ts {
namespace {

constexpr int kHotTap = 1; // "Water Pipe Sink Hot" in the robot house

QByteArray tapsFile(const QJsonValue& once = QJsonValue::Undefined)
{
    QJsonObject taps{
        {"name", "Taps left running"},
        {"priority", 90},
        {"interruptible", false},
        {"conditions", QJsonArray{QJsonObject{
                           {"kind", "sensor"}, {"sensor", "Water Pipe Sink Hot"}, {"value", "Running"}}}},
        {"actions",
         QJsonArray{QJsonObject{
             {"do", "tell_carer"}, {"contact", "Anna"}, {"message", "The kitchen tap is running"}}}}};
    if (!once.isUndefined())
        taps.insert("once_per_occasion", once);
    return QJsonDocument(QJsonObject{{"format", "teachshow-behaviours"},
                                     {"version", 1},
                                     {"behaviours", QJsonArray{taps}}})
        .toJson();
}

struct OccasionTest : testing::Test
{
    OccasionTest()
        : indexOpened(ts::test::openIndex(*fx.db, *fx.store)), index(*indexOpened),
          service(*fx.db, *fx.store, index), outbox(*fx.db)
    {
        EXPECT_TRUE(service.ensureBuiltInSkills().ok());
        world = std::make_unique<ScriptedWorld>(*fx.store, fx.house, fx.clock);
        scheduler = std::make_unique<Scheduler>(*fx.store, index, world->robot(), 1);
        scheduler->setOutbox(&outbox);
    }
    void import(const QByteArray& file)
    {
        auto n = service.importJson(file, QStringLiteral("taps.json"));
        ASSERT_TRUE(n.ok()) << n.error().toStdString();
        ASSERT_TRUE(scheduler->reload().ok());
    }
    void taps(bool on) { ASSERT_TRUE(fx.store->set(kHotTap, on ? 1 : 0).ok()); }
    void run(Millis span)
    {
        for (Millis t = 0; t < span; t += Scheduler::kTickPeriod) {
            fx.clock.advance(Scheduler::kTickPeriod);
            world->step(Scheduler::kTickPeriod);
            scheduler->tick();
        }
    }
    qsizetype sent()
    {
        auto m = outbox.messages();
        EXPECT_TRUE(m.ok());
        return m.ok() ? m->size() : -1;
    }

    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    std::unique_ptr<HouseIndex> indexOpened;
    HouseIndex& index;
    BehaviourService service;
    Outbox outbox;
    std::unique_ptr<ScriptedWorld> world;
    std::unique_ptr<Scheduler> scheduler;
};

TEST_F(OccasionTest, TheTapsLeftRunningForTwelveMinutesSendOneMessage)
{
    import(tapsFile());
    taps(true);
    run(12 * kMinute);
    EXPECT_EQ(sent(), 1);
}

TEST_F(OccasionTest, ItTellsAgainAfterTheTapsWentOffAndOnAgain)
{
    import(tapsFile());
    taps(true);
    run(2 * kMinute);
    taps(false);
    run(kMinute);
    EXPECT_EQ(sent(), 1) << "nothing while they are off";
    // The outbox would hold back the same words within 10 minutes: wait that out, so this shows the
    // behaviour re-armed.
    run(10 * kMinute);
    taps(true);
    run(3 * kMinute);
    EXPECT_EQ(sent(), 2);
}

TEST_F(OccasionTest, TellingACarerIsOncePerOccasionByDefaultAndTheFileMaySayOtherwise)
{
    import(tapsFile());
    auto all = service.behaviours();
    ASSERT_TRUE(all.ok());
    bool found = false;
    for (const Behaviour& b : *all)
        if (b.name == QStringLiteral("Taps left running")) {
            found = true;
            EXPECT_TRUE(b.oncePerOccasion);
            ASSERT_TRUE(service.setOncePerOccasion(b.id, false).ok());
        }
    ASSERT_TRUE(found);
    // Stored: a new store reads the flag back, and the export writes it.
    auto reloaded = BehaviourStore(*fx.db, index).loadAll();
    ASSERT_TRUE(reloaded.ok());
    for (const Behaviour& b : *reloaded) {
        if (b.name == QStringLiteral("Taps left running")) {
            EXPECT_FALSE(b.oncePerOccasion);
        }
    }
    auto out = service.exportJson();
    ASSERT_TRUE(out.ok());
    const QJsonObject taps =
        QJsonDocument::fromJson(*out).object().value("behaviours").toArray().at(0).toObject();
    EXPECT_EQ(taps.value("once_per_occasion"), QJsonValue(false));
}

TEST_F(OccasionTest, WithoutTheLatchTheOutboxStillSendsTheSameMessageAtMostOnceInTenMinutes)
{
    import(tapsFile(false));
    taps(true);
    run(12 * kMinute);
    EXPECT_EQ(sent(), 2) << "at 08:00 and again after 10 minutes";
}

TEST_F(OccasionTest, TheRepeatIntervalCanBeConfiguredOrSwitchedOff)
{
    outbox.setRepeatInterval(0);
    auto a = outbox.send(test::at("2026-12-14 08:00"), QStringLiteral("Anna"), QStringLiteral("Hi"), {});
    auto b = outbox.send(test::at("2026-12-14 08:00"), QStringLiteral("Anna"), QStringLiteral("Hi"), {});
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_FALSE(b->heldBack);
    ASSERT_TRUE(
        fx.db->run(QStringLiteral("INSERT INTO settings (key, value) VALUES ('outbox_repeat_seconds', '60')"))
            .ok());
    Outbox configured(*fx.db);
    EXPECT_EQ(configured.repeatInterval(), kMinute);
    auto c =
        configured.send(test::at("2026-12-14 08:00:30"), QStringLiteral("anna"), QStringLiteral("Hi"), {});
    ASSERT_TRUE(c.ok());
    EXPECT_TRUE(c->heldBack) << "the same contact, whatever the case";
    auto d =
        configured.send(test::at("2026-12-14 08:01:30"), QStringLiteral("Anna"), QStringLiteral("Hi"), {});
    ASSERT_TRUE(d.ok());
    EXPECT_FALSE(d->heldBack);
    auto e =
        configured.send(test::at("2026-12-14 08:01:31"), QStringLiteral("Bob"), QStringLiteral("Hi"), {});
    ASSERT_TRUE(e.ok());
    EXPECT_FALSE(e->heldBack) << "another contact";
}

TEST_F(OccasionTest, AFileSayingSomethingElseThanTrueOrFalseIsRefused)
{
    auto n = service.importJson(tapsFile(QStringLiteral("yes")), QStringLiteral("taps.json"));
    ASSERT_FALSE(n.ok());
    EXPECT_TRUE(n.error().contains(QStringLiteral("once_per_occasion"))) << n.error().toStdString();
}

} // namespace
} // namespace ts
