// Show Me's accuracy and speed on long logs (issue 17 items 2 and 6, issue 19 item 5): the hour of day to
// the quarter, a minimum share of the examples per branch that leaves short demonstrations alone, and rule
// statistics summed as whole multiples of each class's weight (compacted counts times the up-weighting).
#include "core/learning/features.h"
#include "core/learning/rowsets.h"
#include "core/learning/ruleset.h"
#include "core/learning/showmeconfig.h"
#include "synthetic.h"

#include <cstring>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::learn;

TEST(ShowMeFeaturesTest, TheHourOfDayIsRoundedDownToItsQuarter)
{
    const Millis day = housetime::fromDateTime(QDate(2026, 12, 14), QTime(0, 0));
    EXPECT_FLOAT_EQ(features::hourOfDay(day + 17 * kHour + 52 * kMinute), 17.75f);
    EXPECT_FLOAT_EQ(features::hourOfDay(day + 17 * kHour + 45 * kMinute), 17.75f);
    EXPECT_FLOAT_EQ(features::hourOfDay(day + 17 * kHour + 44 * kMinute + 59 * kSecond), 17.5f);
    EXPECT_FLOAT_EQ(features::hourOfDay(day + 23 * kHour + 59 * kMinute), 23.75f);
}

namespace {
/// The smallest weight of any node of the tree.
double smallestNode(const DecisionTree& t)
{
    double least = 1e300;
    for (const TreeNode& n : t.nodes())
        least = std::min(least, n.weight);
    return least;
}
/// n cases of x in [0, 10), "Yes" in a pocket x > 10 - width.
Dataset pocketSet(int n, float width)
{
    Dataset d = test::synthetic(
        n, 0, 1, [](const float*) { return 0; }, 0, 5);
    for (int i = 0; i < d.size(); ++i)
        d.setClass(i, d.value(i, 0) > 10.0f - width ? 1 : 0);
    return d;
}
} // namespace

TEST(ShowMeLearnerTest, ALongLogsBranchesHoldATenthOfAPercentAndShortOnesAreLeftAlone)
{
    TreeOptions c45, showMe = showme::boostOptions().tree;
    c45.prune = showMe.prune = false;
    // 40,000 cases (a long log) with a pocket of about 16: C4.5's minimum of 2 isolates it; Show Me's
    // needs 40 per branch.
    const Dataset big = pocketSet(40000, 0.004f);
    const DecisionTree loose = DecisionTree::grow(big, big.weights(), c45);
    const DecisionTree bounded = DecisionTree::grow(big, big.weights(), showMe);
    EXPECT_LT(smallestNode(loose), 40);
    EXPECT_GE(smallestNode(bounded), 40 - 1e-9);
    // 1,000 cases (a demonstration of a quarter of an hour): the share is under 2 cases, so a pocket of
    // about 10 cases is still learnt, exactly as C4.5 learns it.
    const Dataset small = pocketSet(1000, 0.1f);
    const DecisionTree a = DecisionTree::grow(small, small.weights(), c45);
    const DecisionTree b = DecisionTree::grow(small, small.weights(), showMe);
    EXPECT_EQ(a.leafCount(), b.leafCount());
    EXPECT_GT(a.leafCount(), 1);
    int right = 0, pocket = 0;
    const RowMatrix rows = small.x();
    for (int i = 0; i < small.size(); ++i)
        if (small.cls(i) == 1) {
            ++pocket;
            right += b.predict(rows.row(i).data()) == 1;
        }
    ASSERT_GT(pocket, 0);
    EXPECT_EQ(right, pocket);
}

// The statistics of rules whose cases weigh whole multiples of a unit per class (compacted counts, with
// an activity's examples weighted up by an uneven factor) are counted on bit planes of the multiples:
// they must be the weights of the cases each rule covers.
TEST(LearnerSpeedTest, RuleCountsOnWholeMultiplesOfEachClasssWeight)
{
    const auto truth = [](const float* r) { return (r[0] == 1 && r[3] > 4.5f) || r[4] <= 2 ? 1 : 0; };
    const Dataset d = test::synthetic(5000, 3, 2, truth, 0.05, 13);
    const RowMatrix rows = d.x();
    Eigen::VectorXd w = d.weights();
    for (int i = 0; i < d.size(); ++i)
        w(i) = (1 + (i * 7919) % 300) *
               (d.cls(i) == 1 ? 2.4375 : 1.0); // 300 counts per class, sparse and dense words
    const DecisionTree tree = DecisionTree::grow(d, w, TreeOptions{});
    const RuleSet set = RuleSet::fromTree(tree, d, rows, w, 0.25);
    ASSERT_GT(set.rules().size(), 2u);
    for (const Rule& r : set.rules()) {
        double covered = 0, correct = 0;
        for (int i = 0; i < d.size(); ++i)
            if (r.fires(rows.row(i).data())) {
                covered += w(i);
                correct += d.cls(i) == r.cls ? w(i) : 0;
            }
        EXPECT_NEAR(r.covered, covered, 1e-6 * covered);
        EXPECT_NEAR(r.correct, correct, 1e-6 * std::max(1.0, correct));
    }
}

