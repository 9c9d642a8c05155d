// The compiled classifier (CompiledRules) must answer exactly as the rule sets themselves do.
#include "core/learning/boostedmodel.h"
#include "synthetic.h"

#include <array>
#include <gtest/gtest.h>
#include <random>

using namespace ts;
using namespace ts::learn;

namespace {

int mixed(const float* r)
{
    return (r[0] == 1 && r[1] == 0) || r[4] + r[5] > 11.0f ? 1 : 0;
}

/// Random vectors over the data's attributes, some values unknown and some out of the seen range.
std::vector<std::vector<float>> randomRows(const Dataset& d, int n, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 11.0f);
    std::bernoulli_distribution coin(0.5), unknown(0.05);
    std::vector<std::vector<float>> rows;
    for (int i = 0; i < n; ++i) {
        std::vector<float> r(static_cast<size_t>(d.attributeCount()));
        for (int a = 0; a < d.attributeCount(); ++a) {
            const bool discrete = d.attributes()[static_cast<size_t>(a)].isDiscrete();
            r[static_cast<size_t>(a)] = unknown(rng) ? kMissing
                                        : discrete   ? (coin(rng) ? 1.0f : 0.0f)
                                                     : u(rng);
        }
        rows.push_back(std::move(r));
    }
    return rows;
}

/// Random rows where some values are exactly the thresholds the rules test (the edges of the parts).
std::vector<std::vector<float>> edgeRows(const BoostedModel& m, const Dataset& d, int n, unsigned seed)
{
    std::vector<float> tested;
    for (const RuleSet& t : m.trials())
        for (const Rule& r : t.rules())
            for (const Condition& c : r.conditions)
                tested.push_back(c.value);
    std::vector<std::vector<float>> rows = randomRows(d, n, seed);
    std::mt19937 rng(seed + 100);
    if (tested.empty())
        return rows;
    std::uniform_int_distribution<size_t> pick(0, tested.size() - 1);
    std::uniform_int_distribution<int> attr(0, d.attributeCount() - 1);
    for (auto& r : rows)
        for (int k = 0; k < 3; ++k)
            r[static_cast<size_t>(attr(rng))] = tested[pick(rng)];
    return rows;
}

/// The reference: predict() with the fired rules asked for walks every rule set itself.
void expectSameVotes(const BoostedModel& m, const Dataset& d, unsigned seed)
{
    int disagreements = 0;
    const CompiledRules compiled(m.trials(), d.classCount());
    EXPECT_TRUE(compiled.usesBitSets());
    EXPECT_EQ(compiled.ruleCount(), m.ruleCount());
    std::vector<std::vector<float>> rows = randomRows(d, 3000, seed);
    for (auto& r : edgeRows(m, d, 2000, seed))
        rows.push_back(std::move(r));
    for (const auto& r : rows) {
        std::array<double, kMaxClasses> bySets{}, byRules{};
        compiled.tally(r.data(), bySets.data());
        compiled.tallyByRules(r.data(), byRules.data());
        EXPECT_EQ(bySets, byRules);
        const Prediction fast = m.predict(r.data());
        const Prediction slow = m.predict(r.data(), true);
        ASSERT_EQ(fast.share.size(), slow.share.size());
        for (Eigen::Index c = 0; c < fast.share.size(); ++c)
            disagreements += fast.share(c) != slow.share(c);
        EXPECT_EQ(fast.cls, slow.cls);
        EXPECT_EQ(m.predictClass(r.data()), slow.cls);
        EXPECT_EQ(m.shareOf(1, r.data()), slow.share(1));
    }
    EXPECT_EQ(disagreements, 0);
}

} // namespace

TEST(CompiledRulesTest, BoostedRuleSetsVoteExactlyAsTheReference)
{
    const Dataset d = test::synthetic(3000, 6, 3, mixed, 0.05, 21);
    auto m = BoostedModel::train(d);
    ASSERT_TRUE(m.ok());
    ASSERT_GT(m->trials().size(), 1u);
    ASSERT_GT(m->ruleCount(), 4);
    expectSameVotes(*m, d, 1);
}

TEST(CompiledRulesTest, OneTrialVotesExactlyAsTheReference)
{
    const Dataset d = test::synthetic(2000, 6, 3, mixed, 0.05, 22);
    BoostOptions o;
    o.trials = 1;
    auto m = BoostedModel::train(d, o);
    ASSERT_TRUE(m.ok());
    ASSERT_EQ(m->trials().size(), 1u);
    expectSameVotes(*m, d, 2);
}

TEST(CompiledRulesTest, ThreeClassesAndAReloadedModelVoteAsTheReference)
{
    Dataset two = test::synthetic(3000, 4, 3, mixed, 0.1, 23);
    Dataset d(two.attributes(), {QStringLiteral("No"), QStringLiteral("Yes"), QStringLiteral("Maybe")});
    d.resize(two.size());
    const RowMatrix rows = two.x();
    for (int i = 0; i < two.size(); ++i)
        d.setCase(i, rows.row(i).data(), rows(i, 6) > 7.0f ? 2 : two.cls(i));
    auto m = BoostedModel::train(d);
    ASSERT_TRUE(m.ok());
    expectSameVotes(*m, d, 3);
    auto back = BoostedModel::fromJson(m->toJson());
    ASSERT_TRUE(back.ok());
    expectSameVotes(*back, d, 4);
    for (const auto& r : randomRows(d, 500, 5))
        EXPECT_EQ(back->predict(r.data()).share, m->predict(r.data()).share);
}
