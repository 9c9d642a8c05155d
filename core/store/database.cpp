#include "store/database.h"

#include "store/schema.h"

#include <QAtomicInteger>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QStandardPaths>

namespace ts {

namespace {

QString nextConnectionName()
{
    static QAtomicInteger<quint64> counter;
    return QStringLiteral("teachshow-%1").arg(counter.fetchAndAddRelaxed(1));
}

} // namespace

QString describeSqlError(const QSqlError& error)
{
    const QString text = error.databaseText().isEmpty() ? error.text() : error.databaseText();
    const QString lower = text.toLower();
    if (lower.contains(QLatin1String("full")))
        return QStringLiteral("the disk is full, so nothing more could be saved");
    if (lower.contains(QLatin1String("readonly")) || lower.contains(QLatin1String("read-only")))
        return QStringLiteral("the database file is read-only, so nothing can be saved to it");
    if (lower.contains(QLatin1String("not a database")) || lower.contains(QLatin1String("malformed")))
        return QStringLiteral("the file is not a Teach Me - Show Me database, or it is damaged");
    if (lower.contains(QLatin1String("locked")) || lower.contains(QLatin1String("busy")))
        return QStringLiteral("the database is in use by another program");
    return text.isEmpty() ? QStringLiteral("the database reported an unknown error") : text;
}

Database::Database(QSqlDatabase db, QString path) : m_db(std::move(db)), m_path(std::move(path)) {}

Database::~Database()
{
    const QString name = m_db.connectionName();
    m_db.close();
    m_db = QSqlDatabase();
    QSqlDatabase::removeDatabase(name);
}

QString Database::defaultPath()
{
    QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    if (dir.isEmpty())
        dir = QDir::homePath() + QStringLiteral("/.local/share/teachshow");
    return dir + QStringLiteral("/teachshow.db");
}

int Database::latestSchemaVersion()
{
    return schema::latestVersion();
}

Result<std::unique_ptr<Database>> Database::open(const QString& path)
{
    return openImpl(path, schema::latestVersion());
}

Result<std::unique_ptr<Database>> Database::openAtVersion(const QString& path, int upTo)
{
    return openImpl(path, upTo);
}

Result<std::unique_ptr<Database>> Database::openReadOnly(const QString& path)
{
    if (!QFileInfo::exists(path))
        return fail(QStringLiteral("The database %1 does not exist.").arg(path));
    return openImpl(path, schema::latestVersion(), true);
}

Result<std::unique_ptr<Database>> Database::openImpl(const QString& path, int upTo, bool readOnly)
{
    if (!QSqlDatabase::isDriverAvailable(QStringLiteral("QSQLITE")))
        return fail(QStringLiteral("The SQLite driver for Qt is not installed (package libqt6sql6-sqlite)."));
    const bool inMemory = path == QLatin1String(":memory:");
    bool created = false;
    if (!inMemory) {
        QFileInfo info(path);
        if (info.exists() && info.isDir())
            return fail(QStringLiteral("%1 is a folder, not a database file.").arg(path));
        created = !info.exists();
        if (!readOnly && info.exists() && !info.isWritable())
            return fail(QStringLiteral("The database %1 is read-only, so nothing could be saved to it. Ask whoever "
                                       "looks after this computer to make it writable, or choose another file.")
                            .arg(path));
        if (created && !QDir().mkpath(info.absolutePath()))
            return fail(QStringLiteral("The folder %1 could not be created.").arg(info.absolutePath()));
    }
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), nextConnectionName());
    db.setDatabaseName(path);
    if (readOnly)
        db.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY"));
    std::unique_ptr<Database> self(new Database(db, path));
    if (!self->m_db.open())
        return fail(QStringLiteral("The database %1 could not be opened: %2.")
                        .arg(path, describeSqlError(self->m_db.lastError())));
    if (created && !readOnly) // the owner alone may read a file that records a person's day
        QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);

    // Read the version before writing anything, so a newer file is left exactly as it was.
    QSqlQuery q(self->m_db);
    if (!q.exec(QStringLiteral("PRAGMA user_version")) || !q.next())
        return fail(QStringLiteral("The database %1 could not be read: %2.")
                        .arg(path, describeSqlError(q.lastError())));
    const int version = q.value(0).toInt();
    q.finish();
    if (version > schema::latestVersion())
        return fail(QStringLiteral("The database %1 was written by a newer version of Teach Me - Show Me "
                                   "(schema %2; this program knows up to %3). It has not been changed; "
                                   "please update the program to open it.")
                        .arg(path)
                        .arg(version)
                        .arg(schema::latestVersion()));
    if (readOnly) {
        if (version < schema::latestVersion())
            return fail(QStringLiteral("The database %1 was made by an older version and cannot be upgraded while "
                                       "it is read-only.")
                            .arg(path));
        return self;
    }
    if (!inMemory) {
        if (Status s = self->exec(QStringLiteral("PRAGMA journal_mode=WAL")); !s)
            return fail(QStringLiteral("The database %1 could not be prepared: %2").arg(path, s.error()));
        (void)self->exec(QStringLiteral("PRAGMA synchronous=NORMAL"));
    }
    (void)self->exec(QStringLiteral("PRAGMA foreign_keys=ON"));
    (void)self->exec(QStringLiteral("PRAGMA busy_timeout=2000"));
    if (Status s = self->migrate(upTo); !s)
        return fail(QStringLiteral("The database %1 could not be brought up to date: %2").arg(path, s.error()));
    return self;
}

