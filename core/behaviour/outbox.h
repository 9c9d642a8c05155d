#pragma once
// Outbox: messages to carers (paper III-B8, "tell a carer"). Every message is kept in the outbox
// table whatever happens to it; a DeliveryChannel (SMS, e-mail ... none built in) may take it.
// The same message to the same contact is sent at most once in ten minutes (setRepeatInterval, or
// the setting "outbox_repeat_seconds"): a repeat within that time is held back, not stored, and
// send() says so, so a behaviour that runs again and again cannot flood a carer's phone.

#include "core/util/result.h"
#include "core/util/timeutil.h"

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

struct Sent
{
    int id = 0;            ///< the outbox row: the new one, or the earlier one a repeat was held back for
    bool heldBack = false; ///< the same message went to the contact less than the repeat interval ago
    Millis previousAt = 0; ///< held back: when the earlier one was sent
};

class Outbox
{
public:
    static constexpr Millis kDefaultRepeatInterval = 10 * kMinute;

    /// Reads the repeat interval from the settings ("outbox_repeat_seconds") when there is one.
    explicit Outbox(Database& db);

    /// Without a channel messages stay queued in the outbox (the default).
    void setChannel(DeliveryChannel* channel) { m_channel = channel; }
    /// The same message to the same contact is held back for this long after it was sent (0: never).
    void setRepeatInterval(Millis interval) { m_repeat = interval; }
    Millis repeatInterval() const { return m_repeat; }
    Result<Sent> send(Millis at, const QString& contact, const QString& message,
                      const QString& behaviourName);
    Result<QList<OutboxMessage>> messages() const;

private:
    Database& m_db;
    DeliveryChannel* m_channel = nullptr;
    Millis m_repeat = kDefaultRepeatInterval;
};

} // namespace ts
