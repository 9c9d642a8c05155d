#include "core/learning/boostedmodel.h"
#include "core/learning/ruleset.h"
#include "core/learning/tree.h"
#include "synthetic.h"

#include <QJsonArray>
#include <QJsonObject>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::learn;

namespace {

int aAndNotB(const float* r)
{
    return r[0] == 1 && r[1] == 0 ? 1 : 0;
}

struct TreeTest : testing::Test
{
    BoostOptions single()
    {
        BoostOptions o;
        o.trials = 1;
        return o;
    }
};

} // namespace

TEST_F(TreeTest, RecoversAConjunctionAsOneRule)
{
    const Dataset d = test::synthetic(400, 5, 0, aAndNotB);
    auto model = BoostedModel::train(d, single());
    ASSERT_TRUE(model.ok()) << model.error().toStdString();
    const QStringList text = model->rulesText();
    EXPECT_TRUE(text.filter(QStringLiteral("IF A = On AND B = Off THEN Yes [")).size() == 1)
        << text.join('\n').toStdString();
    const Dataset fresh = test::synthetic(200, 5, 0, aAndNotB, 0, 7);
    EXPECT_DOUBLE_EQ(test::accuracy(fresh, [&](const float* r) { return model->predictClass(r); }), 1.0);
}

TEST_F(TreeTest, FindsAThresholdOnAContinuousAttribute)
{
    auto truth = [](const float* r) { return r[1] > 6.5f ? 1 : 0; };
    const Dataset d = test::synthetic(500, 1, 2, truth);
    const DecisionTree tree = DecisionTree::grow(d, d.weights(), TreeOptions{});
    ASSERT_FALSE(tree.nodes().empty());
    const TreeNode& root = tree.nodes().front();
    EXPECT_EQ(root.attribute, 1);
    EXPECT_TRUE(root.continuous);
    EXPECT_NEAR(root.threshold, 6.5, 0.1);
    EXPECT_EQ(tree.leafCount(), 2);
    const Dataset fresh = test::synthetic(300, 1, 2, truth, 0, 9);
    EXPECT_GT(test::accuracy(fresh, [&](const float* r) { return tree.predict(r); }), 0.97);
}

TEST_F(TreeTest, PruningShrinksATreeGrownOnNoise)
{
    const Dataset d = test::synthetic(
        600, 10, 0, [](const float*) { return 0; }, 0.3);
    TreeOptions raw;
    raw.prune = false;
    const DecisionTree unpruned = DecisionTree::grow(d, d.weights(), raw);
    const DecisionTree pruned = DecisionTree::grow(d, d.weights(), TreeOptions{});
    EXPECT_GT(unpruned.leafCount(), 20);
    EXPECT_LT(pruned.leafCount() * 4, unpruned.leafCount());
}

TEST_F(TreeTest, UnknownValuesGoDownEveryBranch)
{
    Dataset d = test::synthetic(400, 4, 0, aAndNotB);
    // Hide A in every fifth case; the truth is still learnt from the rest.
    for (int i = 0; i < d.size(); i += 5)
        d.setValue(i, 0, kMissing);
    const DecisionTree tree = DecisionTree::grow(d, d.weights(), TreeOptions{});
    const float unknownA[] = {kMissing, 0, 0, 0};
    const Eigen::VectorXd p = tree.classify(unknownA);
    EXPECT_NEAR(p.sum(), 1.0, 1e-9);
    EXPECT_GT(p(0), 0.2); // A off would say No,
    EXPECT_GT(p(1), 0.2); // A on would say Yes: both branches count.
    const float known[] = {1, 0, 0, 0};
    EXPECT_EQ(tree.predict(known), 1);
}

TEST_F(TreeTest, RuleConfidenceIsTheLaplaceRatio)
{
    const Dataset d = test::synthetic(300, 3, 0, aAndNotB);
    auto model = BoostedModel::train(d, single());
    ASSERT_TRUE(model.ok());
    for (const Rule& r : model->trials().front().rules())
        EXPECT_DOUBLE_EQ(r.confidence, (r.correct + 1) / (r.covered + 2));
}

TEST_F(TreeTest, AModelSurvivesJson)
{
    const Dataset d = test::synthetic(
        300, 4, 1, [](const float* r) { return r[0] == 1 || r[4] > 7 ? 1 : 0; }, 0.05);
    auto model = BoostedModel::train(d);
    ASSERT_TRUE(model.ok());
    auto again = BoostedModel::fromJson(model->toJson());
    ASSERT_TRUE(again.ok()) << again.error().toStdString();
    EXPECT_EQ(again->rulesText(), model->rulesText());
    const RowMatrix rows = d.x();
    for (int i = 0; i < d.size(); ++i)
        EXPECT_DOUBLE_EQ(again->predict(rows.row(i).data()).confidence,
                         model->predict(rows.row(i).data()).confidence);
}

TEST_F(TreeTest, DamagedJsonIsRefused)
{
    QJsonObject o{{QStringLiteral("format"), QStringLiteral("teachshow-boosted-rules")},
                  {QStringLiteral("version"), 1}};
    auto m = BoostedModel::fromJson(o);
    EXPECT_FALSE(m.ok());
    EXPECT_FALSE(m.error().isEmpty());
}

// Issue 18 item 2: learning reads its saved rules through Result, and a damaged rule is named.
TEST_F(TreeTest, ADamagedRuleIsNamedInTheRefusal)
{
    const Dataset d = test::synthetic(
        300, 4, 1, [](const float* r) { return r[0] == 1 ? 1 : 0; }, 0.05);
    auto model = BoostedModel::train(d);
    ASSERT_TRUE(model.ok());
    QJsonObject o = model->toJson();
    QJsonArray trials = o.value(QStringLiteral("trials")).toArray();
    QJsonObject first = trials[0].toObject();
    QJsonArray rules = first.value(QStringLiteral("rules")).toArray();
    ASSERT_FALSE(rules.isEmpty());
    QJsonObject rule = rules[0].toObject();
    rule.insert(QStringLiteral("confidence"), 7);
    rules[0] = rule;
    first.insert(QStringLiteral("rules"), rules);
    trials[0] = first;
    o.insert(QStringLiteral("trials"), trials);
    auto back = BoostedModel::fromJson(o);
    ASSERT_FALSE(back.ok());
    EXPECT_TRUE(back.error().contains(QStringLiteral("rule 1 has no class or no confidence")))
        << back.error().toStdString();
}
