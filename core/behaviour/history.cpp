#include "behaviour/history.h"

#include "store/database.h"

#include <QVariant>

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

Status ActionHistory::record(const HistoryEntry& e)
{
    auto q = m_db.run(
        QStringLiteral("INSERT INTO action_history (at, behaviour_id, behaviour_name, user_behaviour_id,"
                       " event, detail, reason) VALUES (?,?,?,?,?,?,?)"),
        {e.at, e.behaviourId ? QVariant(e.behaviourId) : QVariant(), notNull(e.behaviourName),
         e.userBehaviourId ? QVariant(e.userBehaviourId) : QVariant(), historyEventName(e.event),
         notNull(e.detail), notNull(e.reason)});
    emit recorded(e);
    if (!q) {
        qWarning("history: %s", qPrintable(q.error()));
        return fail(q.error());
    }
    return {};
}

Result<QList<HistoryEntry>> ActionHistory::between(Millis from, Millis to) const
{
    auto q = m_db.run(
        QStringLiteral("SELECT at, behaviour_id, behaviour_name, user_behaviour_id, event, detail, reason"
                       " FROM action_history WHERE at >= ? AND at < ? ORDER BY at, id"),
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
        out.append(e);
    }
    return out;
}

} // namespace ts
