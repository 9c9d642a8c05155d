// Show Me learner benchmark (issues 6, 17 and 19). Targets: 10-trial boosted training (as Show Me trains)
// on 100,000 sensor vectors of 60 sensors under 1 s; classifying one live vector for 20 activities under
// 15 microseconds; Kasteren's 28 leave-one-day-out folds for all three representations, as `teachshow
// evaluate` judges them by default (with the temporal features), under 5 s in all. CPU times.
//
// The data imitate a Show Me log: 60 two-state sensors sampled once a second, each switching now and
// then (on average every two minutes), so neighbouring samples are often alike; the activity is a
// rule over a few sensors with 2 % of the labels wrong. A second training set has every vector drawn
// afresh (no repeats at all), the learner's worst case. The baseline, measured in the same run, is one
// trial (a single pruned tree and its rules) on the same data: boosting's cost is read against it. For
// the temporal features, the baseline is the same learner trying every threshold (C4.5's way) instead of
// at most 64 per attribute.
#include "core/learning/boostedmodel.h"
#include "core/learning/evaluator.h"
#include "core/learning/eventlog.h"
#include "core/learning/onevsrest.h"
#include "core/learning/recogniser.h"
#include "core/learning/recorder.h"
#include "core/learning/showmeconfig.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"

#include <QCoreApplication>
#include <benchmark/benchmark.h>
#include <optional>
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
        attrs.push_back(Attribute::discrete(QStringLiteral("Sensor %1").arg(a + 1),
                                            {QStringLiteral("Off"), QStringLiteral("On")}));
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
        int cls = (row[static_cast<size_t>(a)] == 1 && row[static_cast<size_t>(b)] == 0) ||
                  row[static_cast<size_t>(c)] == 1;
        if (noise(rng))
            cls = 1 - cls;
        d.setCase(i, row.data(), cls);
    }
    return d;
}

void train(benchmark::State& state, bool markov, int trials, bool trees = false, bool showMe = true)
{
    const Dataset d = makeLog(markov, 1);
    BoostOptions o = showMe ? showme::boostOptions() : BoostOptions{};
    if (!showMe)
        o.globalPruning = false;
    o.trials = trials;
    o.trees = trees;
    int run = 0, rules = 0;
    for (auto _ : state) {
        TrainReport report;
        auto m = BoostedModel::train(d, o, nullptr, &report);
        benchmark::DoNotOptimize(m.ok());
        run = report.trialsRun;
        rules = m.ok() ? m->ruleCount() : 0;
    }
    state.counters["trials_kept"] = run;
    state.counters["rules"] = rules;
}

void BM_Train10Trials_ShowMeLog(benchmark::State& s)
{
    train(s, true, 10);
}
void BM_Baseline1Trial_ShowMeLog(benchmark::State& s)
{
    train(s, true, 1);
}
void BM_Train10Trials_AllDistinct(benchmark::State& s)
{
    train(s, false, 10);
}
void BM_Baseline1Trial_AllDistinct(benchmark::State& s)
{
    train(s, false, 1);
}
// The tree form (the multi-class evaluation's), and the rule sets without global pruning or a rule
// budget (before issue 17), for comparison.
void BM_Train10Trials_ShowMeLog_Trees(benchmark::State& s)
{
    train(s, true, 10, true);
}
void BM_Train10Trials_ShowMeLog_Unpruned(benchmark::State& s)
{
    train(s, true, 10, false, false);
}

/// The van Kasteren 2008 data set, when it is beside the checkout.
const EventLog* kasteren()
{
    static const std::optional<EventLog> log = []() -> std::optional<EventLog> {
        auto l = logimport::load(QStringLiteral(TEACHSHOW_SOURCE_DIR "/../shared/data/kasteren-2008"));
        return l ? std::optional<EventLog>(std::move(l).value()) : std::nullopt;
    }();
    return log ? &*log : nullptr;
}

/// All 28 folds of the three representations, as `teachshow evaluate` runs them with no options
/// (`threads` 0: one fold per core at once, as evaluate does; 1: one after another).
void kasterenFolds(benchmark::State& state, int maxThresholds, int threads)
{
    const EventLog* log = kasteren();
    if (!log) {
        state.SkipWithError("the Kasteren data set is not at ../shared/data/kasteren-2008");
        return;
    }
    const FeatureOptions f = showme::featureOptions(log->dayCount());
    double classAccuracyLast = 0;
    for (auto _ : state) {
        for (Representation rep :
             {Representation::Raw, Representation::ChangePoint, Representation::LastFired}) {
            SliceOptions so;
            so.representation = rep;
            so.timeOfDay = f.timeOfDay;
            so.sinceFired = f.sinceChanged;
            const SliceSet slices = makeSlices(*log, so);
            EvalOptions eo;
            eo.boost = showme::boostOptions();
            eo.boost.tree.maxThresholds = maxThresholds;
            eo.threads = threads;
            auto r = leaveOneDayOut(slices, eo);
            if (r && rep == Representation::LastFired)
                classAccuracyLast = r->classAccuracy;
        }
    }
    state.counters["class_acc_last"] = classAccuracyLast;
}
void BM_Kasteren28Folds3Representations(benchmark::State& s)
{
    kasterenFolds(s, TreeOptions{}.maxThresholds, 0);
}
void BM_Baseline_Kasteren28Folds_OneAfterAnother(benchmark::State& s)
{
    kasterenFolds(s, TreeOptions{}.maxThresholds, 1);
}
void BM_Baseline_Kasteren28Folds_EveryThreshold(benchmark::State& s)
{
    kasterenFolds(s, 65000, 1);
}

