#pragma once
// GuiFixture: a robot house in an in-memory database on a stepped clock, a Session over it and the
// main window, as the program builds them; and a record of everything the robot said, with the time.

#include "gui/main/mainwindow.h"
#include "gui/session/session.h"
#include "support/testdb.h"

#include <QList>
#include <memory>

namespace ts::test {

struct Said
{
    Millis at = 0;
    QString words;
};

struct GuiFixture
{
    explicit GuiFixture(Millis start);
    ~GuiFixture();

    gui::Session& session() { return *m_session; }
    gui::MainWindow& window() { return *m_window; }
    sim::SimWorld& world() { return m_session->world(); }
    Millis now() const { return house.clock.now(); }

    /// The first time after `from` the robot said `words` (0 when it did not).
    Millis saidAt(const QString& words, Millis from = 0) const;
    int timesSaid(const QString& words) const;
    /// Whether the robot is at place `placeId` now.
    bool robotAt(int placeId) const;
    /// Applies a script event now (the person sits, something is switched ...).
    void apply(ScriptEvent::Action action, int placeOrSensor, double value = 1);

    HouseFixture house;
    QList<Said> said;

private:
    std::unique_ptr<gui::Session> m_session;
    std::unique_ptr<gui::MainWindow> m_window;
};

/// Place and sensor ids of the built-in robot house, by name (fails the test when missing).
int placeId(const HouseModel& house, const QString& name);
int sensorId(const HouseModel& house, const QString& name);

} // namespace ts::test
