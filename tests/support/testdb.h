#pragma once
// Helpers for tests that need a database: an in-memory one, or a file in a temporary folder that is
// removed afterwards; and the built-in robot house installed into it.

#include "core/clock/clock.h"
#include "core/house/housemodel.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"

#include <QTemporaryDir>
#include <memory>
#include <ostream>

/// Lets GoogleTest print QStrings readably in failure messages.
inline void PrintTo(const QString& s, std::ostream* os)
{
    *os << '"' << s.toStdString() << '"';
}

namespace ts::test {

/// Opens a fresh in-memory database at the latest schema; fails the test on error.
std::unique_ptr<Database> memoryDb();
/// SensorStore::open over `db`; fails the test with the reason on error (and returns null).
std::unique_ptr<SensorStore> openStore(Database& db, const Clock& clock);
/// The built-in robot house, parsed; fails the test on error.
HouseModel robotHouse();

/// A database, a stepped clock and a sensor store with the robot house installed.
struct HouseFixture
{
    explicit HouseFixture(Millis start = 0);
    std::unique_ptr<Database> db;
    Clock clock;
    std::unique_ptr<SensorStore> store;
    HouseModel house;
};

/// House time of "yyyy-MM-dd HH:mm[:ss]"; fails the test on a bad string.
Millis at(const char* text);

} // namespace ts::test
