// libFuzzer target: any bytes given as a scenario script parse or are refused with the file's name;
// a parsed script expands over a week without trouble, and its stream gives the same events.
#include "core/house/housefile.h"
#include "core/scenario/script.h"

#include <cstdint>
#include <cstdlib>

namespace {
const ts::HouseModel& house()
{
    static const ts::HouseModel h = [] {
        auto loaded = ts::housefile::load(ts::housefile::builtInPath());
        if (!loaded.ok())
            std::abort();
        return loaded.value();
    }();
    return h;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    auto script = ts::script::parse(bytes, QStringLiteral("fuzz.json"), house());
    if (!script.ok()) {
        if (!script.error().startsWith(QStringLiteral("fuzz.json: ")))
            std::abort();
        return 0;
    }
    const ts::Millis start = ts::housetime::parse(QStringLiteral("2026-12-14 08:00")).value();
    const auto events = script->expand(start, start + 7 * ts::kDay);
    for (qsizetype i = 1; i < events.size(); ++i)
        if (events[i].at < events[i - 1].at)
            std::abort();
    // The stream a long run reads gives exactly the same events, a day at a time.
    ts::ScriptStream stream(*script, start, start + 7 * ts::kDay);
    for (const ts::ScriptEvent& e : events) {
        const ts::ScriptEvent* s = stream.peek();
        if (!s || s->at != e.at || s->source != e.source)
            std::abort();
        stream.pop();
    }
    if (stream.peek())
        std::abort();
    return 0;
}
