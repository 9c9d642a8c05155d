#include "core/behaviour/outbox.h"

#include "core/store/database.h"
#include "core/util/faults.h"
#include "core/util/words.h"

#include <QVariant>

namespace ts {

Outbox::Outbox(Database& db) : m_db(db)
{
    auto q = m_db.run(QStringLiteral("SELECT value FROM settings WHERE key = 'outbox_repeat_seconds'"));
    bool ok = false;
    const qint64 seconds = q && q->next() ? q->value(0).toString().toLongLong(&ok) : 0;
    if (ok && seconds >= 0 && seconds <= 366 * 24 * 3600)
        m_repeat = seconds * kSecond;
}

Result<Sent> Outbox::send(Millis at, const QString& contact, const QString& message,
                          const QString& behaviourName)
{
    if (m_repeat > 0) {
        // A contact's name is compared as the carer would read it: case does not make it another person.
        auto last = m_db.run(
            QStringLiteral("SELECT id, at FROM outbox WHERE contact = ? COLLATE NOCASE AND message = ?"
                           " AND at > ? AND at <= ? ORDER BY at DESC LIMIT 1"),
            {contact, message, at - m_repeat, at});
        if (last && last->next())
            return Sent{last->value(0).toInt(), true, last->value(1).toLongLong()};
    }
    auto q =
        m_db.run(QStringLiteral("INSERT INTO outbox (at, contact, message, behaviour_name) VALUES (?,?,?,?)"),
                 {at, contact, message, behaviourName.isNull() ? QStringLiteral("") : behaviourName});
    if (!q)
        return fail(words::Behaviours::tr("the message to %1 could not be kept: %2").arg(contact, q.error()));
    const int id = q->lastInsertId().toInt();
    if (m_channel) {
        OutboxMessage m{id, at, contact, message, behaviourName, QStringLiteral("queued")};
        const Status s = m_channel->deliver(m);
        faults::check(words::Store::tr("noting whether the message to %1 was delivered").arg(contact),
                      m_db.run(QStringLiteral("UPDATE outbox SET status = ?, delivered_at = ? WHERE id = ?"),
                               {s ? QStringLiteral("delivered") : QStringLiteral("failed"),
                                s ? QVariant(at) : QVariant(), id}));
    }
    return Sent{id, false, 0};
}

Result<QList<OutboxMessage>> Outbox::messages() const
{
    auto q = m_db.run(
        QStringLiteral("SELECT id, at, contact, message, behaviour_name, status FROM outbox ORDER BY id"));
    if (!q)
        return fail(q.error());
    QList<OutboxMessage> out;
    while (q->next())
        out.append({q->value(0).toInt(), q->value(1).toLongLong(), q->value(2).toString(),
                    q->value(3).toString(), q->value(4).toString(), q->value(5).toString()});
    return out;
}

} // namespace ts
