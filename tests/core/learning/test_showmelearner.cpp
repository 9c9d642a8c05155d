// Show Me's learner as a whole (issue 17 and issue 19 item 5): bounded thresholds made once per data set,
// global pruning to a readable rule count, one model per activity decided as the live Recogniser decides,
// the rules in words as "Read the rules" and "Why?" show them.
#include "core/learning/globalprune.h"
#include "core/learning/onevsrest.h"
#include "core/learning/showmeconfig.h"
#include "synthetic.h"

#include <QJsonDocument>
#include <QSet>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::learn;

TEST(ThresholdBinsTest, ExactWhenFewValuesAndBoundedOtherwise)
{
    const Dataset few = test::synthetic(200, 0, 1, [](const float*) { return 0; });
    Dataset rounded = few;
    for (int i = 0; i < rounded.size(); ++i)
        rounded.setValue(i, 0, std::floor(rounded.value(i, 0))); // 0..9: ten values
    const ThresholdBins exact(rounded, 64);
    EXPECT_EQ(exact.cuts(0), (std::vector<float>{0, 1, 2, 3, 4, 5, 6, 7, 8})); // every boundary, as C4.5
    for (int i = 0; i < rounded.size(); ++i)
        EXPECT_EQ(exact.codes(0)[i], static_cast<uint16_t>(rounded.value(i, 0)));

    const ThresholdBins bounded(few, 16); // 200 distinct values
    ASSERT_LE(bounded.cuts(0).size(), 16u);
    ASSERT_GE(bounded.cuts(0).size(), 12u);
    for (int i = 0; i < few.size(); ++i) {
        const uint16_t b = bounded.codes(0)[i];
        const auto& cuts = bounded.cuts(0);
        // Bin b holds (cut[b-1], cut[b]]: "value <= cut[b]" is "bin <= b".
        if (b < cuts.size()) {
            EXPECT_LE(few.value(i, 0), cuts[b]);
        }
        if (b > 0) {
            EXPECT_GT(few.value(i, 0), cuts[b - 1]);
        }
    }
}

TEST(ThresholdBinsTest, BoundedThresholdsStillFindTheConcept)
{
    // X1 > 6.3 on 5,000 distinct values: 64 quantile thresholds land within a bin's width of it.
    const auto truth = [](const float* r) { return r[0] > 6.3f ? 1 : 0; };
    const Dataset d = test::synthetic(5000, 2, 2, truth, 0, 3);
    TreeOptions o;
    o.maxThresholds = 64;
    const DecisionTree t = DecisionTree::grow(d, d.weights(), o);
    const Dataset unseen = test::synthetic(2000, 2, 2, truth, 0, 4);
    EXPECT_GT(test::accuracy(unseen, [&](const float* r) { return t.predict(r); }), 0.98);
}

TEST(GlobalPruneTest, DropsARuleThatDecidesNothing)
{
    // Four cases; rule 0 covers cases 0-1 (class 1, right), rule 1 covers case 0 only (class 1, redundant),
    // rule 2 covers case 3 (class 0): the default already answers 0, but a rule of the default class is
    // what "Why?" shows for it, so it stays.
    std::vector<Rule> rules(3);
    rules[0].cls = 1;
    rules[0].covered = 2;
    rules[0].correct = 2;
    rules[0].confidence = 0.75;
    rules[1].cls = 1;
    rules[1].covered = 1;
    rules[1].correct = 1;
    rules[1].confidence = 0.67;
    rules[2].cls = 0;
    rules[2].covered = 1;
    rules[2].correct = 1;
    rules[2].confidence = 0.67;
    const std::vector<uint64_t> c0{0b0011}, c1{0b0001}, c2{0b1000};
    PruneCases cases{{1, 1, 1, 1}, {1, 1, 0, 0}, 2};
    const auto keep = globalPrune(rules, {&c0, &c1, &c2}, cases, 0, 0.25);
    EXPECT_EQ(keep, (std::vector<size_t>{0, 2}));
    // A budget keeps the rules right about the most weight.
    const auto one = globalPrune(rules, {&c0, &c1, &c2}, cases, 1, 0.25, 1);
    EXPECT_EQ(one.size(), 1u);
}

TEST(ShowMeConfigTest, TheMostConfidentRecognisedActivityWins)
{
    EXPECT_EQ(showme::decide({0.2, 0.4, 0.5}), -1); // 50 % is not above 50 %: none of them
    EXPECT_EQ(showme::decide({0.6, 0.9, 0.7}), 1);
    EXPECT_EQ(showme::decide({0.8, 0.3, 0.8}), 0); // a tie: the first listed
    EXPECT_FALSE(showme::recognised(0.5));
    EXPECT_TRUE(showme::recognised(0.51));
}

