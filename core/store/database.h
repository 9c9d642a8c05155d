#pragma once
// Database: one SQLite file (or ":memory:") holding the whole house ontology (DESIGN.md section 3).
//
// open() creates or upgrades the schema through the ordered migrations of store/schema.cpp; a file
// written by a newer build is refused with a plain message before anything is written to it. Files
// are opened in WAL mode with foreign keys on, and created readable by their owner only. Each
// Database owns its own Qt connection and closes it on destruction.

#include "util/result.h"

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
    /// The default database file in the user's data folder (created on first use).
    static QString defaultPath();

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

private:
    friend class Transaction;
    Database(QSqlDatabase db, QString path);
    static Result<std::unique_ptr<Database>> openImpl(const QString& path, int upTo, bool readOnly = false);
    Status migrate(int upTo);

    QSqlDatabase m_db;
    QString m_path;
    int m_transactionDepth = 0;
    bool m_transactionFailed = false; // an inner transaction gave up: the outermost must not commit
};

/// One transaction on a Database; rolled back unless commit() succeeds. Nested transactions
/// join the outermost one (only the outermost commits).
class Transaction
{
public:
    explicit Transaction(Database& db);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;

    bool started() const { return m_started; }
    const QString& error() const { return m_error; }
    Status commit();

private:
    Database& m_db;
    bool m_started = false;
    bool m_outermost = false;
    bool m_done = false;
    QString m_error;
};

/// A database error as one plain sentence: "disk is full", "file is read-only", ...
QString describeSqlError(const QSqlError& error);

} // namespace ts
