// Show Me learner benchmark (issue 6). Targets: 10-trial boosted training on 100,000 sensor vectors of
// 60 sensors in under 2 s; classifying one live vector for 20 activities in under 50 microseconds.
//
// The data imitate a Show Me log: 60 two-state sensors sampled once a second, each switching now and
// then (on average every two minutes), so neighbouring samples are often alike; the activity is a
// rule over a few sensors with 2 % of the labels wrong. A second training set has every vector drawn
// afresh (no repeats at all), the learner's worst case. The baseline, measured in the same run, is one
// trial (a single pruned tree and its rules) on the same data: boosting's cost is read against it.
#include "learning/boostedmodel.h"
#include "learning/recogniser.h"
#include "learning/recorder.h"
#include "store/database.h"
#include "store/sensorstore.h"

#include <QCoreApplication>

#include <benchmark/benchmark.h>

#include <random>

using namespace ts;
using namespace ts::learn;

namespace {

constexpr int kSensors = 60;
constexpr int kCases = 100000;

learn::Dataset makeLog(bool markov, unsigned seed, int target = 0)
{
    std::vector<Attribute> attrs;
    for (int a = 0; a < kSensors; ++a)
        attrs.push_back(Attribute::discrete(QStringLiteral("Sensor %1").arg(a + 1), {QStringLiteral("Off"), QStringLiteral("On")}));
    Dataset d(attrs, {QStringLiteral("not it"), QStringLiteral("it")});
    d.resize(kCases);
    std::mt19937 rng(seed);
    std::bernoulli_distribution toggle(1.0 / 120), coin(0.5), noise(0.02);
    std::vector<float> row(kSensors, 0);
    const int a = (3 * target) % kSensors, b = (3 * target + 1) % kSensors, c = (3 * target + 2) % kSensors;
    for (int i = 0; i < kCases; ++i) {
        for (int s = 0; s < kSensors; ++s)
            if (markov ? toggle(rng) : coin(rng))
                row[static_cast<size_t>(s)] = 1 - row[static_cast<size_t>(s)];
        int cls = (row[static_cast<size_t>(a)] == 1 && row[static_cast<size_t>(b)] == 0) || row[static_cast<size_t>(c)] == 1;
        if (noise(rng))
            cls = 1 - cls;
        d.setCase(i, row.data(), cls);
    }
    return d;
}

void train(benchmark::State& state, bool markov, int trials)
{
    const Dataset d = makeLog(markov, 1);
    BoostOptions o;
    o.trials = trials;
    int run = 0;
    for (auto _ : state) {
        TrainReport report;
        auto m = BoostedModel::train(d, o, nullptr, &report);
        benchmark::DoNotOptimize(m.ok());
        run = report.trialsRun;
    }
    state.counters["trials_kept"] = run;
}

void BM_Train10Trials_ShowMeLog(benchmark::State& s) { train(s, true, 10); }
void BM_Baseline1Trial_ShowMeLog(benchmark::State& s) { train(s, true, 1); }
void BM_Train10Trials_AllDistinct(benchmark::State& s) { train(s, false, 10); }
void BM_Baseline1Trial_AllDistinct(benchmark::State& s) { train(s, false, 1); }

/// A house of 60 sensors and 20 learnt activities, recognised from the live SensorStore.
struct Live
{
    std::unique_ptr<Database> db = std::move(Database::open(QStringLiteral(":memory:"))).value();
    Clock clock = Clock::stepped(0);
    SensorStore store{*db, clock};
    ActivityStore activities{*db, store};
    Recogniser recogniser{activities};

    Live()
    {
        QList<SensorDef> defs;
        for (int i = 1; i <= kSensors; ++i) {
            SensorDef d;
            d.id = i;
            d.name = QStringLiteral("Sensor %1").arg(i);
            d.type = QStringLiteral("reed");
            defs << d;
        }
        (void)store.defineMany(defs);
        for (int k = 0; k < 20; ++k) {
            auto a = activities.create(QStringLiteral("Activity %1").arg(k + 1));
            const Dataset d = makeLog(true, 100 + static_cast<unsigned>(k), k).subset([] {
                std::vector<int> r;
                for (int i = 0; i < 20000; ++i)
                    r.push_back(i);
                return r;
            }());
            ActivityModel m;
            m.activityId = a->id;
            for (int i = 1; i <= kSensors; ++i)
                m.inputs.push_back({i, true, {0, 1}, true});
            m.model = std::move(BoostedModel::train(d)).value();
            recogniser.setModel(std::move(m));
        }
        for (int i = 1; i <= kSensors; i += 2)
            (void)store.set(i, 1);
    }
};

void BM_Classify20Activities(benchmark::State& state)
{
    static Live live;
    int rules = 0;
    for (auto _ : state) {
        live.recogniser.classify();
        benchmark::DoNotOptimize(live.recogniser.confidence(1));
    }
    for (const ActivityConfidence& c : live.recogniser.current())
        rules += c.hasModel;
    state.counters["models"] = rules;
}

void BM_Baseline1Activity(benchmark::State& state)
{
    static const Dataset d = makeLog(true, 100);
    static const BoostedModel m = std::move(BoostedModel::train(d)).value();
    std::vector<float> row(kSensors, 1);
    for (auto _ : state)
        benchmark::DoNotOptimize(m.shareOf(1, row.data()));
}

} // namespace

BENCHMARK(BM_Baseline1Trial_ShowMeLog)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Train10Trials_ShowMeLog)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Baseline1Trial_AllDistinct)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Train10Trials_AllDistinct)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Baseline1Activity)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Classify20Activities)->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