TEST(OneVsRestTest, OneModelPerActivityAndNoneOfThem)
{
    // Three classes: 0 none, 1 when A is on, 2 when B is on (and A off).
    std::vector<Attribute> attrs{Attribute::discrete("A", {"Off", "On"}),
                                 Attribute::discrete("B", {"Off", "On"}),
                                 Attribute::discrete("C", {"Off", "On"})};
    Dataset d(attrs, {"none", "one", "two"});
    d.resize(400);
    for (int i = 0; i < 400; ++i) {
        const float row[3] = {static_cast<float>(i % 2), static_cast<float>((i / 2) % 2),
                              static_cast<float>((i / 4) % 2)};
        d.setCase(i, row, row[0] == 1 ? 1 : row[1] == 1 ? 2 : 0);
    }
    auto m = OneVsRest::train(d, showme::boostOptions());
    ASSERT_TRUE(m.ok()) << m.error().toStdString();
    ASSERT_EQ(m->activityCount(), 2);
    EXPECT_EQ(m->model(0)->classes(), (QStringList{"not one", "one"}));
    const float a[3] = {1, 0, 0}, b[3] = {0, 1, 1}, none[3] = {0, 0, 1};
    EXPECT_EQ(m->predict(a), 1);
    EXPECT_EQ(m->predict(b), 2);
    EXPECT_EQ(m->predict(none), 0);
    EXPECT_LE(m->ruleCount(0), showme::kMaxRules);
}

TEST(GlobalPruneTest, ANoisyLogStaysWithinTheRuleBudget)
{
    // 10 % of the labels wrong on a two-condition concept over 12 attributes: unpruned boosting fits the
    // noise.
    const auto truth = [](const float* r) { return r[0] == 1 && r[1] == 0 ? 1 : 0; };
    const Dataset d = test::synthetic(4000, 12, 0, truth, 0.1, 7);
    BoostOptions loose;
    loose.globalPruning = false;
    const BoostOptions showMe = showme::boostOptions();
    auto before = BoostedModel::train(d, loose);
    auto after = BoostedModel::train(d, showMe);
    ASSERT_TRUE(before.ok() && after.ok());
    EXPECT_LE(after->ruleCount(), showme::kMaxRules);
    EXPECT_LT(after->ruleCount(), before->ruleCount());
    const Dataset unseen = test::synthetic(2000, 12, 0, truth, 0, 8);
    const double accBefore = test::accuracy(unseen, [&](const float* r) { return before->predictClass(r); });
    const double accAfter = test::accuracy(unseen, [&](const float* r) { return after->predictClass(r); });
    EXPECT_GE(accAfter, accBefore - 0.005) << "pruned " << accAfter << " against " << accBefore;
}

// Issue 19 item 5: what makes training fast must not change what is learnt.
TEST(LearnerSpeedTest, SharingAFoldsPreparationGivesEachActivityItsOwnModel)
{
    // Three activities on two-state and rounded continuous attributes (every threshold exact), some unknown.
    Dataset base = test::synthetic(
        3000, 4, 3, [](const float*) { return 0; }, 0, 7);
    Dataset d(base.attributes(), {"idle", "one", "two", "three"});
    d.resize(base.size());
    for (int i = 0; i < base.size(); ++i) {
        std::vector<float> row(static_cast<size_t>(base.attributeCount()));
        for (int a = 0; a < base.attributeCount(); ++a)
            row[static_cast<size_t>(a)] = a >= 4 ? std::round(base.value(i, a) * 4) / 4 : base.value(i, a);
        if (i % 37 == 0)
            row[5] = kMissing;
        const int cls = row[0] == 1 && row[4] > 6 ? 1 : row[1] == 1 && row[6] <= 3 ? 2 : row[2] == 1 ? 3 : 0;
        d.setCase(i, row.data(), i % 23 == 0 ? (cls + 1) % 4 : cls);
    }
    const BoostOptions o = showme::boostOptions();
    auto shared = OneVsRest::train(d, o);
    ASSERT_TRUE(shared.ok());
    for (int a = 1; a < d.classCount(); ++a) {
        Dataset binary(d.attributes(), {QStringLiteral("not %1").arg(d.classes()[a]), d.classes()[a]});
        binary.resize(d.size());
        binary.x() = d.x();
        for (int i = 0; i < d.size(); ++i)
            binary.setClass(i, d.cls(i) == a ? 1 : 0);
        showme::weightActivity(binary);
        auto own = BoostedModel::train(binary, o);
        ASSERT_TRUE(own.ok());
        ASSERT_NE(shared->model(a - 1), nullptr);
        EXPECT_EQ(shared->model(a - 1)->rulesText(), own->rulesText()) << "activity " << a;
    }
}

