#include "core/learning/recorder.h"

#include "core/util/faults.h"
#include "core/util/words.h"

#include <QJsonDocument>
#include <QJsonObject>

namespace ts::learn {

Recorder::Recorder(ActivityStore& activities) : m_activities(activities) {}

bool Recorder::isInput(const SensorState& s)
{
    if (s.kind == SensorKind::Physical)
        return true;
    return s.kind == SensorKind::Location && s.id != sensorid::kRobotPlace && s.id != sensorid::kRobotRoom;
}

QByteArray Recorder::encodeVector(const SensorStore& store)
{
    QJsonObject o;
    for (const SensorState& s : store.all())
        if (isInput(s))
            o.insert(QString::number(s.id), s.value);
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

QHash<int, double> Recorder::decodeVector(const QByteArray& blob)
{
    QHash<int, double> out;
    const QJsonObject o = QJsonDocument::fromJson(blob).object();
    for (auto it = o.begin(); it != o.end(); ++it)
        out.insert(it.key().toInt(), it.value().toDouble());
    return out;
}

Result<int> Recorder::begin(const QString& name, bool negative)
{
    Database& db = m_activities.database();
    auto q = db.run(QStringLiteral("INSERT INTO recordings (name, negative, started_at) VALUES (?, ?, ?)"),
                    {name, negative ? 1 : 0, m_activities.sensors().clock().now()});
    if (!q)
        return fail(q.error());
    m_recording = q->lastInsertId().toInt();
    m_samples = 0;
    m_lastSample = -1;
    return m_recording;
}

Result<int> Recorder::start(const QString& label)
{
    if (isRecording())
        return fail(words::Learning::tr("A recording is already running; finish it first."));
    const QString name = label.trimmed();
    std::optional<Activity> a = m_activities.findByName(name);
    QList<int> created;
    if (!a) {
        auto made = m_activities.create(name);
        if (!made)
            return fail(made.error());
        a = *made;
        created << a->id;
    }
    auto id = begin(a->name, false);
    if (!id) {
        for (int c : created) // the labels made for this recording go with it
            faults::check(words::Store::tr("removing an activity made for a recording that did not start"),
                          m_activities.remove(c));
        return id;
    }
    m_labels = {a->id};
    m_created = created;
    return id;
}

Result<int> Recorder::startNegative()
{
    if (isRecording())
        return fail(words::Learning::tr("A recording is already running; finish it first."));
    auto id = begin(words::Learning::tr("What I am not doing"), true);
    if (id) {
        m_labels.clear();
        m_created.clear();
    }
    return id;
}

Status Recorder::nest(const QString& label)
{
    if (!isRecording())
        return fail(words::Learning::tr("Start showing me the main activity first."));
    if (m_labels.isEmpty())
        return fail(words::Learning::tr("A recording of what you are not doing cannot have a sub-activity."));
    const int parent = m_labels.back();
    const QString name = label.trimmed();
    if (auto existing = m_activities.findByName(name)) {
        if (existing->parentId != parent)
            return fail(
                words::Learning::tr("There is already an activity called \"%1\" that is not part of \"%2\". "
                                    "Please choose another name.")
                    .arg(existing->name, m_activities.find(parent)->name));
        m_labels << existing->id;
        return {};
    }
    auto made = m_activities.create(name, parent);
    if (!made)
        return fail(made.error());
    m_labels << made->id;
    m_created << made->id;
    return {};
}

void Recorder::undoEmpty()
{
    Database& db = m_activities.database();
    faults::check(words::Store::tr("removing an empty recording"),
                  db.run(QStringLiteral("DELETE FROM recordings WHERE id = ?"), {m_recording}));
    for (qsizetype i = m_created.size() - 1; i >= 0; --i) {
        auto used = db.run(QStringLiteral("SELECT COUNT(*) FROM sample_labels WHERE activity_id = ?"),
                           {m_created[i]});
        if (used && used->next() && used->value(0).toInt() == 0)
            faults::check(words::Store::tr("removing an activity made for an empty recording"),
                          m_activities.remove(m_created[i]));
    }
}

Status Recorder::finishLevel()
{
    if (!isRecording())
        return fail(words::Learning::tr("Nothing is being recorded."));
    if (m_labels.size() > 1) {
        m_labels.pop_back();
        return {};
    }
    const Millis now = m_activities.sensors().clock().now();
    Status result;
    if (m_samples == 0) {
        undoEmpty();
        result = fail(
            words::Learning::tr("Nothing was recorded: the recording ended before any moment was stored. "
                                "Please start again and carry on for a little while."));
    } else if (auto q = m_activities.database().run(
                   QStringLiteral("UPDATE recordings SET ended_at = ? WHERE id = ?"), {now, m_recording});
               !q) {
        result = fail(q.error());
    }
    m_recording = 0;
    m_labels.clear();
    m_created.clear();
    return result;
}

Status Recorder::finishAll()
{
    while (m_labels.size() > 1)
        m_labels.pop_back();
    return finishLevel();
}

Status Recorder::sample(Millis at)
{
    Database& db = m_activities.database();
    Transaction tx(db);
    auto q = db.run(QStringLiteral("INSERT INTO samples (recording_id, at, vector) VALUES (?, ?, ?)"),
                    {m_recording, at, encodeVector(m_activities.sensors())});
    if (!q)
        return fail(q.error());
    const int sampleId = q->lastInsertId().toInt();
    for (int label : m_labels)
        if (auto l =
                db.run(QStringLiteral("INSERT INTO sample_labels (sample_id, activity_id) VALUES (?, ?)"),
                       {sampleId, label});
            !l)
            return fail(l.error());
    if (Status s = tx.commit(); !s)
        return s;
    ++m_samples;
    m_lastSample = at;
    return {};
}

void Recorder::onTick(Millis now)
{
    if (isRecording() && (m_lastSample < 0 || now - m_lastSample >= kSecond))
        faults::check(words::Store::tr("recording what the person shows"), sample(now));
}

void Recorder::onSensorChanged(int sensorId)
{
    if (!isRecording())
        return;
    const SensorState* s = m_activities.sensors().find(sensorId);
    if (s && isInput(*s))
        faults::check(words::Store::tr("recording what the person shows"),
                      sample(m_activities.sensors().clock().now()));
}

QList<Recording> Recorder::recordings() const
{
    QList<Recording> out;
    auto q = m_activities.database().run(QStringLiteral(
        "SELECT r.id, r.name, r.negative, r.started_at, COALESCE(r.ended_at, 0),"
        " (SELECT COUNT(*) FROM samples s WHERE s.recording_id = r.id) FROM recordings r ORDER BY r.id"));
    if (!q)
        return out;
    while (q->next())
        out.append({q->value(0).toInt(), q->value(1).toString(), q->value(2).toBool(),
                    q->value(3).toLongLong(), q->value(4).toLongLong(), q->value(5).toInt()});
    return out;
}

Status Recorder::rename(int recordingId, const QString& name)
{
    if (name.trimmed().isEmpty())
        return fail(words::Learning::tr("Please give the recording a name."));
    if (const QString why = ActivityStore::nameProblem(name); !why.isEmpty())
        return fail(why);
    auto q = m_activities.database().run(QStringLiteral("UPDATE recordings SET name = ? WHERE id = ?"),
                                         {name.trimmed(), recordingId});
    if (!q)
        return fail(q.error());
    if (q->numRowsAffected() == 0)
        return fail(words::Learning::tr("That recording no longer exists."));
    return {};
}

Status Recorder::remove(int recordingId)
{
    if (recordingId == m_recording)
        return fail(words::Learning::tr("This recording is still running; finish it first."));
    Database& db = m_activities.database();
    Transaction tx(db);
    // sample_labels has no rowid of its own; delete it explicitly as well as by cascade.
    if (auto q = db.run(QStringLiteral("DELETE FROM sample_labels WHERE sample_id IN (SELECT id FROM samples "
                                       "WHERE recording_id = ?)"),
                        {recordingId});
        !q)
        return fail(q.error());
    if (auto q = db.run(QStringLiteral("DELETE FROM samples WHERE recording_id = ?"), {recordingId}); !q)
        return fail(q.error());
    auto q = db.run(QStringLiteral("DELETE FROM recordings WHERE id = ?"), {recordingId});
    if (!q)
        return fail(q.error());
    if (q->numRowsAffected() == 0)
        return fail(words::Learning::tr("That recording no longer exists."));
    return tx.commit();
}

} // namespace ts::learn
