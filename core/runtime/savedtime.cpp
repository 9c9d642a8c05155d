#include "core/runtime/savedtime.h"

namespace ts::savedtime {

namespace {
const QString kKey = QStringLiteral("house_time");
}

std::optional<Millis> load(Database& db)
{
    auto q = db.run(QStringLiteral("SELECT value FROM settings WHERE key = ?"), {kKey});
    if (!q || !q->next())
        return std::nullopt;
    bool ok = false;
    const Millis t = q->value(0).toString().toLongLong(&ok);
    if (!ok)
        return std::nullopt;
    return t;
}

Status save(Database& db, Millis t)
{
    auto q = db.run(QStringLiteral("INSERT INTO settings (key, value) VALUES (?, ?)"
                                   " ON CONFLICT(key) DO UPDATE SET value = excluded.value"),
                    {kKey, QString::number(t)});
    if (!q)
        return fail(QStringLiteral("the house time could not be saved: %1").arg(q.error()));
    return {};
}

} // namespace ts::savedtime