/// A Kasteren-sized set with temporal features: 40,000 slices, 14 sensors, the hour of day and 14
/// "minutes since" attributes of many distinct values, seven activities; one model per activity.
Dataset temporalSet()
{
    std::vector<Attribute> attrs;
    for (int a = 0; a < 14; ++a)
        attrs.push_back(
            Attribute::discrete(QStringLiteral("S%1").arg(a), {QStringLiteral("0"), QStringLiteral("1")}));
    attrs.push_back(Attribute::continuous(QStringLiteral("Hour")));
    for (int a = 0; a < 14; ++a)
        attrs.push_back(Attribute::continuous(QStringLiteral("Since S%1").arg(a)));
    QStringList classes{QStringLiteral("idle")};
    for (int k = 1; k <= 7; ++k)
        classes << QStringLiteral("A%1").arg(k);
    Dataset d(attrs, classes);
    const int n = 40000;
    d.resize(n);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> minutes(0, 1440);
    std::uniform_int_distribution<int> sensor(0, 13);
    std::bernoulli_distribution noise(0.05);
    std::vector<float> row(attrs.size(), 0);
    for (int i = 0; i < n; ++i) {
        std::fill(row.begin(), row.end(), 0.0f);
        row[static_cast<size_t>(sensor(rng))] = 1;
        row[14] = static_cast<float>(i % 1440) / 60.0f;
        for (int a = 0; a < 14; ++a)
            row[static_cast<size_t>(15 + a)] = minutes(rng);
        int cls = 0;
        for (int k = 0; k < 7; ++k)
            if (row[static_cast<size_t>(k)] == 1 && row[static_cast<size_t>(15 + k)] < 30)
                cls = k + 1;
        if (noise(rng))
            cls = static_cast<int>(rng() % 8);
        d.setCase(i, row.data(), cls);
    }
    return d;
}

void temporal(benchmark::State& state, int maxThresholds)
{
    static const Dataset d = temporalSet();
    BoostOptions o = showme::boostOptions();
    o.tree.maxThresholds = maxThresholds;
    int rules = 0;
    for (auto _ : state) {
        auto m = OneVsRest::train(d, o);
        rules = 0;
        for (int a = 0; m && a < m->activityCount(); ++a)
            rules += m->ruleCount(a);
    }
    state.counters["rules"] = rules;
}
void BM_TemporalOneModelPerActivity(benchmark::State& s)
{
    temporal(s, TreeOptions{}.maxThresholds);
}
void BM_Baseline_TemporalEveryThreshold(benchmark::State& s)
{
    temporal(s, 65000);
}

/// A house of 60 sensors and 20 learnt activities, recognised from the live SensorStore.
struct Live
{
    std::unique_ptr<Database> db = std::move(Database::open(QStringLiteral(":memory:"))).value();
    Clock clock = Clock::stepped(0);
    std::unique_ptr<SensorStore> storeOpened = std::move(SensorStore::open(*db, clock)).value();
    SensorStore& store = *storeOpened;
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
                m.inputs.push_back({i, true, {0, 1}, true, {}, {}});
            m.model = std::move(BoostedModel::train(d, showme::boostOptions())).value();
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
    static const BoostedModel m = std::move(BoostedModel::train(d, showme::boostOptions())).value();
    std::vector<float> row(kSensors, 1);
    for (auto _ : state)
        benchmark::DoNotOptimize(m.shareOf(1, row.data()));
}

} // namespace

BENCHMARK(BM_Baseline1Trial_ShowMeLog)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Train10Trials_ShowMeLog)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Train10Trials_ShowMeLog_Trees)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Train10Trials_ShowMeLog_Unpruned)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Baseline1Trial_AllDistinct)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Train10Trials_AllDistinct)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Baseline1Activity)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Classify20Activities)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Baseline_TemporalEveryThreshold)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_TemporalOneModelPerActivity)->Unit(benchmark::kMillisecond)->Iterations(1);
// The Kasteren runs: "Time" is the clock a user waits on, "CPU" the whole process's (every thread's).
BENCHMARK(BM_Baseline_Kasteren28Folds_EveryThreshold)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Baseline_Kasteren28Folds_OneAfterAnother)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Kasteren28Folds3Representations)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
