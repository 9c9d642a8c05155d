#pragma once
// HouseIndex::open for tests: fails the test with the reason when the index cannot be read.

#include "core/behaviour/houseindex.h"

#include <gtest/gtest.h>
#include <memory>

namespace ts::test {

inline std::unique_ptr<HouseIndex> openIndex(Database& db, const SensorStore& sensors)
{
    auto index = HouseIndex::open(db, sensors);
    EXPECT_TRUE(index.ok()) << index.error().toStdString();
    return index.ok() ? std::move(index).value() : nullptr;
}

} // namespace ts::test
