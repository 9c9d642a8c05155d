// Database::identify: what kind of file an opened database is, decided by reading only, so that a
// file that is refused keeps its exact bytes. Ours carry PRAGMA application_id kApplicationId; files
// of earlier versions are unstamped but have our tables and a schema version; a new file is empty.
#include "core/store/database.h"
#include "core/store/schema.h"

#include <QSqlError>

namespace ts {

Status Database::identify(bool& fresh)
{
    const bool inMemory = m_path == QLatin1String(":memory:");
    auto unreadable = [&](const QSqlError& e) {
        const QString why = describeSqlError(e);
        if (why.contains(QLatin1String("damaged")))
            return fail(QStringLiteral(
                            "The file %1 is not a Teach Me - Show Me database, or it is damaged. It has not "
                            "been changed; restore a backup copy or choose another file.")
                            .arg(m_path));
        return fail(QStringLiteral("The database %1 could not be read: %2.").arg(m_path, why));
    };
    QSqlQuery q(m_db);
    if (!q.exec(QStringLiteral("SELECT (SELECT application_id FROM pragma_application_id),"
                               " (SELECT user_version FROM pragma_user_version),"
                               " (SELECT COUNT(*) FROM sqlite_master),"
                               " (SELECT COUNT(*) FROM sqlite_master WHERE type = 'table'"
                               "  AND name IN ('house_info', 'sensors', 'sensor_log'))")) ||
        !q.next())
        return unreadable(q.lastError());
    const qint64 appId = q.value(0).toLongLong();
    const int version = q.value(1).toInt();
    const qint64 objects = q.value(2).toLongLong();
    const qint64 ourTables = q.value(3).toLongLong();
    q.finish();

    fresh = objects == 0 && version == 0;
    if (appId != 0 && appId != kApplicationId)
        return fail(
            QStringLiteral("The file %1 belongs to another program: it is not a Teach Me - Show Me database. "
                           "It has not been changed; choose another file.")
                .arg(m_path));
    if (appId == 0 && !fresh && (version <= 0 || ourTables < 3))
        return fail(QStringLiteral("The file %1 holds another program's data: it is not a Teach Me - Show Me "
                                   "database. It has not been changed; choose another file.")
                        .arg(m_path));
    if (version > schema::latestVersion())
        return fail(QStringLiteral("The database %1 was written by a newer version of Teach Me - Show Me "
                                   "(schema %2; this program knows up to %3). It has not been changed; "
                                   "please update the program to open it.")
                        .arg(m_path, QString::number(version), QString::number(schema::latestVersion())));
    if (fresh || inMemory)
        return {};
    // Pages overwritten by another program or a failing disk: refuse before anything is built on them.
    QSqlQuery check(m_db);
    const bool ran = check.exec(QStringLiteral("PRAGMA quick_check(1)")) && check.next();
    if (!ran || check.value(0).toString() != QLatin1String("ok"))
        return fail(
            QStringLiteral("The database %1 is damaged: part of it has been overwritten. It has not been "
                           "changed; restore a backup copy, or choose another file.")
                .arg(m_path));
    return {};
}

} // namespace ts
