#pragma once
// ShowFixture: the robot house in an in-memory database on a stepped clock, the session (Box2D house,
// engine) over it and Show Me wired to it, as the program builds them; the person's doings as short
// calls, and a record of what the robot said.

#include "gui/session/session.h"
#include "gui/show/showme.h"
#include "support/testdb.h"

#include <memory>

namespace ts::test {

struct ShowFixture
{
    explicit ShowFixture(Millis start);
    ~ShowFixture();

    gui::Session& session() { return *m_session; }
    gui::ShowMe& showMe() { return *m_showMe; }
    Millis now() const { return house.clock.now(); }
    void run(Millis d) { m_session->runFor(d); }

    int place(const QString& name) const;
    int sensor(const QString& name) const;
    /// The person walks to the place (and the house runs until they are there, at most 2 minutes).
    void walkTo(const QString& placeName);
    void sit(const QString& placeName);
    void stand();
    /// Switches a sensor by name to its active (on) or inactive value.
    void set(const QString& sensorName, bool on);
    bool activityOn(const QString& activityName) const;
    bool robotAt(const QString& placeName) const;

    /// Teaches a user behaviour from its JSON form (docs/behaviour-format.md); fails the test on error.
    int teach(const QByteArray& json);
    /// When the robot first said something containing `words` at or after `from` (0: not said).
    Millis saidAt(const QString& words, Millis from = 0) const;

    HouseFixture house;
    QList<std::pair<Millis, QString>> said;

private:
    void apply(ScriptEvent::Action action, int placeOrSensor, double value = 0);

    std::unique_ptr<gui::Session> m_session;
    std::unique_ptr<gui::ShowMe> m_showMe;
};

} // namespace ts::test
