#pragma once
// Runs behaviours (JSON) against a script through the scripted world and the house runtime, as
// `teachshow simulate --world scripted` does, and keeps every history entry for assertions.

#include "core/behaviour/history.h"
#include "core/runtime/houseruntime.h"
#include "core/scenario/scriptedworld.h"
#include "support/testdb.h"

#include <memory>

namespace ts::test {

struct ScenarioRun
{
    explicit ScenarioRun(Millis start);
    /// Imports a behaviours file's text; fails the test on error.
    void importBehaviours(const QByteArray& json, const QString& name = QStringLiteral("behaviours.json"));
    /// Loads a script file (path) and runs until start + span.
    void run(const QString& scriptPath, Millis span);
    void runFor(Millis span, const QList<ScriptEvent>& events = {});
    /// History entries of this event kind whose detail contains `text`.
    QList<HistoryEntry> entries(HistoryEntry::Event e, const QString& detailContains = {},
                                const QString& behaviour = {}) const;

    HouseFixture fx;
    std::unique_ptr<ScriptedWorld> world;
    std::unique_ptr<HouseRuntime> runtime;
    HouseIndex* index = nullptr; ///< the runtime's
    QList<HistoryEntry> log;
    QStringList problems;
    Millis start;
};

} // namespace ts::test
