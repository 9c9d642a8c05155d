#include "core/store/database.h"

#include "core/store/schema.h"
#include "core/util/faults.h"
#include "core/util/words.h"

#include <QAtomicInteger>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QStandardPaths>
#include <QThread>

namespace ts {

namespace {

QString nextConnectionName()
{
    static QAtomicInteger<quint64> counter;
    return QStringLiteral("teachshow-%1").arg(counter.fetchAndAddRelaxed(1));
}

/// Creates the missing folders of `dir` one by one, each enterable by its owner only (a care
/// record's folder is nobody else's business, whatever the umask says).
} // namespace

bool makeOwnerOnlyFolder(const QString& dir)
{
    QStringList missing;
    for (QFileInfo at(QDir::cleanPath(QFileInfo(dir).absoluteFilePath())); !at.exists();
         at = QFileInfo(at.absolutePath())) {
        missing.prepend(at.absoluteFilePath());
        if (at.isRoot())
            break;
    }
    for (const QString& d : missing)
        if (!QDir().mkdir(d, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner) &&
            !QFileInfo(d).isDir())
            return false;
    return true;
}

QString describeSqlError(const QSqlError& error)
{
    const QString text = error.databaseText().isEmpty() ? error.text() : error.databaseText();
    const QString lower = text.toLower();
    if (lower.contains(QLatin1String("full")))
        return QStringLiteral("the disk is full, so nothing more could be saved");
    if (lower.contains(QLatin1String("readonly")) || lower.contains(QLatin1String("read-only")))
        return QStringLiteral("the database file is read-only, so nothing can be saved to it");
    if (lower.contains(QLatin1String("not a database")) || lower.contains(QLatin1String("malformed")))
        return QStringLiteral("the database file is not a Teach Me - Show Me database, or it is damaged");
    if (Database::isBusy(error))
        return QStringLiteral("the database is in use by another program");
    return text.isEmpty() ? QStringLiteral("the database reported an unknown error") : text;
}

bool Database::isBusy(const QSqlError& error)
{
    const QString code = error.nativeErrorCode();
    if (code == QLatin1String("5") || code == QLatin1String("6"))
        return true;
    const QString lower = (error.databaseText() + error.driverText()).toLower();
    return lower.contains(QLatin1String("locked")) || lower.contains(QLatin1String("busy"));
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
    QString dir = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
    if (dir.isEmpty())
        dir = QDir::homePath() + QStringLiteral("/.local/share");
    const QString path = dir + QStringLiteral("/teachshow/teachshow.db");
    const QString legacy = legacyDefaultPath();
    return !QFileInfo::exists(path) && QFileInfo::exists(legacy) ? legacy : path;
}

QString Database::legacyDefaultPath()
{
    QString dir = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
    if (dir.isEmpty())
        dir = QDir::homePath() + QStringLiteral("/.local/share");
    return dir + QStringLiteral("/teachshow/teachshow/teachshow.db");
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
            return fail(
                QStringLiteral("The database %1 is read-only, so nothing could be saved to it. Ask whoever "
                               "looks after this computer to make it writable, or choose another file.")
                    .arg(path));
        if (created && !makeOwnerOnlyFolder(info.absolutePath()))
            return fail(QStringLiteral("The folder %1 could not be created.").arg(info.absolutePath()));
    }
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), nextConnectionName());
    db.setDatabaseName(path);
    if (readOnly)
        db.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY"));
    std::unique_ptr<Database> self(new Database(db, path));
    self->m_readOnly = readOnly;
    if (!self->m_db.open())
        return fail(QStringLiteral("The database %1 could not be opened: %2.")
                        .arg(path, describeSqlError(self->m_db.lastError())));
    if (created && !readOnly) // the owner alone may read a file that records a person's day
        QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    // Before any read, so a second process waits for the first one's migration instead of failing.
    if (Status s = self->setBusyTimeout(kDefaultBusyTimeoutMs); !s)
        return fail(QStringLiteral("The database %1 could not be opened: %2.").arg(path, s.error()));

    // Identify and check the file before writing anything, so a refused file keeps its exact bytes.
    bool fresh = false;
    if (Status s = self->identify(fresh); !s)
        return fail(s.error());
    const int version = self->schemaVersion();
    if (readOnly) {
        if (fresh)
            return fail(QStringLiteral("The database %1 is empty, so there is nothing to show.").arg(path));
        if (version < schema::latestVersion())
            return fail(
                QStringLiteral("The database %1 was made by an older version. It is brought up to date when "
                               "the program opens it to write (the window, for example), not read-only.")
                    .arg(path));
        return self;
    }
    if (!inMemory) {
        // Switching a new file to WAL takes it exclusively, and SQLite does not wait for that on its own
        // (the busy timeout is not consulted): a second process opening the same new file at the same
        // moment is told "busy", so it waits here, as long as the busy timeout, and tries again.
        QElapsedTimer waited;
        waited.start();
        Status s = self->exec(QStringLiteral("PRAGMA journal_mode=WAL"));
        const QString busy =
            QStringLiteral("the database is in use by another program"); // describeSqlError's
        while (!s && s.error() == busy && waited.elapsed() < kDefaultBusyTimeoutMs) {
            QThread::msleep(20);
            s = self->exec(QStringLiteral("PRAGMA journal_mode=WAL"));
        }
        if (!s)
            return fail(QStringLiteral("The database %1 could not be prepared: %2").arg(path, s.error()));
        faults::check(words::Store::tr("preparing the database"),
                      self->exec(QStringLiteral("PRAGMA synchronous=NORMAL")));
    }
    faults::check(words::Store::tr("preparing the database"),
                  self->exec(QStringLiteral("PRAGMA foreign_keys=ON")));
    if (Status s = self->migrate(upTo); !s)
        return fail(
            QStringLiteral("The database %1 could not be brought up to date: %2").arg(path, s.error()));
    return self;
}

