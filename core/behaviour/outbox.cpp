#include "behaviour/outbox.h"

#include "store/database.h"
#include "util/words.h"

#include <QVariant>

namespace ts {

Outbox::Outbox(Database& db) : m_db(db) {}

Result<int> Outbox::send(Millis at, const QString& contact, const QString& message,
                         const QString& behaviourName)
{
    auto q =
        m_db.run(QStringLiteral("INSERT INTO outbox (at, contact, message, behaviour_name) VALUES (?,?,?,?)"),
                 {at, contact, message, behaviourName.isNull() ? QStringLiteral("") : behaviourName});
    if (!q)
        return fail(words::Behaviours::tr("the message to %1 could not be kept: %2").arg(contact, q.error()));
    const int id = q->lastInsertId().toInt();
    if (m_channel) {
        OutboxMessage m{id, at, contact, message, behaviourName, QStringLiteral("queued")};
        const Status s = m_channel->deliver(m);
        (void)m_db.run(
            QStringLiteral("UPDATE outbox SET status = ?, delivered_at = ? WHERE id = ?"),
            {s ? QStringLiteral("delivered") : QStringLiteral("failed"), s ? QVariant(at) : QVariant(), id});
    }
    return id;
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
