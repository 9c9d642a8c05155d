#include "app/appcontext.h"

#include "app/commands.h"
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"

#include <QDateTime>
#include <QFileInfo>

namespace ts::app {

namespace {

using Kind = AppContext::Problem::Kind;

Error refuse(AppContext::Problem* problem, Kind kind, const QString& message)
{
    if (problem)
        problem->kind = kind;
    return fail(message);
}

QString otherHouseMessage(const QString& dbPath, const houseinstaller::StoredHouse& stored,
                          const QString& wanted, bool readOnly)
{
    const QString what =
        stored.name != wanted
            ? QStringLiteral("The database %1 belongs to the house \"%2\", not \"%3\".")
                  .arg(dbPath, stored.name, wanted)
            : QStringLiteral(
                  "The database %1 belongs to the house \"%2\" as installed on %3; the house file given "
                  "changes it.")
                  .arg(dbPath, stored.name, stored.installedAt);
    return what +
           (readOnly
                ? QStringLiteral(" Nothing has been changed; start without --house to see its own house.")
                : QStringLiteral(" Nothing has been changed. To replace its house, start again with "
                                 "--replace-house (a backup copy is written first)."));
}

} // namespace

QString AppContext::backupName(const QString& databasePath, const QDateTime& when)
{
    const QFileInfo info(databasePath);
    const QString stem = info.absolutePath() + QLatin1Char('/') + info.completeBaseName() +
                         QStringLiteral("-backup-") + when.toString(QStringLiteral("yyyy-MM-dd-HHmmss"));
    QString name = stem + QStringLiteral(".db");
    for (int n = 2; QFileInfo::exists(name); ++n)
        name = stem + QStringLiteral("-%1.db").arg(n);
    return name;
}

Result<std::unique_ptr<AppContext>> AppContext::open(const QCommandLineParser& parser,
                                                     std::unique_ptr<Clock> clock)
{
    return open(parser, std::move(clock), Options{});
}

Result<std::unique_ptr<AppContext>> AppContext::open(const QCommandLineParser& parser,
                                                     std::unique_ptr<Clock> clock, const Options& options,
                                                     Problem* problem)
{
    if (problem)
        *problem = Problem{};
    auto ctx = std::make_unique<AppContext>();
    ctx->clock = clock ? std::move(clock) : std::make_unique<Clock>();
    ctx->readOnly = options.readOnly || parser.isSet(readOnlyOption());
    const bool replace = options.replaceHouse || parser.isSet(replaceHouseOption());
    const bool houseGiven = parser.isSet(houseOption());
    ctx->housePath = houseGiven ? parser.value(houseOption()) : housefile::builtInPath();
    // Read the house before touching the database, so a bad file changes nothing.
    auto wanted = housefile::load(ctx->housePath);
    if (!wanted)
        return refuse(problem, Kind::Other, wanted.error());

    QString dbPath = parser.isSet(dbOption()) ? parser.value(dbOption()) : Database::defaultPath();
    if (ctx->readOnly && replace)
        return refuse(
            problem, Kind::Other,
            QStringLiteral("--replace-house changes the database, so it cannot go with --read-only."));
    if (ctx->readOnly && options.memoryIfMissing && dbPath != QLatin1String(":memory:") &&
        !QFileInfo::exists(dbPath)) {
        dbPath = QStringLiteral(":memory:");
        ctx->readOnly = false; // nothing on disk: the stand-in in memory may be written
        ctx->inMemoryStandIn = true;
    }
    const bool inMemory = dbPath == QLatin1String(":memory:");

    if (!ctx->readOnly && !inMemory) {
        DatabaseLock::Holder holder;
        auto lock = DatabaseLock::acquire(dbPath, &holder);
        if (!lock) {
            if (!holder.held) // a folder that cannot be made or written: not another program's doing
                return refuse(problem, Kind::Other, lock.error());
            if (problem)
                problem->holder = holder;
            return refuse(
                problem, Kind::Locked,
                lock.error() +
                    QStringLiteral(" Close that program first, or open the database with --read-only."));
        }
        ctx->lock = std::move(lock).value();
    }
    auto db = ctx->readOnly ? Database::openReadOnly(dbPath) : Database::open(dbPath);
    if (!db)
        return refuse(problem, Kind::Other, db.error());
    ctx->db = std::move(db).value();
    auto store = SensorStore::open(*ctx->db, *ctx->clock);
    if (!store)
        return refuse(problem, Kind::Other, store.error());
    ctx->store = std::move(store).value();

    const houseinstaller::StoredHouse stored = houseinstaller::stored(*ctx->db);
    auto otherHouse = [&]() {
        if (problem) {
            problem->storedHouse = stored.name;
            problem->wantedHouse = wanted->name;
        }
        return refuse(problem, Kind::OtherHouse,
                      otherHouseMessage(dbPath, stored, wanted->name, ctx->readOnly));
    };
    // Which house the database keeps, and whether the wanted one must be installed.
    bool install = false;
    if (stored.name.isEmpty()) {
        install = true; // a new database
    } else if (!stored.json.isEmpty()) {
        if (!houseGiven) {
            auto own = houseinstaller::storedHouse(*ctx->db);
            if (!own)
                return refuse(problem, Kind::Other, own.error());
            ctx->house = std::move(own).value();
            ctx->housePath.clear();
            return ctx;
        }
        if (!houseinstaller::isStored(*ctx->db, *wanted)) {
            if (!replace)
                return otherHouse();
            install = true;
        }
    } else if (stored.name != wanted->name) {
        // Written by an earlier version, which kept only the house's name.
        if (!replace && !houseGiven)
            return refuse(
                problem, Kind::OtherHouse,
                QStringLiteral("The database %1 holds the house \"%2\", but not its house file (earlier "
                               "versions did not keep it). Start once with --house and that house's "
                               "file. Nothing has been changed.")
                    .arg(dbPath, stored.name));
        if (!replace)
            return otherHouse();
        install = true;
    } else {
        install = !ctx->readOnly; // the same house by name: install it once more so the database keeps it
    }
    ctx->house = std::move(wanted).value();
    if (!install || ctx->readOnly)
        return ctx;
    if (!stored.name.isEmpty() && !inMemory) {
        ctx->backupPath = backupName(dbPath, QDateTime::currentDateTime());
        if (Status s = ctx->db->backupTo(ctx->backupPath); !s)
            return refuse(
                problem, Kind::Other,
                QStringLiteral("The house was not replaced: %1. Nothing has been changed.").arg(s.error()));
    }
    if (Status s = houseinstaller::install(*ctx->db, *ctx->store, ctx->house); !s)
        return refuse(problem, Kind::Other, s.error());
    return ctx;
}

} // namespace ts::app
