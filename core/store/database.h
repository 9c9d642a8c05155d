#pragma once
// Database: one SQLite file (or ":memory:") holding the whole house ontology (DESIGN.md section 3).
//
// open() creates or upgrades the schema through the ordered migrations of store/schema.cpp, all in
// one exclusive transaction (a second process opening the same new file waits for the first). Before
// anything is written the file is identified and checked, and refused with a plain message, left
// exactly as it was, when it was written by a newer build, belongs to another program (its
// application_id is not kApplicationId, or it is an unstamped file with tables that are not ours) or
// is damaged (PRAGMA quick_check). Our older unstamped files are stamped on open. Files are opened in
// WAL mode with foreign keys on, created readable by their owner only in a folder only the owner may
// enter. Writers begin IMMEDIATE and wait up to busyTimeout() for another writer. Each Database owns
// its own Qt connection and closes it on destruction.

#include "core/util/result.h"

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QString>
#include <memory>

namespace ts {

class Database
{
public:
    ~Database();
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;

    /// Opens (creating if needed) and brings the schema to the latest version.
    static Result<std::unique_ptr<Database>> open(const QString& path);
    /// Opens for reading only (nothing is migrated or written; every write fails with a plain
    /// message). An older file that would need upgrading is refused.
    static Result<std::unique_ptr<Database>> openReadOnly(const QString& path);
    /// Test hook: like open() but stops migrating at schema version `upTo`.
    static Result<std::unique_ptr<Database>> openAtVersion(const QString& path, int upTo);
    /// The default database file in the user's data folder (created on first use):
    /// ~/.local/share/teachshow/teachshow.db, or the file of earlier versions
    /// (~/.local/share/teachshow/teachshow/teachshow.db) while only that one exists.
    static QString defaultPath();
    /// Where earlier versions kept the default database (decisions.md 63).
    static QString legacyDefaultPath();

    /// PRAGMA application_id of every file this program writes: "TMSM" in ASCII.
    static constexpr qint32 kApplicationId = 0x544D534D;
    /// How long a writer waits for another process's write to finish before giving up.
    static constexpr int kDefaultBusyTimeoutMs = 30000;

    QSqlDatabase& sql() { return m_db; }
    const QString& path() const { return m_path; }
    int schemaVersion() const;
    static int latestSchemaVersion();

    /// A prepared query on this connection.
    QSqlQuery query() const { return QSqlQuery(m_db); }
    /// Runs one statement without parameters; the error names the statement's failure in words.
    Status exec(const QString& statement);
    /// Prepares and runs a statement with positional parameters.
    Result<QSqlQuery> run(const QString& statement, const QVariantList& params = {});

    bool inTransaction() const { return m_transactionDepth > 0; }
    bool isReadOnly() const { return m_readOnly; }
    int busyTimeout() const { return m_busyTimeoutMs; }
    /// Changes how long writers wait for another process (tests shorten it).
    Status setBusyTimeout(int ms);
    /// Writes a consistent copy of the whole database to `target` (which must not exist).
    Status backupTo(const QString& target) const;

    /// True when `error` means another connection holds the lock (SQLITE_BUSY or SQLITE_LOCKED).
    static bool isBusy(const QSqlError& error);

private:
    friend class Transaction;
    Database(QSqlDatabase db, QString path);
    static Result<std::unique_ptr<Database>> openImpl(const QString& path, int upTo, bool readOnly = false);
    Status migrate(int upTo);
    Status identify(bool& fresh);

    QSqlDatabase m_db;
    QString m_path;
    bool m_readOnly = false;
    int m_busyTimeoutMs = kDefaultBusyTimeoutMs;
    int m_transactionDepth = 0;
    bool m_transactionFailed = false; // an inner transaction gave up: the outermost must not commit
};

/// One write transaction on a Database (BEGIN IMMEDIATE, so a busy database is noticed at the start
/// rather than half-way); rolled back unless commit() succeeds. Nested transactions join the
/// outermost one (only the outermost commits).
class Transaction
{
public:
    enum class Mode { Immediate, Exclusive };
    explicit Transaction(Database& db, Mode mode = Mode::Immediate);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;

    bool started() const { return m_started; }
    /// Whether this is the outermost transaction (the one that commits or rolls back).
    bool outermost() const { return m_outermost; }
    const QString& error() const { return m_error; }
    /// Did it fail (to start or to commit) because another process held the database?
    bool busy() const { return m_busy; }
    Status commit();

private:
    Database& m_db;
    bool m_started = false;
    bool m_outermost = false;
    bool m_done = false;
    bool m_busy = false;
    QString m_error;
};

/// A database error as one plain sentence: "disk is full", "file is read-only", ...
QString describeSqlError(const QSqlError& error);

/// Makes `dir` and every missing folder above it, each readable by its owner alone (a database records
/// a person's day); true when it exists afterwards.
bool makeOwnerOnlyFolder(const QString& dir);

} // namespace ts
