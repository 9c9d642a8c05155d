// libFuzzer target: any bytes given as a house file are either a valid house or a plain refusal
// naming the file; never a crash, a hang or undefined behaviour.
#include "core/house/housefile.h"

#include <QCoreApplication>
#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    auto house = ts::housefile::parse(bytes, QStringLiteral("fuzz.json"));
    if (!house.ok()) {
        if (!house.error().startsWith(QStringLiteral("fuzz.json: ")))
            std::abort(); // every refusal names the file
    } else {
        // A house that parses serialises to a file that parses again to the same shape.
        auto again = ts::housefile::parse(ts::housefile::serialise(*house), QStringLiteral("again.json"));
        if (!again.ok() || again->sensors.size() != house->sensors.size() ||
            again->rooms.size() != house->rooms.size())
            std::abort();
    }
    return 0;
}
