#pragma once
// A robot house with a simulation on a stepped clock, for the sim tests.

#include "sim/simrunner.h"
#include "sim/simworld.h"
#include "support/testdb.h"

#include <memory>

namespace ts::test {

struct SimFixture : HouseFixture
{
    explicit SimFixture(sim::SimOptions options = {});

    /// Runs until the command finishes or `limit` of house time passes; returns its final status.
    CommandStatus runCommand(quint64 id, Millis limit = 200 * kSecond);
    /// Runs for `duration` of house time.
    void runFor(Millis duration);
    QPointF placePoint(int placeId) const;
    ScriptEvent event(ScriptEvent::Action action, int placeOrSensor = 0, double value = 0) const;

    std::unique_ptr<sim::SimWorld> world;
    std::unique_ptr<sim::SimRunner> runner;
};

double distance(const QPointF& a, const QPointF& b);

} // namespace ts::test
