#pragma once
// Outbox: messages to carers (paper III-B8, "tell a carer"). Every message is kept in the outbox
// table whatever happens to it; a DeliveryChannel (SMS, e-mail ... none built in) may take it.

#include "util/result.h"
#include "util/timeutil.h"

#include <QList>
#include <QString>

namespace ts {

class Database;

struct OutboxMessage
{
    int id = 0;
    Millis at = 0;
    QString contact;
    QString message;
    QString behaviourName;
    QString status; ///< queued, delivered, failed
};

/// A way to deliver messages; returns a reason when it could not.
class DeliveryChannel
{
public:
    virtual ~DeliveryChannel() = default;
    virtual Status deliver(const OutboxMessage& message) = 0;
};

class Outbox
{
public:
    explicit Outbox(Database& db);

    /// Without a channel messages stay queued in the outbox (the default).
    void setChannel(DeliveryChannel* channel) { m_channel = channel; }
    Result<int> send(Millis at, const QString& contact, const QString& message, const QString& behaviourName);
    Result<QList<OutboxMessage>> messages() const;

private:
    Database& m_db;
    DeliveryChannel* m_channel = nullptr;
};

} // namespace ts
