#include "core/behaviour/history.h"

#include "core/store/database.h"
#include "core/util/faults.h"
#include "core/util/words.h"

#include <QVariant>
#include <algorithm>

namespace ts {

namespace {
// Qt binds a null QString as NULL; these columns are NOT NULL with '' for none.
QString notNull(const QString& s)
{
    return s.isNull() ? QStringLiteral("") : s;
}
} // namespace

QString historyEventName(HistoryEntry::Event e)
{
    switch (e) {
    case HistoryEntry::Event::Started:
        return QStringLiteral("started");
    case HistoryEntry::Event::Stopped:
        return QStringLiteral("stopped");
    case HistoryEntry::Event::Preempted:
        return QStringLiteral("preempted");
    case HistoryEntry::Event::Completed:
        return QStringLiteral("completed");
    case HistoryEntry::Event::Action:
        return QStringLiteral("action");
    case HistoryEntry::Event::Failed:
        return QStringLiteral("failed");
    }
    return QStringLiteral("action");
}

ActionHistory::ActionHistory(Database& db, QObject* parent) : QObject(parent), m_db(db) {}

bool ActionHistory::wantsPicture(HistoryEntry::Event e)
{
    return e == HistoryEntry::Event::Started || e == HistoryEntry::Event::Action ||
           e == HistoryEntry::Event::Failed;
}

Status ActionHistory::record(const HistoryEntry& entry)
{
    HistoryEntry e = entry;
    auto q = m_db.run(
        QStringLiteral("INSERT INTO action_history (at, behaviour_id, behaviour_name, user_behaviour_id,"
                       " event, detail, reason) VALUES (?,?,?,?,?,?,?)"),
        {e.at, e.behaviourId ? QVariant(e.behaviourId) : QVariant(), notNull(e.behaviourName),
         e.userBehaviourId ? QVariant(e.userBehaviourId) : QVariant(), historyEventName(e.event),
         notNull(e.detail), notNull(e.reason)});
    if (q) {
        e.id = q->lastInsertId().toLongLong();
        keepPicture(e);
    }
    emit recorded(e);
    if (!q) {
        qWarning("history: %s", qPrintable(q.error()));
        return fail(q.error());
    }
    return {};
}

void ActionHistory::keepPicture(HistoryEntry& e)
{
    if (!m_provider || !wantsPicture(e.event) || e.id <= 0)
        return;
    if (e.at != m_lastPictureAt || m_lastPicture.isEmpty()) {
        m_lastPicture = m_provider();
        m_lastPictureAt = e.at;
    }
    if (m_lastPicture.isEmpty())
        return;
    auto q =
        m_db.run(QStringLiteral("INSERT OR REPLACE INTO history_pictures (history_id, png) VALUES (?, ?)"),
                 {e.id, m_lastPicture});
    if (!q) {
        // A picture is a help, not a record: the entry stands without it.
        qWarning("history picture: %s", qPrintable(q.error()));
        return;
    }
    e.hasPicture = true;
    if (++m_sinceCap >= 50)
        faults::check(words::Store::tr("removing the oldest pictures of the history"), capPictures());
}

void ActionHistory::setMaxPictures(int n)
{
    m_maxPictures = std::max(1, n);
    faults::check(words::Store::tr("removing the oldest pictures of the history"), capPictures());
}

Status ActionHistory::capPictures()
{
    m_sinceCap = 0;
    auto q = m_db.run(
        QStringLiteral("DELETE FROM history_pictures WHERE history_id NOT IN"
                       " (SELECT history_id FROM history_pictures ORDER BY history_id DESC LIMIT ?)"),
        {m_maxPictures});
    return q ? Status{} : fail(q.error());
}

qint64 ActionHistory::pictureCount() const
{
    auto q = m_db.run(QStringLiteral("SELECT COUNT(*) FROM history_pictures"));
    return q && q->next() ? q->value(0).toLongLong() : 0;
}

Result<QByteArray> ActionHistory::picture(qint64 historyId) const
{
    auto q = m_db.run(QStringLiteral("SELECT png FROM history_pictures WHERE history_id = ?"), {historyId});
    if (!q)
        return fail(q.error());
    return q->next() ? q->value(0).toByteArray() : QByteArray();
}

Result<qint64> ActionHistory::thinPictures(Millis before)
{
    auto q = m_db.run(QStringLiteral("DELETE FROM history_pictures WHERE history_id IN"
                                     " (SELECT id FROM action_history WHERE at < ?)"),
                      {before});
    if (!q)
        return fail(QStringLiteral("old pictures could not be removed: %1").arg(q.error()));
    return qint64(q->numRowsAffected());
}

Result<QList<HistoryEntry>> ActionHistory::between(Millis from, Millis to) const
{
    auto q =
        m_db.run(QStringLiteral(
                     "SELECT h.at, h.behaviour_id, h.behaviour_name, h.user_behaviour_id, h.event, h.detail,"
                     " h.reason, h.id, p.history_id IS NOT NULL FROM action_history h"
                     " LEFT JOIN history_pictures p ON p.history_id = h.id"
                     " WHERE h.at >= ? AND h.at < ? ORDER BY h.at, h.id"),
                 {from, to});
    if (!q)
        return fail(q.error());
    QList<HistoryEntry> out;
    while (q->next()) {
        HistoryEntry e;
        e.at = q->value(0).toLongLong();
        e.behaviourId = q->value(1).toInt();
        e.behaviourName = q->value(2).toString();
        e.userBehaviourId = q->value(3).toInt();
        const QString ev = q->value(4).toString();
        for (auto k :
             {HistoryEntry::Event::Started, HistoryEntry::Event::Stopped, HistoryEntry::Event::Preempted,
              HistoryEntry::Event::Completed, HistoryEntry::Event::Action, HistoryEntry::Event::Failed})
            if (historyEventName(k) == ev)
                e.event = k;
        e.detail = q->value(5).toString();
        e.reason = q->value(6).toString();
        e.id = q->value(7).toLongLong();
        e.hasPicture = q->value(8).toBool();
        out.append(e);
    }
    return out;
}

} // namespace ts
