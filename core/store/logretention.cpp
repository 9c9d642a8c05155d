#include "core/store/logretention.h"

#include "core/util/faults.h"
#include "core/util/words.h"

namespace ts {

namespace {

const QString kKey = QStringLiteral("sensor_log_keep_days");

QString stored(Millis keep)
{
    return keep == 0 ? QStringLiteral("forever") : QString::number(keep / kDay);
}

} // namespace

QList<Millis> LogRetention::choices()
{
    return {7 * kDay, 30 * kDay, 90 * kDay, 365 * kDay, 0};
}

LogRetention::LogRetention(Database& db, SensorStore& store) : m_db(db), m_store(store)
{
    auto q = m_db.run(QStringLiteral("SELECT value FROM settings WHERE key = ?"), {kKey});
    if (!q || !q->next())
        return;
    const QString v = q->value(0).toString();
    for (Millis c : choices())
        if (stored(c) == v)
            m_period = c;
}

Status LogRetention::setPeriod(Millis keep)
{
    if (!choices().contains(keep))
        return fail(QStringLiteral("the detailed sensor log can be kept for 7 days, 30 days, 90 days, a year "
                                   "or for ever"));
    auto q = m_db.run(QStringLiteral("INSERT INTO settings (key, value) VALUES (?, ?)"
                                     " ON CONFLICT(key) DO UPDATE SET value = excluded.value"),
                      {kKey, stored(keep)});
    if (!q)
        return fail(QStringLiteral("the choice could not be saved: %1").arg(q.error()));
    m_period = keep;
    auto thinned = apply();
    if (!thinned)
        return fail(thinned.error());
    return {};
}

Result<qint64> LogRetention::apply()
{
    const Millis now = m_store.clock().now();
    m_nextDay = housetime::startOfDay(now) + kDay;
    if (m_period == 0 || m_db.isReadOnly()) // a read-only database is shown as it is
        return qint64(0);
    return m_store.thinLog(now - m_period);
}

void LogRetention::onTick(Millis now)
{
    if (now >= m_nextDay)
        faults::check(words::Store::tr("thinning the old sensor log"), apply());
}

} // namespace ts
