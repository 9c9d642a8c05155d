#pragma once
// LogRetention: how long the detailed sensor log is kept (the person's choice: 7 days, 30 days,
// 90 days, a year or for ever), stored in the settings table and applied with SensorStore::thinLog
// when it is chosen, when the program starts and once a day of house time. Thinning removes old
// rows of sensor_log only, keeping each sensor's last value before the cut (see thinLog): sensors,
// behaviours, recordings, samples and models are never touched.

#include "core/store/database.h"
#include "core/store/sensorstore.h"

#include <QList>

namespace ts {

class LogRetention
{
public:
    /// The periods a person may choose, shortest first; 0 means "forever".
    static QList<Millis> choices();
    /// What is used until a person chooses: nothing is thinned.
    static constexpr Millis kDefault = 0;

    /// Reads the stored choice (the default when there is none or it cannot be read).
    LogRetention(Database& db, SensorStore& store);

    Millis period() const { return m_period; }
    /// Stores the choice and applies it at once; a period that is not one of choices() is refused.
    Status setPeriod(Millis keep);
    /// Thins the log now; returns how many rows were removed (0 when kept for ever).
    Result<qint64> apply();
    /// Called with the house time as it moves: applies once per house day.
    void onTick(Millis now);
    /// The house time from which onTick() applies next (the start of the next house day after apply()).
    Millis nextDue() const { return m_nextDay; }

private:
    Database& m_db;
    SensorStore& m_store;
    Millis m_period = kDefault;
    Millis m_nextDay = 0;
};

} // namespace ts
