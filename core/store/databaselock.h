#pragma once
// DatabaseLock: one program at a time writes a house's database. A QLockFile beside the database
// (teachshow.db.lock) is held for as long as the writer runs; a second window or service that wants
// to write is told who holds it (process, computer, program, since when) and may open the database
// read-only instead. A lock left by a process that died is taken over; a live holder's lock never
// goes stale, however long it runs.

#include "core/util/result.h"

#include <QDateTime>
#include <QLockFile>
#include <QString>
#include <memory>

namespace ts {

class DatabaseLock
{
public:
    struct Holder
    {
        bool held = false; ///< another process holds the lock (what follows says which, where known)
        qint64 pid = 0;
        QString host;
        QString program;
        QDateTime since;
    };

    /// Takes the lock for `databasePath`, making the database's folder first when it is missing (a first
    /// start). When another process holds it, fails with a plain sentence naming the holder and fills
    /// `holder` (if given, with `held` set); any other failure leaves `holder` as it was.
    static Result<std::unique_ptr<DatabaseLock>> acquire(const QString& databasePath,
                                                         Holder* holder = nullptr);
    static QString lockPath(const QString& databasePath);
    /// "process 4242 (teachshow) on kitchen-pc, since 17 Dec 2026 08:00"
    static QString describe(const Holder& holder);

    ~DatabaseLock();
    DatabaseLock(const DatabaseLock&) = delete;
    DatabaseLock& operator=(const DatabaseLock&) = delete;

private:
    explicit DatabaseLock(const QString& path);
    QLockFile m_file;
};

} // namespace ts
