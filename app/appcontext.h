#pragma once
// AppContext: what every command starts from. Opens the database (--db or the default in the
// user's data folder) and settles its house:
//  - a new database gets the house of --house, or the built-in robot house, and remembers it;
//  - after that a start without --house uses the house the database remembers, and a --house that
//    differs from it is refused unless --replace-house is given; then a backup copy of the database
//    is written beside it first, and sensors the new house lacks are retired with their history.
// A writer holds the database's lock (DatabaseLock) for as long as the context lives; a second one
// is refused with who holds it. --read-only (or Options::readOnly) opens the file read-only, takes no
// lock and writes nothing: callers must not run the house then (readOnly says so).
// Errors come back as one plain message for the terminal or a dialog, and `problem` says which.

#include "core/clock/clock.h"
#include "core/house/housemodel.h"
#include "core/store/database.h"
#include "core/store/databaselock.h"
#include "core/store/sensorstore.h"
#include "core/util/result.h"

#include <QCommandLineParser>
#include <memory>

namespace ts::app {

struct AppContext
{
    std::unique_ptr<Database> db;
    std::unique_ptr<Clock> clock;
    std::unique_ptr<SensorStore> store;
    HouseModel house;
    QString housePath;
    /// Opened read-only: nothing may be written, and the house must not be run.
    bool readOnly = false;
    /// No database file existed, so an empty one in memory holds the house (Options::memoryIfMissing).
    bool inMemoryStandIn = false;
    /// Where the backup copy was written when the house was replaced; empty otherwise.
    QString backupPath;
    /// Held while this process writes the database (none when read-only or in memory).
    std::unique_ptr<DatabaseLock> lock;

    struct Options
    {
        bool readOnly = false;        ///< as --read-only
        bool replaceHouse = false;    ///< as --replace-house
        bool memoryIfMissing = false; ///< read-only and no file yet: show the house from memory
    };
    /// Why open() refused, for callers that offer a way out (the window's dialogs).
    struct Problem
    {
        enum class Kind { None, Locked, OtherHouse, Other };
        Kind kind = Kind::None;
        DatabaseLock::Holder holder; ///< Locked: who has the database
        QString storedHouse;         ///< OtherHouse: the house the database belongs to
        QString wantedHouse;         ///< OtherHouse: the house asked for
    };

    /// Opens what the command line asks for. `clock` is moved in (a real clock when none is given).
    static Result<std::unique_ptr<AppContext>> open(const QCommandLineParser& parser,
                                                    std::unique_ptr<Clock> clock = nullptr);
    /// As above; `options` add to the command line's, and `problem` (if given) says why it refused.
    static Result<std::unique_ptr<AppContext>> open(const QCommandLineParser& parser,
                                                    std::unique_ptr<Clock> clock, const Options& options,
                                                    Problem* problem = nullptr);
    /// The name of the backup copy written before replacing the house of `databasePath` at `when`.
    static QString backupName(const QString& databasePath, const QDateTime& when);
};

} // namespace ts::app
