#include "core/learning/boostedmodel.h"
#include "synthetic.h"

#include <atomic>
#include <gtest/gtest.h>
#include <random>

using namespace ts;
using namespace ts::learn;

namespace {

// A diagonal boundary: trees approximate it by steps, boosting by many overlapping steps.
int diagonal(const float* r)
{
    return r[2] + r[3] > 10.0f ? 1 : 0;
}

BoostOptions withTrials(int n)
{
    BoostOptions o;
    o.trials = n;
    return o;
}

} // namespace

TEST(BoostingTest, HelpsOnANoisySet)
{
    // Noisy sensors: the learner sees the two numbers blurred (sd 0.5), the class follows the true ones.
    const Dataset test = test::synthetic(3000, 2, 2, diagonal, 0.0, 4);
    double a1 = 0, a10 = 0;
    for (unsigned seed : {3u, 5u, 8u}) {
        const Dataset train = test::synthetic(600, 2, 2, diagonal, 0.0, seed, 0.5f);
        auto one = BoostedModel::train(train, withTrials(1));
        auto ten = BoostedModel::train(train, withTrials(10));
        ASSERT_TRUE(one.ok() && ten.ok());
        EXPECT_GT(ten->trials().size(), 1u);
        a1 += test::accuracy(test, [&](const float* r) { return one->predictClass(r); }) / 3;
        a10 += test::accuracy(test, [&](const float* r) { return ten->predictClass(r); }) / 3;
    }
    EXPECT_GT(a10, a1 + 0.008) << "one trial " << a1 << ", ten trials " << a10;
}

TEST(BoostingTest, StopsEarlyWhenTheFirstTrialIsPerfect)
{
    const Dataset d = test::synthetic(300, 4, 0, [](const float* r) { return r[0] == 1 ? 1 : 0; });
    TrainReport report;
    auto m = BoostedModel::train(d, withTrials(10), nullptr, &report);
    ASSERT_TRUE(m.ok());
    EXPECT_EQ(m->trials().size(), 1u);
    EXPECT_EQ(report.trialsRun, 1);
    EXPECT_FALSE(report.stopReason.isEmpty());
}

TEST(BoostingTest, StopsEarlyOnPureNoise)
{
    const Dataset d = test::synthetic(
        400, 6, 0, [](const float*) { return 0; }, 0.5, 11);
    TrainReport report;
    auto m = BoostedModel::train(d, withTrials(10), nullptr, &report);
    ASSERT_TRUE(m.ok());
    EXPECT_LT(report.trialsRun, 10);
    EXPECT_FALSE(report.stopReason.isEmpty());
}

/// A Show Me-like log: `sensors` two-state sensors sampled once a second, each switching now and then;
/// the activity is (A on and B off) or C on, with `noise` of the labels wrong.
Dataset sensorLog(int n, int sensors, double noise, unsigned seed)
{
    std::vector<Attribute> attrs;
    for (int a = 0; a < sensors; ++a)
        attrs.push_back(
            Attribute::discrete(QStringLiteral("S%1").arg(a), {QStringLiteral("Off"), QStringLiteral("On")}));
    Dataset d(attrs, {QStringLiteral("No"), QStringLiteral("Yes")});
    d.resize(n);
    std::mt19937 rng(seed);
    std::bernoulli_distribution toggle(1.0 / 60), flip(noise);
    std::vector<float> row(static_cast<size_t>(sensors), 0);
    for (int i = 0; i < n; ++i) {
        for (float& v : row)
            if (toggle(rng))
                v = 1 - v;
        int cls = (row[0] == 1 && row[1] == 0) || row[2] == 1;
        if (flip(rng))
            cls = 1 - cls;
        d.setCase(i, row.data(), cls);
    }
    return d;
}

TEST(BoostingTest, StopsWhenTrialsOnMislabelledCasesMakeTheVoteWorse)
{
    // After the first trial only the mislabelled samples are left to boost; trials fitted to them make
    // the combined vote worse, and boosting stops instead of growing all ten.
    const Dataset d = sensorLog(20000, 30, 0.02, 41);
    TrainReport report;
    auto m = BoostedModel::train(d, withTrials(10), nullptr, &report);
    ASSERT_TRUE(m.ok());
    EXPECT_LT(report.errors.size(), 10u);
    EXPECT_LT(report.trialsRun, static_cast<int>(report.errors.size()));
    EXPECT_TRUE(report.stopReason.contains(QStringLiteral("boosting stopped and they were dropped")))
        << report.stopReason.toStdString();
    // The model kept still knows the concept: judged against the true labels of a fresh log.
    const Dataset clean = sensorLog(5000, 30, 0.0, 42);
    EXPECT_GT(test::accuracy(clean, [&](const float* r) { return m->predictClass(r); }), 0.98);
}

TEST(BoostingTest, ConfidenceIsTheWinnersVoteShare)
{
    const Dataset train = test::synthetic(600, 2, 2, diagonal, 0.1, 3);
    auto m = BoostedModel::train(train, withTrials(10));
    ASSERT_TRUE(m.ok());
    const float row[] = {0, 0, 9.0f, 9.0f};
    const Prediction p = m->predict(row, true);
    EXPECT_NEAR(p.share.sum(), 1.0, 1e-9);
    EXPECT_DOUBLE_EQ(p.confidence, p.share(p.cls));
    EXPECT_GE(p.confidence, 0.5);
    EXPECT_EQ(p.cls, 1);
    EXPECT_DOUBLE_EQ(m->shareOf(1, row), p.share(1));
    EXPECT_FALSE(p.fired.empty());
}

TEST(BoostingTest, ReportsProgressAndCanBeCancelled)
{
    const Dataset d = test::synthetic(2000, 8, 2, diagonal, 0.1, 5);
    std::vector<double> seen;
    TrainControl control;
    control.progress = [&](double p) { seen.push_back(p); };
    ASSERT_TRUE(BoostedModel::train(d, withTrials(3), &control).ok());
    ASSERT_FALSE(seen.empty());
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);
    for (size_t i = 1; i < seen.size(); ++i)
        EXPECT_GE(seen[i], seen[i - 1] - 1e-12);

    std::atomic<bool> stop{false};
    TrainControl cancelling;
    cancelling.cancel = &stop;
    cancelling.progress = [&](double) { stop = true; };
    auto m = BoostedModel::train(d, withTrials(10), &cancelling);
    EXPECT_FALSE(m.ok());
    EXPECT_EQ(m.error(), QStringLiteral("Training was cancelled."));
}

TEST(BoostingTest, RefusesAnEmptySet)
{
    const Dataset d = test::synthetic(0, 2, 0, diagonal);
    auto m = BoostedModel::train(d);
    EXPECT_FALSE(m.ok());
    EXPECT_FALSE(m.error().isEmpty());
}
