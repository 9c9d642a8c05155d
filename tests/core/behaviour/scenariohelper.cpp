#include "scenariohelper.h"

#include "scenario/runner.h"
#include "scenario/script.h"

#include <gtest/gtest.h>

namespace ts::test {

ScenarioRun::ScenarioRun(Millis s) : fx(s), start(s)
{
    index = std::make_unique<HouseIndex>(*fx.db, *fx.store);
    service = std::make_unique<BehaviourService>(*fx.db, *fx.store, *index);
    Status ok = service->ensureBuiltInSkills();
    EXPECT_TRUE(ok.ok()) << ok.error().toStdString();
    world = std::make_unique<ScriptedWorld>(*fx.store, fx.house, fx.clock);
    history = std::make_unique<ActionHistory>(*fx.db);
    outbox = std::make_unique<Outbox>(*fx.db);
    scheduler = std::make_unique<Scheduler>(*fx.store, *index, world->robot(), 1);
    scheduler->setHistory(history.get());
    scheduler->setOutbox(outbox.get());
    QObject::connect(scheduler.get(), &Scheduler::recorded, [this](const HistoryEntry& e) { log << e; });
}

void ScenarioRun::importBehaviours(const QByteArray& json, const QString& name)
{
    auto n = service->importJson(json, name);
    ASSERT_TRUE(n.ok()) << n.error().toStdString();
    Status s = scheduler->reload();
    ASSERT_TRUE(s.ok()) << s.error().toStdString();
}

void ScenarioRun::run(const QString& scriptPath, Millis span)
{
    auto script = script::load(scriptPath, fx.house);
    ASSERT_TRUE(script.ok()) << script.error().toStdString();
    runFor(span, script->expand(start, start + span));
}

void ScenarioRun::runFor(Millis span, const QList<ScriptEvent>& events)
{
    ScenarioRunner runner(*world, *scheduler, fx.clock);
    runner.setEvents(events);
    runner.runUntil(fx.clock.now() + span);
    problems << runner.problems();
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
