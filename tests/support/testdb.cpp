#include "support/testdb.h"

#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"

#include <gtest/gtest.h>

namespace ts::test {

std::unique_ptr<Database> memoryDb()
{
    auto db = Database::open(QStringLiteral(":memory:"));
    EXPECT_TRUE(db.ok()) << db.error().toStdString();
    return db.ok() ? std::move(db).value() : nullptr;
}

std::unique_ptr<SensorStore> openStore(Database& db, const Clock& clock)
{
    auto store = SensorStore::open(db, clock);
    EXPECT_TRUE(store.ok()) << store.error().toStdString();
    return store.ok() ? std::move(store).value() : nullptr;
}

HouseModel robotHouse()
{
    auto house = housefile::load(housefile::builtInPath());
    EXPECT_TRUE(house.ok()) << house.error().toStdString();
    return house.ok() ? house.value() : HouseModel{};
}

Millis at(const char* text)
{
    auto t = housetime::parse(QString::fromUtf8(text));
    EXPECT_TRUE(t.has_value()) << text;
    return t.value_or(0);
}

HouseFixture::HouseFixture(Millis start)
    : db(memoryDb()), clock(Clock::stepped(start ? start : at("2026-12-14 08:00"))), house(robotHouse())
{
    store = ts::test::openStore(*db, clock);
    Status s = houseinstaller::install(*db, *store, house);
    EXPECT_TRUE(s.ok()) << s.error().toStdString();
}

} // namespace ts::test