TEST(LearnerSpeedTest, RuleCountsAreTheWeightsTheRulesCover)
{
    // Rule statistics come from cached condition sets and, when the weights are few, from counting; both
    // must be the weights of the cases each rule really covers.
    const auto truth = [](const float* r) { return (r[0] == 1 && r[3] > 4.5f) || r[4] <= 2 ? 1 : 0; };
    const Dataset d = test::synthetic(4000, 3, 2, truth, 0.05, 11);
    const RowMatrix rows = d.x();
    Eigen::VectorXd few = d.weights(), many = d.weights();
    for (int i = 0; i < d.size(); ++i) {
        few(i) = d.cls(i) == 1 ? 2.5 : 1.0; // two weights: counted
        many(i) = 0.5 + (i % 97) / 50.0;    // 97 weights: summed case by case
    }
    for (const Eigen::VectorXd& w : {few, many}) {
        const DecisionTree tree = DecisionTree::grow(d, w, TreeOptions{});
        const RuleSet set = RuleSet::fromTree(tree, d, rows, w, 0.25);
        ASSERT_FALSE(set.rules().empty());
        for (const Rule& r : set.rules()) {
            double covered = 0, correct = 0;
            for (int i = 0; i < d.size(); ++i)
                if (r.fires(rows.row(i).data())) {
                    covered += w(i);
                    correct += d.cls(i) == r.cls ? w(i) : 0;
                }
            EXPECT_NEAR(r.covered, covered, 1e-6);
            EXPECT_NEAR(r.correct, correct, 1e-6);
        }
    }
}

// Issue 17 item 3 (and issue 12 item 10): "Read the rules" and "Why?" show the same lines, each rule once,
// and one answer for when no rule fits, the one the model really gives then.
TEST(ReadableRulesTest, EachRuleOnceAndOneOtherwiseThatWhyQuotes)
{
    // Two trials that both learnt "A = On -> Yes" (with their own confidences) and disagree by default.
    const QByteArray json = R"({"format":"teachshow-boosted-rules","version":1,
        "attributes":[{"name":"A","type":"discrete","values":["Off","On"]},{"name":"B","type":"discrete","values":["Off","On"]}],
        "classes":["not Cooking","Cooking"],
        "trials":[
          {"rules":[{"if":[[0,0,1]],"then":1,"covered":10,"correct":9,"confidence":0.9}],"default":0,"defaultConfidence":0.7},
          {"rules":[{"if":[[0,0,1]],"then":1,"covered":10,"correct":8,"confidence":0.8},
                    {"if":[[1,0,1]],"then":0,"covered":10,"correct":8,"confidence":0.75}],"default":1,"defaultConfidence":0.6}]})";
    auto m = BoostedModel::fromJson(QJsonDocument::fromJson(json).object());
    ASSERT_TRUE(m.ok()) << m.error().toStdString();
    const QStringList all = m->readableRules();
    EXPECT_EQ(all, (QStringList{"IF A = On THEN Cooking [90%]", "IF B = On THEN not Cooking [75%]",
                                "OTHERWISE not Cooking [54%]"}));

    const float on[2] = {1, 0}, off[2] = {0, 0}, both[2] = {1, 1};
    EXPECT_EQ(m->decidingRules(on), (QStringList{"IF A = On THEN Cooking [90%]"})); // once, not twice
    // Nothing fits: the defaults vote 0.7 against 0.6, and the line is the one "Read the rules" shows.
    EXPECT_EQ(m->predict(off).cls, 0);
    EXPECT_EQ(m->decidingRules(off), (QStringList{"OTHERWISE not Cooking [54%]"}));
    for (const float* row : {on, off, both})
        for (const QString& line : m->decidingRules(row))
            EXPECT_TRUE(all.contains(line)) << line.toStdString();
}

TEST(ReadableRulesTest, ALearntModelsWhyLinesAreAmongItsRules)
{
    const auto truth = [](const float* r) { return (r[0] == 1 && r[1] == 0) || r[2] == 1 ? 1 : 0; };
    const Dataset d = test::synthetic(3000, 5, 1, truth, 0.08, 5);
    auto m = BoostedModel::train(d, showme::boostOptions());
    ASSERT_TRUE(m.ok());
    const QStringList all = m->readableRules();
    EXPECT_EQ(all.size(), QSet<QString>(all.begin(), all.end()).size()); // no line twice
    EXPECT_EQ(all.filter(QStringLiteral("OTHERWISE")).size(), 1);
    EXPECT_TRUE(all.back().startsWith(QStringLiteral("OTHERWISE")));
    const RowMatrix rows = d.x();
    for (int i = 0; i < 200; ++i) {
        const QStringList why = m->decidingRules(rows.row(i).data());
        ASSERT_FALSE(why.isEmpty());
        const QString winner = m->classes()[m->predict(rows.row(i).data()).cls];
        for (const QString& line : why) {
            EXPECT_TRUE(all.contains(line)) << line.toStdString();
            EXPECT_TRUE(line.contains(QStringLiteral("THEN %1 [").arg(winner)) ||
                        line.startsWith(QStringLiteral("OTHERWISE %1 [").arg(winner)))
                << line.toStdString();
        }
    }
}
