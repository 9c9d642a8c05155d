#include "scenariohelper.h"

#include "core/scenario/script.h"

#include <gtest/gtest.h>

namespace ts::test {

ScenarioRun::ScenarioRun(Millis s) : fx(s), start(s)
{
    world = std::make_unique<ScriptedWorld>(*fx.store, fx.house, fx.clock);
    runtime = std::make_unique<HouseRuntime>(*fx.db, *fx.store, fx.clock, *world);
    Status ok = runtime->open();
    EXPECT_TRUE(ok.ok()) << ok.error().toStdString();
    index = &runtime->houseIndex();
    QObject::connect(&runtime->scheduler(), &Scheduler::recorded,
                     [this](const HistoryEntry& e) { log << e; });
}

void ScenarioRun::importBehaviours(const QByteArray& json, const QString& name)
{
    auto n = runtime->behaviours().importJson(json, name);
    ASSERT_TRUE(n.ok()) << n.error().toStdString();
}

void ScenarioRun::run(const QString& scriptPath, Millis span)
{
    auto script = script::load(scriptPath, fx.house);
    ASSERT_TRUE(script.ok()) << script.error().toStdString();
    runFor(span, script->expand(start, start + span));
}

void ScenarioRun::runFor(Millis span, const QList<ScriptEvent>& events)
{
    const int before = int(runtime->problems().size());
    runtime->setEvents(events);
    runtime->runUntil(fx.clock.now() + span);
    problems << runtime->problems().mid(before);
}

QList<HistoryEntry> ScenarioRun::entries(HistoryEntry::Event e, const QString& detailContains,
                                         const QString& behaviour) const
{
    QList<HistoryEntry> out;
    for (const HistoryEntry& h : log)
        if (h.event == e &&
            (detailContains.isEmpty() || h.detail.contains(detailContains, Qt::CaseInsensitive)) &&
            (behaviour.isEmpty() || h.behaviourName == behaviour))
            out << h;
    return out;
}

} // namespace ts::test