Status Database::setBusyTimeout(int ms)
{
    if (Status s = exec(QStringLiteral("PRAGMA busy_timeout=%1").arg(ms)); !s)
        return s;
    m_busyTimeoutMs = ms;
    return {};
}

Status Database::migrate(int upTo)
{
    // One exclusive transaction for every step, the version read again inside it: a second process
    // that opened the same new file meanwhile waits here, then finds the work done.
    Transaction tx(*this, Transaction::Mode::Exclusive);
    if (!tx.started())
        return fail(tx.error());
    const int current = schemaVersion();
    if (current < 0)
        return fail(QStringLiteral("its version could not be read"));
    auto id = run(QStringLiteral("PRAGMA application_id"));
    if (!id || !id->next())
        return fail(QStringLiteral("it could not be read"));
    if (id->value(0).toInt() != kApplicationId)
        if (Status s = exec(QStringLiteral("PRAGMA application_id = %1").arg(kApplicationId)); !s)
            return s;
    for (const schema::Migration& m : schema::migrations()) {
        if (m.version <= current || m.version > upTo)
            continue;
        for (const QString& statement : m.statements)
            if (Status s = exec(statement); !s)
                return fail(QStringLiteral("migration %1 (%2) failed: %3")
                                .arg(QString::number(m.version), QLatin1String(m.summary), s.error()));
        if (Status s = exec(QStringLiteral("PRAGMA user_version = %1").arg(m.version)); !s)
            return s;
    }
    return tx.commit();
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

Status Database::backupTo(const QString& target) const
{
    if (QFileInfo::exists(target))
        return fail(QStringLiteral("the backup file %1 already exists").arg(target));
    QSqlQuery q(m_db);
    if (!q.prepare(QStringLiteral("VACUUM INTO ?")))
        return fail(describeSqlError(q.lastError()));
    q.addBindValue(target);
    if (!q.exec())
        return fail(QStringLiteral("the backup copy %1 could not be written: %2")
                        .arg(target, describeSqlError(q.lastError())));
    QFile::setPermissions(target, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    return {};
}

Transaction::Transaction(Database& db, Mode mode) : m_db(db)
{
    if (m_db.m_transactionDepth == 0) {
        m_outermost = true;
        m_db.m_transactionFailed = false;
        QSqlQuery begin(m_db.m_db);
        if (!begin.exec(mode == Mode::Exclusive ? QStringLiteral("BEGIN EXCLUSIVE")
                                                : QStringLiteral("BEGIN IMMEDIATE"))) {
            m_busy = Database::isBusy(begin.lastError());
            m_error = describeSqlError(begin.lastError());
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
        faults::check(words::Store::tr("undoing a change that failed"),
                      m_db.exec(QStringLiteral("ROLLBACK")));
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
        faults::check(words::Store::tr("undoing a change that failed"),
                      m_db.exec(QStringLiteral("ROLLBACK")));
        return fail(QStringLiteral("part of the change failed, so none of it was saved"));
    }
    QSqlQuery commit(m_db.m_db);
    if (!commit.exec(QStringLiteral("COMMIT"))) {
        m_busy = Database::isBusy(commit.lastError());
        QString why = describeSqlError(commit.lastError());
        faults::check(words::Store::tr("undoing a change that failed"),
                      m_db.exec(QStringLiteral("ROLLBACK")));
        return fail(why);
    }
    return {};
}

} // namespace ts
