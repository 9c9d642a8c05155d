#include "simfixture.h"

#include <cmath>

namespace ts::test {

SimFixture::SimFixture(sim::SimOptions options)
{
    world = std::make_unique<sim::SimWorld>(house, *store, clock, options);
    runner = std::make_unique<sim::SimRunner>(*world, clock);
}

CommandStatus SimFixture::runCommand(quint64 id, Millis limit)
{
    runner->runWhile([&] { return !world->robot().status(id).finished(); }, limit);
    return world->robot().status(id);
}

void SimFixture::runFor(Millis duration)
{
    runner->runUntil(clock.now() + duration);
}

QPointF SimFixture::placePoint(int placeId) const
{
    const HousePlace* p = house.place(placeId);
    return p ? QPointF(p->x, p->y) : QPointF();
}

ScriptEvent SimFixture::event(ScriptEvent::Action action, int placeOrSensor, double value) const
{
    ScriptEvent e;
    e.action = action;
    e.at = clock.now();
    if (action == ScriptEvent::Action::Set || action == ScriptEvent::Action::Press)
        e.sensorId = placeOrSensor;
    else
        e.placeId = placeOrSensor;
    e.value = value;
    e.source = QStringLiteral("test");
    return e;
}

double distance(const QPointF& a, const QPointF& b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

} // namespace ts::test
