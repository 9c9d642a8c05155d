// RuleSet::fromTree, the rule learning itself: a tree's paths simplified (rulesimplify.h), repeats dropped,
// the rules kept per class and the default chosen from their coverage (rulecoverage.h), optionally the set
// pruned as a whole (globalprune.h); and classify(), the one vote (meanVote). Words and JSON: ruletext.cpp.
#include "core/learning/ruleset.h"

#include "core/learning/casebits.h"
#include "core/learning/globalprune.h"
#include "core/learning/rulecoverage.h"
#include "core/learning/rulesimplify.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <unordered_map>

namespace ts::learn {

using detail::CaseBits;

namespace {

bool sameConditions(const Rule& a, const Rule& b)
{
    if (a.cls != b.cls || a.conditions.size() != b.conditions.size())
        return false;
    for (size_t i = 0; i < a.conditions.size(); ++i) {
        const Condition& x = a.conditions[i];
        const Condition& y = b.conditions[i];
        if (x.attribute != y.attribute || x.op != y.op || x.value != y.value)
            return false;
    }
    return true;
}

size_t ruleHash(const Rule& r)
{
    size_t h = std::hash<int>{}(r.cls);
    for (const Condition& c : r.conditions) {
        h = h * 1000003u ^ std::hash<int>{}(c.attribute);
        h = h * 1000003u ^ std::hash<int>{}(static_cast<int>(c.op));
        h = h * 1000003u ^ std::hash<float>{}(c.value);
    }
    return h;
}

} // namespace

RuleSet RuleSet::fromTree(const DecisionTree& tree, const Dataset& data, const RowMatrix& rows,
                          const Eigen::VectorXd& weights, double cf, std::vector<Vote>* trainingVotes,
                          bool globalPruning, int budget, const detail::RowSets* shared)
{
    RuleSet set;
    set.m_classes = data.classCount();
    std::vector<int> active;
    double total = 0;
    Eigen::VectorXd prior = Eigen::VectorXd::Zero(data.classCount());
    for (int i = 0; i < data.size(); ++i)
        if (weights(i) > 0) {
            active.push_back(i);
            total += weights(i);
            prior(data.cls(i)) += weights(i);
        }
    if (total > 0)
        prior /= total;

    // Simplify each path; keep rules that beat their class's prior and are not repeats.
    std::vector<Rule> candidates;
    std::vector<std::vector<uint64_t>> coverage;
    const CaseBits bits(data, active, weights, shared);
    std::unordered_multimap<size_t, size_t> seen; // rule hash -> index in candidates
    for (const detail::Path& p : detail::treePaths(tree)) {
        std::vector<uint64_t> cover;
        Rule r = detail::simplify(p, bits, cf, cover);
        if (r.covered <= 0 || r.confidence <= prior(r.cls))
            continue;
        // Repeats (same class, same conditions in the same order) are found through a hash of the rule.
        const size_t h = ruleHash(r);
        bool repeat = false;
        const auto [from, to] = seen.equal_range(h);
        for (auto it = from; it != to && !repeat; ++it)
            repeat = sameConditions(candidates[it->second], r);
        if (!repeat) {
            seen.emplace(h, candidates.size());
            candidates.push_back(std::move(r));
            coverage.push_back(std::move(cover));
        }
    }

    const int C = data.classCount();
    std::vector<size_t> keptIndex = detail::keepByClass(candidates, coverage, bits, C);
    for (size_t idx : keptIndex)
        set.m_rules.push_back(candidates[idx]);
    auto keptCoverage = [&] {
        std::vector<const std::vector<uint64_t>*> cov;
        for (size_t idx : keptIndex)
            cov.push_back(&coverage[idx]);
        return cov;
    };
    auto argmax = [](const Eigen::VectorXd& v) {
        Eigen::Index d = 0;
        v.maxCoeff(&d);
        return static_cast<int>(d);
    };
    if (globalPruning && !set.m_rules.empty()) {
        PruneCases cases;
        cases.classes = C;
        for (int i : active) {
            cases.weight.push_back(weights(i));
            cases.cls.push_back(data.cls(i));
        }
        const int defaultBefore =
            argmax(detail::uncoveredWeights(keptCoverage(), active, data, weights, prior));
        const std::vector<size_t> keep =
            globalPrune(set.m_rules, keptCoverage(), cases, defaultBefore, cf, budget);
        std::vector<Rule> rulesLeft;
        std::vector<size_t> indexLeft;
        for (size_t r : keep) {
            rulesLeft.push_back(set.m_rules[r]);
            indexLeft.push_back(keptIndex[r]);
        }
        set.m_rules = std::move(rulesLeft);
        keptIndex = std::move(indexLeft);
    }
    // The default class: the commonest among the cases no rule covers (else the commonest overall).
    const Eigen::VectorXd rest = detail::uncoveredWeights(keptCoverage(), active, data, weights, prior);
    const int def = argmax(rest);
    set.m_default = def;
    set.m_defaultConfidence = (rest(def) + 1) / (rest.sum() + 2);

    if (trainingVotes) {
        // Every training case's vote from the kept rules' coverage, without testing each rule on it.
        const std::vector<Vote> votes = detail::coverageVotes(set.m_rules, keptCoverage(), active.size(), C,
                                                              set.m_default, set.m_defaultConfidence);
        trainingVotes->assign(static_cast<size_t>(data.size()), Vote{});
        std::vector<char> done(static_cast<size_t>(data.size()), 0);
        for (size_t k = 0; k < active.size(); ++k) {
            (*trainingVotes)[static_cast<size_t>(active[k])] = votes[k];
            done[static_cast<size_t>(active[k])] = 1;
        }
        for (int i = 0; i < data.size(); ++i)
            if (!done[static_cast<size_t>(i)])
                (*trainingVotes)[static_cast<size_t>(i)] = set.classify(rows.row(i).data());
    }
    if (set.m_rules.empty() && total > 0) {
        set.m_default = def;
        set.m_defaultConfidence = (prior(def) * total + 1) / (total + 2);
    }
    return set;
}

Vote RuleSet::classify(const float* row, std::vector<int>* fired) const
{
    std::array<double, kMaxClasses> sum{};
    std::array<int, kMaxClasses> count{};
    bool any = false;
    for (size_t r = 0; r < m_rules.size(); ++r) {
        const Rule& rule = m_rules[r];
        if (!rule.fires(row))
            continue;
        any = true;
        sum[static_cast<size_t>(rule.cls)] += rule.confidence;
        ++count[static_cast<size_t>(rule.cls)];
        if (fired)
            fired->push_back(static_cast<int>(r));
    }
    if (!any)
        return {m_default, m_defaultConfidence, true};
    return meanVote(sum.data(), count.data(), std::min(m_classes, kMaxClasses), m_default,
                    m_defaultConfidence);
}

} // namespace ts::learn
