// The robot's memory (issue 7 item 3). What a picture costs when the robot starts a step, against
// recording the same entry without one (the baseline, same run); and what "why didn't it do it?"
// costs (the house rebuilt from the sensor log at a past moment) against judging the same
// conditions on the live sensors (the baseline). The house is the built-in robot house with a day of
// sensor log: the TV and the person's room change every few minutes.
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/explainer.h"
#include "core/behaviour/history.h"
#include "core/behaviour/houseindex.h"
#include "core/clock/clock.h"
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"
#include "sim/houserenderer.h"
#include "sim/simworld.h"

#include <QBuffer>
#include <QGuiApplication>
#include <algorithm>
#include <benchmark/benchmark.h>

using namespace ts;

namespace {

const Millis kStart = housetime::parse(QStringLiteral("2026-12-14 06:00")).value();

struct House
{
    House() : clock(Clock::stepped(kStart))
    {
        model = housefile::load(housefile::builtInPath()).value();
        db = std::move(Database::open(QStringLiteral(":memory:"))).value();
        store = std::move(SensorStore::open(*db, clock)).value();
        (void)houseinstaller::install(*db, *store, model);
        index = std::move(HouseIndex::open(*db, *store)).value();
        (void)index->refresh();
        service = std::make_unique<BehaviourService>(*db, *store, *index);
        history = std::make_unique<ActionHistory>(*db);
        world = std::make_unique<sim::SimWorld>(model, *store, clock);
    }
    HouseModel model;
    Clock clock;
    std::unique_ptr<Database> db;
    std::unique_ptr<SensorStore> store;
    std::unique_ptr<HouseIndex> index;
    std::unique_ptr<BehaviourService> service;
    std::unique_ptr<ActionHistory> history;
    std::unique_ptr<sim::SimWorld> world;
};

HistoryEntry entry(Millis at)
{
    HistoryEntry e;
    e.at = at;
    e.behaviourName = QStringLiteral("Join me");
    e.event = HistoryEntry::Event::Action;
    e.detail = QStringLiteral("say “Shall I join you?”");
    return e;
}

QByteArray picture(const sim::SimWorld& world)
{
    sim::RenderOptions o;
    o.showSensorLabels = false;
    const QImage image = sim::HouseRenderer(o).render(world, 480);
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return png;
}

void BM_RecordBaselineNoPicture(benchmark::State& state)
{
    House h;
    Millis t = kStart;
    for (auto _ : state)
        benchmark::DoNotOptimize(h.history->record(entry(t += kSecond)).ok());
}
BENCHMARK(BM_RecordBaselineNoPicture)->Unit(benchmark::kMicrosecond);

void BM_RecordWithPicture(benchmark::State& state)
{
    House h;
    h.history->setPictureProvider([&h] { return picture(*h.world); });
    Millis t = kStart;
    for (auto _ : state)
        benchmark::DoNotOptimize(h.history->record(entry(t += kSecond)).ok());
    state.counters["png_kB"] = double(picture(*h.world).size()) / 1024.0;
}
BENCHMARK(BM_RecordWithPicture)->Unit(benchmark::kMillisecond);

struct Explained
{
    Explained()
    {
        const QByteArray json = R"({"format": "teachshow-behaviours", "version": 1, "user_behaviours": [
            {"template": "state", "name": "Join me",
             "conditions": [{"kind": "held", "for": "10m", "sensor": "TV", "value": "On"},
                            {"kind": "person_in", "room": "Living Room"}],
             "actions": [{"do": "say", "text": "Shall I join you?"}]}]})";
        (void)h.service->importJson(json, QStringLiteral("bench.json"));
        id = h.service->userBehaviours()->first().id;
        const int tv = h.store->idByName(QStringLiteral("TV"));
        int living = 0, kitchen = 0;
        for (const Location& l : h.index->rooms())
            (l.name == QLatin1String("Living Room") ? living : kitchen) = l.id;
        // A day: every 7 minutes the TV, every 11 the person's room.
        for (Millis t = kStart; t < kStart + 16 * kHour; t += kMinute) {
            h.clock.jumpTo(t);
            const qint64 m = (t - kStart) / kMinute;
            if (m % 7 == 0)
                (void)h.store->set(tv, (m / 7) % 2);
            if (m % 11 == 0)
                (void)h.store->set(sensorid::kPersonRoom, (m / 11) % 2 ? living : kitchen);
        }
        behaviour = h.service->generatedBehaviours(id)->last();
    }
    House h;
    int id = 0;
    Behaviour behaviour;
};

void BM_JudgeNowBaseline(benchmark::State& state)
{
    Explained e;
    for (auto _ : state) {
        const EvalContext ctx = EvalContext::at(*e.h.store, e.h.clock.now());
        int held = 0;
        for (const ConditionPtr& c : e.behaviour.preconditions)
            held += c->evaluate(ctx) ? 1 : 0;
        benchmark::DoNotOptimize(held);
    }
}
BENCHMARK(BM_JudgeNowBaseline)->Unit(benchmark::kMicrosecond);

void BM_ExplainAPastMoment(benchmark::State& state)
{
    Explained e;
    const Explainer explainer(*e.h.service, *e.h.store, *e.h.index);
    qint64 i = 0, answered = 0;
    for (auto _ : state) {
        // Moments spread over the logged day (06:00 to 22:00).
        const Millis t = kStart + kHour + (i++ * 13 * kMinute) % (14 * kHour);
        auto r = explainer.explain(e.id, t);
        answered += r.ok() ? 1 : 0;
        benchmark::DoNotOptimize(r.ok());
    }
    state.counters["answered"] = double(answered) / double(std::max<qint64>(1, i));
}
BENCHMARK(BM_ExplainAPastMoment)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
