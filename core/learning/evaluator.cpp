#include "core/learning/evaluator.h"

#include "core/learning/onevsrest.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <optional>
#include <set>
#include <thread>

namespace ts::learn {

void foldRows(const SliceSet& slices, int day, std::vector<int>& train, std::vector<int>& test)
{
    train.clear();
    test.clear();
    for (int i = 0; i < slices.data.size(); ++i)
        (slices.day[static_cast<size_t>(i)] == day ? test : train).push_back(i);
}

namespace {

std::vector<RocPoint> rocCurve(const std::vector<std::pair<double, bool>>& scored)
{
    std::vector<RocPoint> out;
    double pos = 0, neg = 0;
    for (const auto& [s, p] : scored)
        (p ? pos : neg) += 1;
    for (int k = 100; k >= 0; --k) {
        const double t = k / 100.0;
        double tp = 0, fp = 0;
        for (const auto& [s, p] : scored)
            if (s >= t - 1e-12)
                (p ? tp : fp) += 1;
        out.push_back({t, pos > 0 ? tp / pos : 0, neg > 0 ? fp / neg : 0});
    }
    return out;
}

} // namespace

namespace {

/// What one fold adds to the pooled figures.
struct FoldOutcome
{
    QString error; ///< empty: the fold was trained and tested
    Eigen::MatrixXi confusion;
    std::vector<std::vector<std::pair<double, bool>>> scored; ///< per class
    std::vector<int> rules;                                   ///< per class (one model per activity)
    double trials = 0;
    double seconds = 0;
};

/// Trains on every day but `day` and answers each slice of `day`, as the live recogniser would.
FoldOutcome runFold(const SliceSet& slices, const EvalOptions& options, const std::vector<int>& first,
                    int day)
{
    const int k = slices.data.classCount();
    FoldOutcome f;
    f.confusion = Eigen::MatrixXi::Zero(k, k);
    f.scored.resize(static_cast<size_t>(k));
    f.rules.assign(static_cast<size_t>(k), 0);
    std::vector<int> train, test;
    foldRows(slices, day, train, test);
    const auto t0 = std::chrono::steady_clock::now();
    std::optional<BoostedModel> model;
    std::optional<OneVsRest> perActivity;
    if (options.oneModelPerActivity) {
        std::vector<TrainReport> reports;
        auto m = OneVsRest::trainCompacted(slices.data.compactSubset(train, first), options.boost, nullptr,
                                           &reports);
        if (!m) {
            f.error = m.error();
            return f;
        }
        perActivity = std::move(m).value();
        double t = 0;
        for (size_t a = 0; a < reports.size(); ++a) {
            t += reports[a].trialsRun;
            f.rules[a + 1] = perActivity->ruleCount(static_cast<int>(a));
        }
        f.trials = reports.empty() ? 0 : t / static_cast<double>(reports.size());
    } else {
        TrainReport report;
        auto m = BoostedModel::train(slices.data.subset(train), options.boost, nullptr, &report);
        if (!m) {
            f.error = m.error();
            return f;
        }
        model = std::move(m).value();
        f.trials = report.trialsRun;
    }
    f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<float> row(static_cast<size_t>(slices.data.attributeCount()));
    std::vector<double> conf;
    int previous = -1;
    for (int i : test) {
        for (int a = 0; a < slices.data.attributeCount(); ++a)
            row[static_cast<size_t>(a)] = slices.data.value(i, a);
        if (slices.previousAttribute >= 0)
            row[static_cast<size_t>(slices.previousAttribute)] =
                previous < 0 ? kMissing : static_cast<float>(previous);
        const int truth = slices.data.cls(i);
        int answer = 0;
        if (perActivity) {
            answer = perActivity->predict(row.data(), &conf);
            // Scores for the ROC points: each activity's own confidence; "none" is what the best leaves.
            double best = 0;
            for (int c = 1; c < k; ++c) {
                f.scored[static_cast<size_t>(c)].push_back({conf[static_cast<size_t>(c - 1)], truth == c});
                best = std::max(best, conf[static_cast<size_t>(c - 1)]);
            }
            f.scored[0].push_back({1 - best, truth == 0});
        } else {
            const Prediction p = model->predict(row.data());
            answer = p.cls;
            for (int c = 0; c < k; ++c)
                f.scored[static_cast<size_t>(c)].push_back({p.share(c), truth == c});
        }
        previous = answer;
        f.confusion(truth, answer) += 1;
    }
    return f;
}

int threadsFor(const EvalOptions& options, int folds)
{
    int n = options.threads;
    if (n <= 0)
        n = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return std::clamp(n, 1, std::max(1, folds));
}

} // namespace

Result<EvalResult> leaveOneDayOut(const SliceSet& slices, const EvalOptions& options,
                                  const TrainControl* control)
{
    const auto started = std::chrono::steady_clock::now();
    const int k = slices.data.classCount();
    EvalResult r;
    r.classes = slices.data.classes();
    r.confusion = Eigen::MatrixXi::Zero(k, k);
    r.meanRules.assign(static_cast<size_t>(k), 0.0);
    r.maxRules.assign(static_cast<size_t>(k), 0);
    std::set<int> daySet(slices.day.begin(), slices.day.end());
    if (daySet.size() < 2)
        return fail(QStringLiteral("Leave-one-day-out needs at least two days of data."));
    std::vector<int> days(daySet.begin(), daySet.end());
    const int folds = options.maxFolds > 0 ? std::min<int>(options.maxFolds, static_cast<int>(days.size()))
                                           : static_cast<int>(days.size());
    days.resize(static_cast<size_t>(folds));
    // The slices compared once: each fold's training cases are then compacted by group, exactly as
    // compacting them anew would (the folds differ only by the day left out).
    const std::vector<int> first =
        options.oneModelPerActivity ? slices.data.firstIdentical() : std::vector<int>();

    // Folds are taken in turn by the calling thread and its helpers; only the calling thread reports
    // progress (TrainControl's promise). A cancelled run starts no further fold.
    std::vector<FoldOutcome> outcomes(static_cast<size_t>(folds));
    std::atomic<int> next{0}, finished{0};
    std::atomic<bool> cancelled{false};
    auto work = [&](bool reports) {
        for (;;) {
            if (control && control->cancelled()) {
                cancelled = true;
                return;
            }
            const int i = next.fetch_add(1);
            if (i >= folds)
                return;
            outcomes[static_cast<size_t>(i)] = runFold(slices, options, first, days[static_cast<size_t>(i)]);
            const int done = finished.fetch_add(1) + 1;
            if (reports && control)
                control->report(static_cast<double>(done) / folds);
        }
    };
    r.threads = threadsFor(options, folds);
    std::vector<std::thread> helpers;
    for (int t = 1; t < r.threads; ++t)
        helpers.emplace_back(work, false);
    work(true);
    for (std::thread& t : helpers)
        t.join();
    if (cancelled || (control && control->cancelled()))
        return fail(QStringLiteral("Training was cancelled."));

    // Pooled in the order of the days, as one fold after another would have. (A multi-class fold counts
    // no rules: its zeros change neither sum.)
    double trials = 0;
    int fold = 0;
    std::vector<std::vector<std::pair<double, bool>>> scored(static_cast<size_t>(k));
    for (const FoldOutcome& f : outcomes) {
        if (!f.error.isEmpty())
            return fail(f.error);
        r.confusion += f.confusion;
        for (size_t c = 0; c < static_cast<size_t>(k); ++c) {
            r.meanRules[c] += f.rules[c];
            r.maxRules[c] = std::max(r.maxRules[c], f.rules[c]);
            scored[c].insert(scored[c].end(), f.scored[c].begin(), f.scored[c].end());
        }
        trials += f.trials;
        r.trainSeconds += f.seconds;
        ++fold;
    }
    r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    r.folds = fold;
    for (double& m : r.meanRules)
        m = fold ? m / fold : 0;
    r.meanTrials = fold ? trials / fold : 0;
    const double total = r.confusion.sum();
    r.sliceAccuracy = total > 0 ? r.confusion.trace() / total : 0;
    double recallSum = 0;
    int present = 0;
    for (int c = 0; c < k; ++c) {
        ClassFigures f;
        f.name = r.classes[c];
        f.support = r.confusion.row(c).sum();
        const double answered = r.confusion.col(c).sum();
        f.precision = answered > 0 ? r.confusion(c, c) / answered : 0;
        f.recall = f.support > 0 ? static_cast<double>(r.confusion(c, c)) / f.support : 0;
        f.f1 = f.precision + f.recall > 0 ? 2 * f.precision * f.recall / (f.precision + f.recall) : 0;
        if (f.support > 0) {
            recallSum += f.recall;
            ++present;
        }
        r.majority = std::max(r.majority, total > 0 ? f.support / total : 0);
        r.perClass.push_back(f);
        r.roc.push_back(rocCurve(scored[static_cast<size_t>(c)]));
    }
    r.classAccuracy = present ? recallSum / present : 0;
    return r;
}

} // namespace ts::learn
