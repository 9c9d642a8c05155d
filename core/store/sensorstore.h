#pragma once
// SensorStore: the sensors table and the sensor log (paper III-B3, III-B7).
//
// It keeps every sensor row in memory and writes through to the database: a change updates the
// row (value, previous value, time of the change, last active value and time) and appends one log
// row, in one transaction. Time always comes from the Clock. Readers on the engine's hot path use
// find()/value() (memory); history questions go to the log through its covering index.
//
// Guarantees: a change that fails to save leaves memory and database as they were; setting a
// sensor to the value it already has changes nothing and logs nothing. A change that finds the
// database busy (another process writing for longer than the busy timeout) is not dropped: it is
// taken in memory, queued, and written, in order and with its own time, before the next change or at
// flush(). Retiring a sensor keeps its row and history (retired_sensors); it is no longer listed.

#include "core/clock/clock.h"
#include "core/store/sensor.h"
#include "core/util/result.h"

#include <QHash>
#include <QList>
#include <QObject>
#include <QSqlQuery>
#include <functional>
#include <memory>
#include <optional>

namespace ts {

class Database;

struct SensorUpdate
{
    int id = 0;
    double value = 0;
    std::optional<QString> text; ///< set the sensor's text too (what the robot says)
    /// When it happened, if before now (a real home's message arrived between two steps); never later
    /// than now nor earlier than the sensor's last change, so its log stays in order.
    std::optional<Millis> at = std::nullopt;
};

class SensorStore : public QObject
{
    Q_OBJECT
public:
    /// The store over `db`'s sensors, read into memory; fails with a plain reason when they cannot be read
    /// (nothing is half-read: there is no store then).
    static Result<std::unique_ptr<SensorStore>> open(Database& db, const Clock& clock,
                                                     QObject* parent = nullptr);
    ~SensorStore() override;

    /// Reads all sensor rows into memory; call after the database changed underneath.
    Status reload();

    /// Runs `body` in one write transaction (joining an outer one) and commits it. When the body or the
    /// commit fails, the database rolls back and, once the outermost transaction has rolled back, memory
    /// is read again to match it: a failed change of sensors together with other tables (a behaviour and
    /// its flags, a house, an import) leaves neither the tables nor memory half-done. Returns the body's
    /// failure, or the commit's.
    Status changeTogether(const std::function<Status()>& body);

    /// Adds a sensor, or redefines it (name, type, words...) keeping its current value if it exists.
    /// A new sensor's initial value is logged at the current time.
    Status define(const SensorDef& def);
    Status defineMany(const QList<SensorDef>& defs);
    /// Deletes a sensor and its history (for sensors the program made, such as a behaviour's flags).
    Status remove(int id);
    /// Retires a sensor the house no longer has: its row moves to retired_sensors, its history stays,
    /// and it disappears from memory, lists and conditions. `house` names the house it belonged to.
    Status retire(int id, const QString& house);
    /// Brings back those of `ids` that are retired, with their values and history. Returns how many.
    Result<int> unretire(const QList<int>& ids);
    /// Ids of the retired sensors, ordered.
    QList<int> retiredIds() const;

    /// Writes the changes queued while the database was busy; fails (keeping them) while it still is.
    Status flush();
    /// How many changes wait to be written.
    int pendingWrites() const { return static_cast<int>(m_pending.size()); }

    /// Sets a value now. Returns true when it changed (and was logged).
    Result<bool> set(int id, double value);
    Result<bool> set(int id, double value, const QString& text);
    /// Several changes at the same moment, in one transaction (all or none).
    Status setMany(const QList<SensorUpdate>& updates);

    const SensorState* find(int id) const;
    /// All sensors, ordered by id.
    QList<SensorState> all() const;
    QList<int> ids() const;
    bool contains(int id) const { return m_sensors.contains(id); }
    /// First sensor with this name (case-insensitive); 0 when there is none.
    int idByName(const QString& name) const;
    /// A free id in [from, to], or 0 when the range is full.
    int freeId(int from, int to) const;

    // The questions behaviours ask (DESIGN.md section 4).
    std::optional<double> value(int id) const;
    /// How long the sensor has had its current value.
    std::optional<Millis> timeInValue(int id) const;
    /// Did the sensor have value v at any moment within the last `window` (including now)?
    bool hadValueWithin(int id, double v, Millis window) const;
    /// The sensor's value at house time t, from the log; nothing before its first log row.
    std::optional<double> valueAt(int id, Millis t) const;
    /// Number of log rows (all sensors).
    qint64 logSize() const;
    /// Retention: removes log rows older than `before`, keeping for each sensor the last row at or
    /// before it, so valueAt(t) still answers for every t >= before. Only the log is touched (never
    /// sensors, behaviours, recordings or models). Returns how many rows were removed.
    Result<qint64> thinLog(Millis before);

    /// Increases with every change; lets callers cache derived state.
    quint64 revision() const { return m_revision; }
    const Clock& clock() const { return m_clock; }
    Database& database() const { return m_db; }

    /// `s` after its value became `value` at `at`: value, previous value, time of the change and "last
    /// active" (the one home of that rule; the Explainer replays the log through it).
    static SensorState applyChange(const SensorState& s, double value, Millis at);

signals:
    void sensorChanged(int id, double value, double previous, ts::Millis at);
    void sensorsRedefined();

private:
    SensorStore(Database& db, const Clock& clock, QObject* parent);
    /// A change as it must reach the database: the row's new state, and a log row if the value moved.
    struct Write
    {
        SensorState state;
        bool logged = false;
        Millis at = 0;
    };
    /// Computes the change; false when it changes nothing.
    static bool makeWrite(const SensorState& s, double value, const std::optional<QString>& text, Millis at,
                          Write& out);
    Status writeRow(const Write& w);
    /// Writes the queue, then `writes`, in one transaction. On a busy database the writes join the
    /// queue and `queued` is set; any other failure leaves the queue as it was.
    Status persist(const QList<Write>& writes, bool& queued);

    Database& m_db;
    const Clock& m_clock;
    QHash<int, SensorState> m_sensors;
    quint64 m_revision = 0;
    QList<Write> m_pending;
    mutable QSqlQuery m_update;
    mutable QSqlQuery m_log;
    mutable QSqlQuery m_valueAt;
    mutable QSqlQuery m_seenIn;
};

} // namespace ts