Status Database::migrate(int upTo)
{
    const int current = schemaVersion();
    for (const schema::Migration& m : schema::migrations()) {
        if (m.version <= current || m.version > upTo)
            continue;
        Transaction tx(*this);
        if (!tx.started())
            return fail(tx.error());
        for (const QString& statement : m.statements)
            if (Status s = exec(statement); !s)
                return fail(QStringLiteral("migration %1 (%2) failed: %3")
                                .arg(m.version)
                                .arg(QLatin1String(m.summary), s.error()));
        if (Status s = exec(QStringLiteral("PRAGMA user_version = %1").arg(m.version)); !s)
            return s;
        if (Status s = tx.commit(); !s)
            return s;
    }
    return {};
}

int Database::schemaVersion() const
{
    QSqlQuery q(m_db);
    if (q.exec(QStringLiteral("PRAGMA user_version")) && q.next())
        return q.value(0).toInt();
    return -1;
}

Status Database::exec(const QString& statement)
{
    QSqlQuery q(m_db);
    if (!q.exec(statement))
        return fail(describeSqlError(q.lastError()));
    return {};
}

Result<QSqlQuery> Database::run(const QString& statement, const QVariantList& params)
{
    QSqlQuery q(m_db);
    if (!q.prepare(statement))
        return fail(describeSqlError(q.lastError()));
    for (const QVariant& p : params)
        q.addBindValue(p);
    if (!q.exec())
        return fail(describeSqlError(q.lastError()));
    return q;
}

Transaction::Transaction(Database& db) : m_db(db)
{
    if (m_db.m_transactionDepth == 0) {
        m_outermost = true;
        m_db.m_transactionFailed = false;
        if (!m_db.m_db.transaction()) {
            m_error = describeSqlError(m_db.m_db.lastError());
            return;
        }
    }
    ++m_db.m_transactionDepth;
    m_started = true;
}

Transaction::~Transaction()
{
    if (!m_started || m_done)
        return;
    --m_db.m_transactionDepth;
    if (m_outermost)
        m_db.m_db.rollback();
    else
        m_db.m_transactionFailed = true;
}

Status Transaction::commit()
{
    if (!m_started)
        return fail(m_error);
    if (m_done)
        return {};
    m_done = true;
    --m_db.m_transactionDepth;
    if (!m_outermost)
        return {};
    if (m_db.m_transactionFailed) {
        m_db.m_db.rollback();
        return fail(QStringLiteral("part of the change failed, so none of it was saved"));
    }
    if (!m_db.m_db.commit()) {
        QString why = describeSqlError(m_db.m_db.lastError());
        m_db.m_db.rollback();
        return fail(why);
    }
    return {};
}

} // namespace ts
