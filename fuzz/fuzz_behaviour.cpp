// libFuzzer target: any bytes imported as a behaviour file are imported whole or refused with the
// file's name, and a refusal changes nothing in the database. What is imported reads back from the
// database (nothing becomes unavailable) and exports, imports and exports again to the same bytes.
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/behaviourstore.h"
#include "core/behaviour/houseindex.h"
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"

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
    QSet<QString> builtIn;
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
        home->store = std::move(ts::SensorStore::open(*home->db, home->clock)).value();
        auto house = ts::housefile::load(ts::housefile::builtInPath());
        if (!house || !ts::houseinstaller::install(*home->db, *home->store, *house))
            std::abort();
        home->index = std::move(ts::HouseIndex::open(*home->db, *home->store)).value();
        home->service = std::make_unique<ts::BehaviourService>(*home->db, *home->store, *home->index);
        if (!home->service->ensureBuiltInSkills())
            std::abort();
        const auto skills = home->service->skills(); // kept alive: value() refers into it
        if (!skills)
            std::abort();
        for (const ts::Behaviour& s : *skills)
            home->builtIn.insert(s.name);
        return home;
    }();
    return *h;
}

qsizetype userBehaviours()
{
    auto all = home().service->userBehaviours();
    return all ? all->size() : -1;
}

// Forgets what an input imported so every input starts from the same home (the built-in skills stay).
void forget(Home& h)
{
    auto all = h.service->userBehaviours();
    if (!all)
        std::abort();
    for (const ts::UserBehaviour& u : *all)
        if (!h.service->remove(u.id))
            std::abort();
    auto rest = h.service->behaviours();
    if (!rest)
        std::abort();
    for (const ts::Behaviour& b : *rest)
        if (!b.isSkill && !ts::BehaviourStore(*h.db, *h.index).remove(b.id))
            std::abort();
    // Taught skills last: one may run another, so remove those nothing runs until none is left.
    for (bool removed = true; removed;) {
        removed = false;
        auto skills = h.service->skills();
        if (!skills)
            std::abort();
        for (const ts::Behaviour& s : *skills)
            if (!h.builtIn.contains(s.name) && h.service->removeSkill(s.name))
                removed = true;
    }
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
    // Imported: every behaviour reads back as it was stored.
    QList<ts::UnavailableBehaviour> unavailable;
    if (!ts::BehaviourStore(*h.db, *h.index).loadAll(&unavailable) || !unavailable.isEmpty())
        std::abort();
    auto exported = h.service->exportJson();
    if (!exported)
        std::abort();
    forget(h);
    // Its export is a file that imports again, to the same export.
    auto again = h.service->importJson(*exported, QStringLiteral("again.json"));
    if (!again)
        std::abort();
    auto second = h.service->exportJson();
    if (!second || *second != *exported)
        std::abort();
    forget(h);
    return 0;
}
