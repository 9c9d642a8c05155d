// libFuzzer target: any bytes imported as a behaviour file are imported whole or refused with the
// file's name, and a refusal changes nothing in the database.
#include "behaviour/behaviourservice.h"
#include "behaviour/houseindex.h"
#include "house/housefile.h"
#include "house/houseinstaller.h"
#include "store/database.h"
#include "store/sensorstore.h"

#include <QCoreApplication>

#include <cstdint>
#include <cstdlib>
#include <memory>

namespace {

struct Home
{
    std::unique_ptr<ts::Database> db;
    ts::Clock clock = ts::Clock::stepped(ts::housetime::parse(QStringLiteral("2026-12-14 08:00")).value());
    std::unique_ptr<ts::SensorStore> store;
    std::unique_ptr<ts::HouseIndex> index;
    std::unique_ptr<ts::BehaviourService> service;
};

Home& home()
{
    static Home* h = [] {
        static int argc = 1;
        static char name[] = "fuzz_behaviour";
        static char* argv[] = {name, nullptr};
        new QCoreApplication(argc, argv);
        auto* home = new Home;
        home->db = std::move(ts::Database::open(QStringLiteral(":memory:"))).value();
        home->store = std::make_unique<ts::SensorStore>(*home->db, home->clock);
        auto house = ts::housefile::load(ts::housefile::builtInPath());
        if (!house || !ts::houseinstaller::install(*home->db, *home->store, *house))
            std::abort();
        home->index = std::make_unique<ts::HouseIndex>(*home->db, *home->store);
        home->service = std::make_unique<ts::BehaviourService>(*home->db, *home->store, *home->index);
        if (!home->service->ensureBuiltInSkills())
            std::abort();
        return home;
    }();
    return *h;
}

qsizetype userBehaviours()
{
    auto all = home().service->userBehaviours();
    return all ? all->size() : -1;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    Home& h = home();
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const qsizetype before = userBehaviours();
    const int sensors = static_cast<int>(h.store->all().size());
    auto n = h.service->importJson(bytes, QStringLiteral("fuzz.json"));
    if (!n.ok()) {
        if (!n.error().startsWith(QStringLiteral("fuzz.json")))
            std::abort(); // every refusal names the file
        if (userBehaviours() != before || static_cast<int>(h.store->all().size()) != sensors)
            std::abort(); // and changes nothing
        return 0;
    }
    // Imported: forget them again so every input starts from the same home.
    auto all = h.service->userBehaviours();
    if (!all)
        std::abort();
    for (const ts::UserBehaviour& u : *all)
        if (!h.service->remove(u.id))
            std::abort();
    return 0;
}
