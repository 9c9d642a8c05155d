// Sharing behaviours between homes: a behaviour taught in Teach Me in one database, exported, and
// imported into another runs the same; an import that names what the house lacks lists all of it
// and changes nothing.
#include "../behaviour/scenariohelper.h"
#include "core/behaviour/behaviourcheck.h"
#include "core/behaviour/templatespec.h"

#include <QJsonDocument>
#include <gtest/gtest.h>

namespace ts::test {
namespace {

const Millis kStart = at("2026-12-14 08:00");

// A taught behaviour (the whenever template) and a technical one with the robot's new signals.
void teach(ScenarioRun& run)
{
    const QJsonObject spec = QJsonDocument::fromJson(R"({
        "template": "whenever", "name": "Microwave opened",
        "trigger": {"kind": "sensor", "sensor": "Microwave door", "value": "Open"},
        "actions": [{"do": "move_to", "place": "Kitchen Entrance"}, {"do": "light", "colour": "yellow"},
                    {"do": "gesture", "gesture": "nod"}, {"do": "say", "text": "The microwave is open"}]})")
                                 .object();
    auto s = TemplateSpec::fromJson(spec, *run.index);
    ASSERT_TRUE(s.ok()) << s.error().toStdString();
    auto id = run.runtime->behaviours().create(*s);
    ASSERT_TRUE(id.ok()) << id.error().toStdString();
    run.importBehaviours(R"({"format": "teachshow-behaviours", "version": 1, "behaviours": [
        {"name": "Ask on the sofa", "priority": 40,
         "conditions": [{"kind": "person_at", "place": "Sofa Seat 0"}],
         "actions": [{"do": "ask", "question": "Tea or coffee?", "wait": true,
                      "answers": [{"text": "Tea", "sensor": "TV"}, {"text": "Coffee", "sensor": "Living room lamp"}]},
                     {"do": "say", "text": "Coming up"}]}]})");
}

QStringList trace(const ScenarioRun& run)
{
    QStringList out;
    for (const HistoryEntry& e : run.log)
        out << QStringLiteral("%1 %2 %3 %4")
                   .arg(housetime::format(e.at), e.behaviourName, historyEventName(e.event), e.detail);
    return out;
}

TEST(Sharing, ABehaviourExportedFromOneHomeRunsTheSameInAnother)
{
    ScenarioRun here(kStart);
    teach(here);
    auto file = here.runtime->behaviours().exportJson();
    ASSERT_TRUE(file.ok()) << file.error().toStdString();

    ScenarioRun there(kStart);
    auto root = QJsonDocument::fromJson(*file).object();
    QStringList skills;
    const auto skillsThere = there.runtime->behaviours().skills();
    ASSERT_TRUE(skillsThere.ok());
    for (const Behaviour& b : *skillsThere)
        skills << b.name;
    EXPECT_EQ(missingInHome(root, *there.index, skills), QStringList());
    there.importBehaviours(*file, QStringLiteral("exported.json"));

    const QString script = QStringLiteral(TEACHSHOW_TEST_DATA "/uh/share.script.json");
    here.run(script, 2 * kHour);
    there.run(script, 2 * kHour);
    EXPECT_TRUE(here.problems.isEmpty()) << here.problems.join(QLatin1Char('\n')).toStdString();
    const QStringList a = trace(here), b = trace(there);
    EXPECT_EQ(a, b);
    // It did run: the microwave behaviour's steps, and the question answered with "Coffee".
    EXPECT_TRUE(a.join(QLatin1Char('\n'))
                    .contains(QStringLiteral("08:10:10 Microwave opened action say “The microwave is open”")))
        << a.join(QLatin1Char('\n')).toStdString();
    EXPECT_EQ(there.fx.store->value(64).value_or(-1), 1); // "Coffee" set the living room lamp's sensor
    EXPECT_EQ(there.fx.store->value(49).value_or(-1), 0);
    EXPECT_FALSE(there.entries(HistoryEntry::Event::Action, QStringLiteral("say “Coming up”")).isEmpty());
}

TEST(Sharing, WhatTheHouseLacksIsListedAllAtOnce)
{
    ScenarioRun run(kStart);
    const QJsonObject file = QJsonDocument::fromJson(R"({"format": "teachshow-behaviours", "version": 1,
        "user_behaviours": [{"template": "whenever", "name": "Garden gate",
            "trigger": {"kind": "sensor", "sensor": "Garden gate", "value": 1},
            "actions": [{"do": "move_to", "place": "Conservatory"}, {"do": "skill", "skill": "dance"}]}],
        "behaviours": [{"name": "Gate again", "conditions": [{"kind": "person_in", "room": "Attic"},
            {"kind": "sensor", "sensor": "Garden gate", "value": 1}], "actions": [{"do": "say", "text": "Hi"}]}]})")
                                 .object();
    QStringList skills;
    const auto known = run.runtime->behaviours().skills();
    ASSERT_TRUE(known.ok());
    for (const Behaviour& b : *known)
        skills << b.name;
    const QStringList missing = missingInHome(file, *run.index, skills);
    EXPECT_EQ(missing,
              QStringList({QStringLiteral("the place “Conservatory” (used by “Garden gate”)"),
                           QStringLiteral("the room “Attic” (used by “Gate again”)"),
                           QStringLiteral("the sensor “Garden gate” (used by “Garden gate”, “Gate again”)"),
                           QStringLiteral("the skill “dance” (used by “Garden gate”)")}));
}

} // namespace
} // namespace ts::test
