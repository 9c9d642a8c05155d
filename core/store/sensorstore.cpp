#include "core/store/sensorstore.h"

#include "core/store/database.h"
#include "core/util/faults.h"
#include "core/util/words.h"

#include <QSqlError>
#include <QVariant>
#include <algorithm>

namespace ts {

namespace {

QVariant optionalValue(const std::optional<double>& v)
{
    return v ? QVariant(*v) : QVariant(QMetaType(QMetaType::Double));
}

QVariant optionalTime(const std::optional<Millis>& v)
{
    return v ? QVariant(*v) : QVariant(QMetaType(QMetaType::LongLong));
}

} // namespace

SensorStore::SensorStore(Database& db, const Clock& clock, QObject* parent)
    : QObject(parent), m_db(db), m_clock(clock), m_update(db.query()), m_log(db.query()),
      m_valueAt(db.query()), m_seenIn(db.query())
{
    m_update.prepare(QStringLiteral(
        "UPDATE sensors SET value = ?, previous_value = ?, changed_at = ?, last_active_value = ?,"
        " last_active_at = ?, text = ? WHERE id = ?"));
    m_log.prepare(QStringLiteral("INSERT INTO sensor_log (sensor_id, at, value) VALUES (?, ?, ?)"));
    m_valueAt.prepare(QStringLiteral(
        "SELECT value FROM sensor_log WHERE sensor_id = ? AND at <= ? ORDER BY at DESC, id DESC LIMIT 1"));
    m_seenIn.prepare(QStringLiteral(
        "SELECT 1 FROM sensor_log WHERE sensor_id = ? AND at > ? AND at <= ? AND value = ? LIMIT 1"));
}

Result<std::unique_ptr<SensorStore>> SensorStore::open(Database& db, const Clock& clock, QObject* parent)
{
    std::unique_ptr<SensorStore> store(new SensorStore(db, clock, parent));
    if (Status s = store->reload(); !s)
        return fail(words::Store::tr("The house's sensors could not be read: %1").arg(s.error()));
    return store;
}

SensorStore::~SensorStore()
{
    // A last try for changes queued while the database was busy.
    faults::check(words::Store::tr("saving the sensor changes that waited for a busy database"), flush());
}

Status SensorStore::changeTogether(const std::function<Status()>& body)
{
    Status result;
    bool outermost = false;
    {
        Transaction tx(m_db);
        if (!tx.started())
            return fail(tx.error());
        outermost = tx.outermost();
        result = body();
        if (result)
            result = tx.commit();
    } // rolled back here unless committed
    if (!result && outermost)
        faults::check(words::Store::tr("reading the sensors again after a change was undone"), reload());
    return result;
}

Status SensorStore::reload()
{
    // Queued changes go first. A flush that fails keeps its queue (nothing is lost: the queued values
    // are kept in memory below and written by a later flush), so its failure is no fault here.
    const bool flushed = flush().ok();
    Q_UNUSED(flushed)
    auto q = m_db.run(QStringLiteral(
        "SELECT id, name, kind, type, location_id, value, previous_value, changed_at, last_active_value,"
        " last_active_at, active_word, inactive_word, momentary, x, y, text FROM sensors"));
    if (!q)
        return fail(q.error());
    QHash<int, SensorState> loaded;
    while (q->next()) {
        SensorState s;
        s.id = q->value(0).toInt();
        s.name = q->value(1).toString();
        s.kind = sensorKindFromName(q->value(2).toString()).value_or(SensorKind::Physical);
        s.type = q->value(3).toString();
        s.locationId = q->value(4).toInt();
        s.value = q->value(5).toDouble();
        s.previousValue = q->value(6).toDouble();
        s.changedAt = q->value(7).toLongLong();
        if (!q->value(8).isNull())
            s.lastActiveValue = q->value(8).toDouble();
        if (!q->value(9).isNull())
            s.lastActiveAt = q->value(9).toLongLong();
        s.activeWord = q->value(10).toString();
        s.inactiveWord = q->value(11).toString();
        s.momentary = q->value(12).toInt() != 0;
        if (!q->value(13).isNull())
            s.x = q->value(13).toDouble();
        if (!q->value(14).isNull())
            s.y = q->value(14).toDouble();
        s.text = q->value(15).toString();
        loaded.insert(s.id, s);
    }
    for (const Write& w : std::as_const(m_pending)) // not yet written: memory stays ahead of the file
        if (loaded.contains(w.state.id))
            loaded.insert(w.state.id, w.state);
    m_sensors = std::move(loaded);
    ++m_revision;
    emit sensorsRedefined();
    return {};
}

Status SensorStore::define(const SensorDef& def)
{
    return defineMany({def});
}

Status SensorStore::defineMany(const QList<SensorDef>& defs)
{
    const Millis now = m_clock.now();
    QHash<int, SensorState> staged = m_sensors;
    Transaction tx(m_db);
    if (!tx.started())
        return fail(tx.error());
    for (const SensorDef& d : defs) {
        if (d.id <= 0)
            return fail(QStringLiteral("sensor \"%1\" needs a positive id").arg(d.name));
        if (d.name.trimmed().isEmpty())
            return fail(QStringLiteral("sensor %1 needs a name").arg(d.id));
        const bool exists = staged.contains(d.id);
        SensorState s = exists ? staged.value(d.id) : SensorState{};
        s.id = d.id;
        s.name = d.name.trimmed();
        s.kind = d.kind;
        s.type = d.type;
        s.locationId = d.locationId;
        s.activeWord = d.activeWord.isNull() ? QStringLiteral("") : d.activeWord;
        s.inactiveWord = d.inactiveWord.isNull() ? QStringLiteral("") : d.inactiveWord;
        s.momentary = d.momentary;
        s.x = d.x;
        s.y = d.y;
        if (!exists) {
            s.value = d.initialValue;
            s.previousValue = d.initialValue;
            s.changedAt = now;
        }
        auto q = m_db.run(
            QStringLiteral(
                "INSERT INTO sensors (id, name, kind, type, location_id, value, previous_value, changed_at,"
                " active_word, inactive_word, momentary, x, y) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?)"
                " ON CONFLICT(id) DO UPDATE SET name = excluded.name, kind = excluded.kind,"
                " type = excluded.type, location_id = excluded.location_id,"
                " active_word = excluded.active_word, inactive_word = excluded.inactive_word,"
                " momentary = excluded.momentary, x = excluded.x, y = excluded.y"),
            {s.id, s.name, sensorKindName(s.kind), s.type,
             s.locationId > 0 ? QVariant(s.locationId) : QVariant(), s.value, s.previousValue, s.changedAt,
             s.activeWord, s.inactiveWord, s.momentary ? 1 : 0, optionalValue(s.x), optionalValue(s.y)});
        if (!q)
            return fail(
                QStringLiteral("sensor %1 (\"%2\") could not be saved: %3").arg(d.id).arg(d.name, q.error()));
        if (!exists) {
            auto l =
                m_db.run(QStringLiteral("INSERT INTO sensor_log (sensor_id, at, value) VALUES (?, ?, ?)"),
                         {s.id, now, s.value});
            if (!l)
                return fail(l.error());
        }
        staged.insert(s.id, s);
    }
    if (Status c = tx.commit(); !c)
        return c;
    m_sensors = std::move(staged);
    ++m_revision;
    emit sensorsRedefined();
    return {};
}

Status SensorStore::remove(int id)
{
    if (!m_sensors.contains(id))
        return fail(QStringLiteral("there is no sensor %1").arg(id));
    Transaction tx(m_db);
    if (auto q = m_db.run(QStringLiteral("DELETE FROM sensors WHERE id = ?"), {id}); !q)
        return fail(q.error());
    if (auto q = m_db.run(QStringLiteral("DELETE FROM sensor_log WHERE sensor_id = ?"), {id}); !q)
        return fail(q.error());
    if (Status c = tx.commit(); !c)
        return c;
    m_sensors.remove(id);
    ++m_revision;
    emit sensorsRedefined();
    return {};
}

namespace {
const QString kSensorColumns = QStringLiteral(
    "id, name, kind, type, location_id, value, previous_value, changed_at, last_active_value, last_active_at,"
    " active_word, inactive_word, momentary, x, y, text");
}

Status SensorStore::retire(int id, const QString& house)
{
    if (!m_sensors.contains(id))
        return fail(QStringLiteral("there is no sensor %1").arg(id));
    if (Status f = flush(); !f)
        return f;
    Transaction tx(m_db);
    if (!tx.started())
        return fail(tx.error());
    if (auto q = m_db.run(
            QStringLiteral("INSERT OR REPLACE INTO retired_sensors (%1, retired_at, house) SELECT %1, ?, ?"
                           " FROM sensors WHERE id = ?")
                .arg(kSensorColumns),
            {m_clock.now(), house, id});
        !q)
        return fail(q.error());
    if (auto q = m_db.run(QStringLiteral("DELETE FROM sensors WHERE id = ?"), {id}); !q)
        return fail(q.error());
    if (Status c = tx.commit(); !c)
        return c;
    m_sensors.remove(id);
    ++m_revision;
    emit sensorsRedefined();
    return {};
}

Result<int> SensorStore::unretire(const QList<int>& ids)
{
    Transaction tx(m_db);
    if (!tx.started())
        return fail(tx.error());
    int back = 0;
    for (int id : ids) {
        if (m_sensors.contains(id))
            continue;
        auto q =
            m_db.run(QStringLiteral("INSERT INTO sensors (%1) SELECT %1 FROM retired_sensors WHERE id = ?")
                         .arg(kSensorColumns),
                     {id});
        if (!q)
            return fail(q.error());
        if (q->numRowsAffected() <= 0)
            continue;
        if (auto d = m_db.run(QStringLiteral("DELETE FROM retired_sensors WHERE id = ?"), {id}); !d)
            return fail(d.error());
        ++back;
    }
    if (Status c = tx.commit(); !c)
        return fail(c.error());
    if (back > 0)
        if (Status r = reload(); !r)
            return fail(r.error());
    return back;
}

QList<int> SensorStore::retiredIds() const
{
    QList<int> ids;
    auto q = m_db.run(QStringLiteral("SELECT id FROM retired_sensors ORDER BY id"));
    while (q && q->next())
        ids.append(q->value(0).toInt());
    return ids;
}

SensorState SensorStore::applyChange(const SensorState& s, double value, Millis at)
{
    SensorState n = s;
    n.previousValue = s.value;
    n.value = value;
    n.changedAt = at;
    // "Last active" is the last moment the sensor was known active: when it becomes active, and
    // again when it stops being active, so "rang within the last 30 s" holds after a short ring.
    if (s.isActive()) {
        n.lastActiveValue = s.value;
        n.lastActiveAt = at;
    }
    if (n.isActive()) {
        n.lastActiveValue = value;
        n.lastActiveAt = at;
    }
    return n;
}

bool SensorStore::makeWrite(const SensorState& s, double value, const std::optional<QString>& text, Millis at,
                            Write& out)
{
    const bool valueChanges = s.value != value;
    const bool textChanges = text && *text != s.text;
    if (!valueChanges && !textChanges)
        return false;
    out.state = valueChanges ? applyChange(s, value, at) : s;
    if (text)
        out.state.text = *text;
    out.logged = valueChanges;
    out.at = at;
    return true;
}

Status SensorStore::writeRow(const Write& w)
{
    const SensorState& n = w.state;
    m_update.bindValue(0, n.value);
    m_update.bindValue(1, n.previousValue);
    m_update.bindValue(2, n.changedAt);
    m_update.bindValue(3, optionalValue(n.lastActiveValue));
    m_update.bindValue(4, optionalTime(n.lastActiveAt));
    m_update.bindValue(5, n.text.isNull() ? QVariant(QMetaType(QMetaType::QString)) : QVariant(n.text));
    m_update.bindValue(6, n.id);
    if (!m_update.exec())
        return fail(QStringLiteral("the change of \"%1\" could not be saved: %2")
                        .arg(n.name, describeSqlError(m_update.lastError())));
    if (w.logged) {
        m_log.bindValue(0, n.id);
        m_log.bindValue(1, w.at);
        m_log.bindValue(2, n.value);
        if (!m_log.exec())
            return fail(QStringLiteral("the change of \"%1\" could not be logged: %2")
                            .arg(n.name, describeSqlError(m_log.lastError())));
    }
    return {};
}

Status SensorStore::persist(const QList<Write>& writes, bool& queued)
{
    queued = false;
    bool busy = false;
    Status result;
    {
        Transaction tx(m_db);
        if (!tx.started()) {
            busy = tx.busy();
            result = fail(tx.error());
        } else {
            for (const Write& w : m_pending)
                if (result = writeRow(w); !result)
                    break;
            for (const Write& w : writes)
                if (result)
                    result = writeRow(w);
            if (result) {
                result = tx.commit();
                busy = !result && tx.busy();
            } else {
                busy = m_update.lastError().isValid() ? Database::isBusy(m_update.lastError())
                                                      : Database::isBusy(m_log.lastError());
            }
        }
    }
    if (result) {
        m_pending.clear();
        return {};
    }
    // Another process holds the database, and the caller is not inside a transaction of its own
    // (which would be rolled back as a whole): keep the change and write it later.
    if (busy && !m_db.inTransaction() && !writes.isEmpty()) {
        m_pending.append(writes);
        queued = true;
        return {};
    }
    return result; // flush(): the queue stays as it was
}

Status SensorStore::flush()
{
    if (m_pending.isEmpty())
        return {};
    bool queued = false;
    return persist({}, queued);
}

Result<bool> SensorStore::set(int id, double value)
{
    auto it = m_sensors.find(id);
    if (it == m_sensors.end())
        return fail(QStringLiteral("there is no sensor %1").arg(id));
    if (it->value == value)
        return false;
    return set(id, value, it->text);
}

Result<bool> SensorStore::set(int id, double value, const QString& text)
{
    auto it = m_sensors.find(id);
    if (it == m_sensors.end())
        return fail(QStringLiteral("there is no sensor %1").arg(id));
    const Millis at = m_clock.now();
    Write w;
    if (!makeWrite(*it, value, text, at, w))
        return false;
    bool queued = false;
    if (Status s = persist({w}, queued); !s)
        return fail(s.error());
    const double previous = it->value;
    const bool changed = w.logged;
    *it = w.state;
    ++m_revision;
    if (changed)
        emit sensorChanged(id, value, previous, at);
    return changed;
}

Status SensorStore::setMany(const QList<SensorUpdate>& updates)
{
    if (updates.isEmpty())
        return {};
    const Millis now = m_clock.now();
    QHash<int, SensorState> staged;
    QList<Write> writes;
    struct Change
    {
        int id;
        double previous, value;
        Millis at;
    };
    QList<Change> changes;
    for (const SensorUpdate& u : updates) {
        auto it = staged.find(u.id);
        if (it == staged.end()) {
            auto found = m_sensors.constFind(u.id);
            if (found == m_sensors.constEnd())
                return fail(QStringLiteral("there is no sensor %1").arg(u.id));
            it = staged.insert(u.id, *found);
        }
        const Millis at = u.at ? std::min(now, std::max(*u.at, it->changedAt)) : now;
        Write w;
        if (!makeWrite(*it, u.value, u.text, at, w))
            continue;
        if (w.logged)
            changes.append({u.id, it->value, w.state.value, at});
        *it = w.state;
        writes.append(w);
    }
    if (writes.isEmpty())
        return {};
    bool queued = false;
    if (Status s = persist(writes, queued); !s)
        return s;
    for (auto it = staged.cbegin(); it != staged.cend(); ++it)
        m_sensors.insert(it.key(), it.value());
    ++m_revision;
    // Each change is told with its own value and time: a sensor that changed twice is told twice.
    for (const Change& c : changes)
        emit sensorChanged(c.id, c.value, c.previous, c.at);
    return {};
}

const SensorState* SensorStore::find(int id) const
{
    auto it = m_sensors.constFind(id);
    return it == m_sensors.constEnd() ? nullptr : &*it;
}

QList<SensorState> SensorStore::all() const
{
    QList<SensorState> list = m_sensors.values();
    std::sort(list.begin(), list.end(),
              [](const SensorState& a, const SensorState& b) { return a.id < b.id; });
    return list;
}

QList<int> SensorStore::ids() const
{
    QList<int> list = m_sensors.keys();
    std::sort(list.begin(), list.end());
    return list;
}

int SensorStore::idByName(const QString& name) const
{
    const QString wanted = name.trimmed();
    int best = 0;
    for (const SensorState& s : m_sensors)
        if (s.name.compare(wanted, Qt::CaseInsensitive) == 0 && (best == 0 || s.id < best))
            best = s.id;
    return best;
}

int SensorStore::freeId(int from, int to) const
{
    for (int id = from; id <= to; ++id)
        if (!m_sensors.contains(id))
            return id;
    return 0;
}

std::optional<double> SensorStore::value(int id) const
{
    if (const SensorState* s = find(id))
        return s->value;
    return std::nullopt;
}

std::optional<Millis> SensorStore::timeInValue(int id) const
{
    if (const SensorState* s = find(id))
        return std::max<Millis>(0, m_clock.now() - s->changedAt);
    return std::nullopt;
}

bool SensorStore::hadValueWithin(int id, double v, Millis window) const
{
    const SensorState* s = find(id);
    if (!s)
        return false;
    const Millis now = m_clock.now();
    if (s->value == v && s->changedAt <= now) // a change stamped after now has not happened yet
        return true;
    const Millis from = now - std::max<Millis>(0, window);
    // Held v when the window opened ...
    if (std::optional<double> atStart = valueAt(id, from); atStart && *atStart == v)
        return true;
    // ... or took v at some moment inside it.
    m_seenIn.bindValue(0, id);
    m_seenIn.bindValue(1, from);
    m_seenIn.bindValue(2, now);
    m_seenIn.bindValue(3, v);
    const bool seen = m_seenIn.exec() && m_seenIn.next();
    m_seenIn.finish();
    return seen;
}

std::optional<double> SensorStore::valueAt(int id, Millis t) const
{
    m_valueAt.bindValue(0, id);
    m_valueAt.bindValue(1, t);
    std::optional<double> result;
    if (m_valueAt.exec() && m_valueAt.next())
        result = m_valueAt.value(0).toDouble();
    m_valueAt.finish();
    return result;
}

Result<qint64> SensorStore::thinLog(Millis before)
{
    Transaction tx(m_db);
    if (!tx.started())
        return fail(tx.error());
    auto q = m_db.run(
        QStringLiteral("DELETE FROM sensor_log WHERE at < ? AND id NOT IN ("
                       " SELECT (SELECT l.id FROM sensor_log l WHERE l.sensor_id = s.id AND l.at <= ?"
                       "         ORDER BY l.at DESC, l.id DESC LIMIT 1)"
                       " FROM (SELECT id FROM sensors UNION SELECT id FROM retired_sensors) s)"),
        {before, before});
    if (!q)
        return fail(QStringLiteral("old history could not be removed: %1").arg(q.error()));
    const qint64 removed = q->numRowsAffected();
    if (Status c = tx.commit(); !c)
        return fail(c.error());
    return removed;
}

qint64 SensorStore::logSize() const
{
    auto q = m_db.run(QStringLiteral("SELECT COUNT(*) FROM sensor_log"));
    return q && q->next() ? q->value(0).toLongLong() : 0;
}

} // namespace ts
