#include "core/store/databaselock.h"

#include "core/store/database.h"

#include <QFileInfo>

namespace ts {

DatabaseLock::DatabaseLock(const QString& path) : m_file(path)
{
    m_file.setStaleLockTime(0); // only a dead holder's lock is stale, never a long-running one
}

DatabaseLock::~DatabaseLock()
{
    m_file.unlock();
}

QString DatabaseLock::lockPath(const QString& databasePath)
{
    return databasePath + QStringLiteral(".lock");
}

QString DatabaseLock::describe(const Holder& h)
{
    const QString program = h.program.isEmpty() ? QStringLiteral("a program") : h.program;
    const QString host = h.host.isEmpty() ? QStringLiteral("this computer") : h.host;
    const QString since =
        h.since.isValid() ? h.since.toString(QStringLiteral("d MMM yyyy HH:mm")) : QStringLiteral("?");
    return QStringLiteral("process %1 (%2) on %3, since %4")
        .arg(QString::number(h.pid), program, host, since);
}

Result<std::unique_ptr<DatabaseLock>> DatabaseLock::acquire(const QString& databasePath, Holder* holder)
{
    const QString path = lockPath(databasePath);
    // The lock file lives beside the database, so its folder is needed before the database is opened.
    const QString folder = QFileInfo(databasePath).absolutePath();
    if (!makeOwnerOnlyFolder(folder))
        return fail(QStringLiteral("The folder %1 could not be created.").arg(folder));
    std::unique_ptr<DatabaseLock> lock(new DatabaseLock(path));
    if (lock->m_file.tryLock(0))
        return lock;
    if (lock->m_file.error() == QLockFile::LockFailedError) {
        Holder h;
        h.held = true;
        // What the holder wrote may be unreadable for a moment (it is being written); then unknown.
        if (!lock->m_file.getLockInfo(&h.pid, &h.host, &h.program))
            h = Holder{true, 0, {}, {}, {}};
        h.since = QFileInfo(path).lastModified();
        if (holder)
            *holder = h;
        return fail(QStringLiteral("The database %1 is in use by %2.").arg(databasePath, describe(h)));
    }
    return fail(
        QStringLiteral("The database %1 could not be locked for this program (%2 could not be written).")
            .arg(databasePath, path));
}

} // namespace ts
