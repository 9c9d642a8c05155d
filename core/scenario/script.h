#pragma once
// Script: timed events for a scenario run (`teachshow simulate`, `teachshow render --script`, tests),
// read from a JSON file (docs/script-format.md). Names of sensors and places are resolved against the
// house when the script is read, so a typo is refused before anything runs:
//   "day.json: events[3].place: there is no place "Sofaa" in UH Robot House".
// expand() turns the events (some repeating every day, or on some weekdays) into the absolute,
// time-ordered list for one run; ScriptStream gives the same events one day at a time, so a long run
// of a large script holds one day's events in memory, never the whole span's.

#include "core/house/housemodel.h"
#include "core/util/result.h"
#include "core/util/timeutil.h"

#include <QList>
#include <QPointF>
#include <QSet>
#include <QString>
#include <memory>
#include <optional>

namespace ts {

struct ScriptEvent
{
    enum class Action { Set, Press, Walk, Sit, Lie, Stand, Tray, Answer, PickUp, PutDown };
    Action action = Action::Set;
    Millis at = 0;    ///< absolute house time (after expand); before: time of day + day offset
    int sensorId = 0; ///< Set, Press; PickUp, PutDown: the object
    double value = 0; ///< Set; Tray: 1 full, 0 empty; Answer: the choice, 1 = the first
    int placeId = 0;  ///< Walk, Sit, Lie (0 when Walk goes to `point`); PutDown (-1: the robot's tray)
    std::optional<QPointF> point;
    QString source; ///< "events[3]", for messages
};

QString scriptActionName(ScriptEvent::Action action);

struct ScriptEntry
{
    ScriptEvent event; ///< `at` holds the time of day
    int day = 0;       ///< first day (0 = the run's first day)
    bool everyDay = false;
    QSet<int> weekdays; ///< 1 = Monday ... 7 = Sunday; empty = every day
};

struct Script
{
    QList<ScriptEntry> entries;

    /// The events falling in [from, to), ordered by time (stable for equal times: file order).
    /// Holds them all: for long spans use ScriptStream.
    QList<ScriptEvent> expand(Millis from, Millis to) const;
    /// The events of one day (the day starting at `dayStart`) that fall in [from, to), in order.
    QList<ScriptEvent> eventsOfDay(Millis dayStart, Millis from, Millis to) const;
};

/// The events of a script in [from, to) in time order, made a day at a time as they are read, or
/// those of a list given whole. Equal to Script::expand(), in memory for one day of events.
class ScriptStream
{
public:
    ScriptStream() = default;
    ScriptStream(const Script& script, Millis from, Millis to);
    /// Events given whole (sorted here by time, stable).
    explicit ScriptStream(QList<ScriptEvent> events);

    /// The next event, or nullptr when there is none.
    const ScriptEvent* peek();
    /// Moves past the next event.
    void pop();

private:
    void fill();

    std::shared_ptr<const Script> m_script;
    Millis m_from = 0, m_to = 0;
    Millis m_nextDay = 0; ///< start of the next day to make
    QList<ScriptEvent> m_buffer;
    qsizetype m_next = 0;
};

namespace script {

Result<Script> load(const QString& path, const HouseModel& house);
Result<Script> parse(const QByteArray& json, const QString& fileName, const HouseModel& house);

} // namespace script
} // namespace ts
