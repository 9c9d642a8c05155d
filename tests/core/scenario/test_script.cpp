#include "core/scenario/script.h"
#include "support/testdb.h"

#include <gtest/gtest.h>

using namespace ts;

namespace {

struct ScriptTest : testing::Test
{
    HouseModel house = test::robotHouse();

    Result<Script> parse(const char* events)
    {
        const QByteArray json =
            QByteArray("{\"format\":\"teachshow-script\",\"version\":1,\"events\":") + events + "}";
        return script::parse(json, QStringLiteral("day.json"), house);
    }
    QString error(const char* events)
    {
        auto r = parse(events);
        EXPECT_FALSE(r.ok());
        return r.ok() ? QString() : r.error();
    }
};

} // namespace

TEST_F(ScriptTest, ResolvesSensorsAndPlacesByNameOrId)
{
    auto s = parse(R"([
        {"at": "08:05", "do": "walk", "place": "kitchen entrance"},
        {"at": "08:06", "do": "set", "sensor": "Microwave", "value": "On"},
        {"at": "08:06:30", "do": "set", "sensor": 62, "value": "open"},
        {"at": "08:07", "do": "press", "sensor": "Doorbell"},
        {"at": "12:00", "do": "sit", "place": "Sofa Seat 0"},
        {"at": "13:00", "do": "stand"},
        {"at": "13:01", "do": "walk", "to": [1.0, 1.0]},
        {"at": "14:00", "do": "tray", "value": "full"}])");
    ASSERT_TRUE(s.ok()) << s.error().toStdString();
    ASSERT_EQ(s->entries.size(), 8);
    EXPECT_EQ(s->entries[0].event.action, ScriptEvent::Action::Walk);
    EXPECT_EQ(s->entries[0].event.placeId, 7);
    EXPECT_EQ(s->entries[1].event.sensorId, 54);
    EXPECT_EQ(s->entries[1].event.value, 1);
    EXPECT_EQ(s->entries[2].event.value, 1); // "open" is the microwave door's on word
    EXPECT_EQ(s->entries[2].event.at, 8 * kHour + 6 * kMinute + 30 * kSecond);
    EXPECT_EQ(s->entries[3].event.sensorId, 59);
    EXPECT_EQ(s->entries[4].event.placeId, 50);
    EXPECT_EQ(s->entries[6].event.point, QPointF(1.0, 1.0));
    EXPECT_EQ(s->entries[7].event.value, 1);
}

TEST_F(ScriptTest, ExpandsDailyAndWeekdayEventsOverARun)
{
    auto s = parse(R"([
        {"at": "12:00", "every": "day", "do": "press", "sensor": "Doorbell"},
        {"at": "09:00", "days": ["Mon", "Wednesday", "fri"], "do": "stand"},
        {"at": "10:00", "day": 1, "do": "stand"}])");
    ASSERT_TRUE(s.ok()) << s.error().toStdString();
    // Monday 2026-12-14 08:00 for one week
    const Millis from = test::at("2026-12-14 08:00");
    const QList<ScriptEvent> events = s->expand(from, from + 7 * kDay);
    int bells = 0, stands = 0;
    for (const ScriptEvent& e : events) {
        if (e.action == ScriptEvent::Action::Press)
            ++bells;
        else
            ++stands;
    }
    EXPECT_EQ(bells, 7);
    EXPECT_EQ(stands, 3 + 1); // Mon, Wed, Fri at 09:00 (next Monday is past the end), and day 1 at 10:00
    EXPECT_TRUE(std::is_sorted(events.begin(), events.end(),
                               [](const ScriptEvent& a, const ScriptEvent& b) { return a.at < b.at; }));
    EXPECT_EQ(events.first().at, test::at("2026-12-14 09:00"));
    EXPECT_EQ(events[1].at, test::at("2026-12-14 12:00"));
}

TEST_F(ScriptTest, EventsBeforeTheStartAreNotReplayed)
{
    auto s = parse(R"([{"at": "07:00", "do": "stand"}, {"at": "09:00", "do": "stand"}])");
    ASSERT_TRUE(s.ok());
    const Millis from = test::at("2026-12-14 08:00");
    const auto events = s->expand(from, from + kDay);
    ASSERT_EQ(events.size(), 1);
    EXPECT_EQ(events[0].at, test::at("2026-12-14 09:00"));
}

TEST_F(ScriptTest, RefusalsNameTheEventTheFieldAndTheReason)
{
    EXPECT_EQ(error(R"([{"at": "25:61", "do": "stand"}])"),
              QStringLiteral("day.json: events[0].at: \"25:61\" is not a time of day (use 24-hour \"08:30\" "
                             "or \"14:05:30\")"));
    EXPECT_EQ(error(R"([{"at": "08:00", "do": "walk", "place": "Sofaa"}])"),
              QStringLiteral("day.json: events[0].place: there is no place \"Sofaa\" in UH Robot House"));
    EXPECT_EQ(error(R"([{"at": "08:00", "do": "set", "sensor": "Kettle", "value": "hot"}])"),
              QStringLiteral("day.json: events[0].value: should be a number, \"On\" or \"Off\""));
    EXPECT_EQ(error(R"([{"at": "08:00", "do": "set", "sensor": 4242, "value": 1}])"),
              QStringLiteral("day.json: events[0].sensor: there is no sensor 4242 in UH Robot House"));
    EXPECT_EQ(
        error(R"([{"at": "08:00", "do": "dance"}])"),
        QStringLiteral("day.json: events[0].do: \"dance\" is not something a script can do (use set, press, "
                       "walk, sit, lie, stand, tray, answer, pick_up or put_down)"));
    EXPECT_EQ(error(R"([{"at": "08:00", "do": "answer", "choice": 0}])"),
              QStringLiteral(
                  "day.json: events[0].choice: should be the number of the answer, 1 to 6 (1 = the first)"));
    EXPECT_EQ(error(R"([{"at": "08:00", "do": "answer", "choice": "yes"}])"),
              QStringLiteral(
                  "day.json: events[0].choice: should be the number of the answer, 1 to 6 (1 = the first)"));
    EXPECT_EQ(error(R"([{"at": "08:00", "days": [], "do": "stand"}])"),
              QStringLiteral("day.json: events[0].days: should list at least one weekday"));
    EXPECT_EQ(error(R"([{"at": "08:00", "do": "walk", "to": [100, 100]}])"),
              QStringLiteral("day.json: events[0].to: is not inside any room"));
    auto broken = script::parse("{\"format\":", QStringLiteral("cut.json"), house);
    ASSERT_FALSE(broken.ok());
    EXPECT_TRUE(broken.error().startsWith(QStringLiteral("cut.json: not valid JSON")));
}