namespace {
void expectSameRules(const RuleSet& a, const RuleSet& b)
{
    ASSERT_EQ(a.rules().size(), b.rules().size());
    EXPECT_EQ(a.defaultClass(), b.defaultClass());
    EXPECT_EQ(a.defaultConfidence(), b.defaultConfidence());
    for (size_t r = 0; r < a.rules().size(); ++r) {
        const Rule& x = a.rules()[r];
        const Rule& y = b.rules()[r];
        EXPECT_EQ(x.cls, y.cls);
        EXPECT_EQ(x.covered, y.covered); // bit for bit: the same cases summed in the same order
        EXPECT_EQ(x.correct, y.correct);
        ASSERT_EQ(x.conditions.size(), y.conditions.size());
        for (size_t c = 0; c < x.conditions.size(); ++c) {
            EXPECT_EQ(x.conditions[c].attribute, y.conditions[c].attribute);
            EXPECT_EQ(x.conditions[c].op, y.conditions[c].op);
            EXPECT_EQ(x.conditions[c].value, y.conditions[c].value);
        }
    }
}
} // namespace

// The conditions' row sets made once for every rule set on the same rows (every activity of a fold, every
// trial) give exactly the rule sets made with their own sets: for two labellings of the same rows, with
// unknown values, boosted-looking weights, and some cases of weight 0 (then the shared sets are not used).
TEST(LearnerSpeedTest, SharedConditionSetsGiveTheSameRuleSets)
{
    const auto truth = [](const float* r) { return (r[0] == 1 && r[3] > 4.5f) || r[4] <= 2 ? 1 : 0; };
    Dataset d = test::synthetic(3000, 3, 2, truth, 0.05, 21);
    for (int i = 0; i < d.size(); i += 17)
        d.x()(i, 3) = kMissing;
    const RowMatrix rows = toRows(d.x());
    const detail::RowSets shared(d);
    for (int labelling = 0; labelling < 2; ++labelling) {
        if (labelling == 1)
            for (int i = 0; i < d.size(); ++i)
                d.setClass(i, d.x()(i, 1) == 1 || d.x()(i, 4) > 7 ? 1 : 0);
        for (bool someZero : {false, true}) {
            Eigen::VectorXd w(d.size());
            for (int i = 0; i < d.size(); ++i)
                w(i) = someZero && i % 11 == 0 ? 0.0 : 0.3 + 0.01 * ((i * 7919) % 97);
            const DecisionTree tree = DecisionTree::grow(d, w, TreeOptions{});
            std::vector<Vote> own, viaShared;
            const RuleSet a = RuleSet::fromTree(tree, d, rows, w, 0.25, &own, true, 30);
            const RuleSet b = RuleSet::fromTree(tree, d, rows, w, 0.25, &viaShared, true, 30, &shared);
            ASSERT_GT(a.rules().size(), 1u);
            expectSameRules(a, b);
            ASSERT_EQ(own.size(), viaShared.size());
            for (size_t i = 0; i < own.size(); ++i) {
                EXPECT_EQ(own[i].cls, viaShared[i].cls);
                EXPECT_EQ(own[i].confidence, viaShared[i].confidence);
            }
        }
    }
}

// Each fold's training cases compacted by the groups found once for the whole data set are exactly what
// compacting that subset anew gives: the same cases in the same order, the same weights bit for bit.
TEST(LearnerSpeedTest, CompactingASubsetByGroupsFoundOnceIsCompactingItAnew)
{
    std::vector<Attribute> attrs{
        Attribute::discrete(QStringLiteral("S"), {QStringLiteral("0"), QStringLiteral("1")}),
        Attribute::continuous(QStringLiteral("Minutes"))};
    Dataset d(attrs, {QStringLiteral("no"), QStringLiteral("yes")});
    const int n = 2000;
    d.resize(n);
    for (int i = 0; i < n; ++i) {
        const float minutes =
            i % 13 == 0 ? kMissing : (i % 29 == 0 ? -0.0f : static_cast<float>((i * 7) % 11));
        const float row[2] = {static_cast<float>(i % 2), minutes};
        d.setCase(i, row, (i / 3) % 2, 0.1 + 0.01 * (i % 7)); // uneven weights: the order of adding shows
    }
    const std::vector<int> first = d.firstIdentical();
    for (int leftOut = 0; leftOut < 4; ++leftOut) {
        std::vector<int> rows;
        for (int i = 0; i < n; ++i)
            if ((i / 500) != leftOut)
                rows.push_back(i);
        const Dataset anew = d.subset(rows).compact();
        const Dataset byGroup = d.compactSubset(rows, first);
        ASSERT_EQ(anew.size(), byGroup.size());
        ASSERT_LT(anew.size(), static_cast<int>(rows.size())); // something was merged
        for (int k = 0; k < anew.size(); ++k) {
            EXPECT_EQ(anew.cls(k), byGroup.cls(k));
            EXPECT_EQ(anew.weight(k), byGroup.weight(k));
            for (int a = 0; a < 2; ++a) {
                const float u = anew.value(k, a), v = byGroup.value(k, a);
                EXPECT_TRUE((isMissing(u) && isMissing(v)) || std::memcmp(&u, &v, sizeof u) == 0);
            }
        }
    }
}
