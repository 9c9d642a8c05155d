#include "core/learning/rulecoverage.h"

#include <algorithm>
#include <bit>

namespace ts::learn::detail {

std::vector<size_t> keepByClass(const std::vector<Rule>& candidates,
                                const std::vector<std::vector<uint64_t>>& coverage, const CaseBits& bits,
                                int classes)
{
    std::vector<size_t> order(candidates.size());
    for (size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) {
        const Rule& a = candidates[x];
        const Rule& b = candidates[y];
        return a.confidence != b.confidence ? a.confidence > b.confidence : a.covered > b.covered;
    });
    const size_t W = bits.words();
    std::vector<std::vector<uint64_t>> coveredByClass(static_cast<size_t>(classes),
                                                      std::vector<uint64_t>(W, 0));
    std::vector<uint64_t> fresh(W);
    std::vector<size_t> kept;
    for (size_t idx : order) {
        const Rule& r = candidates[idx];
        std::vector<uint64_t>& mine = coveredByClass[static_cast<size_t>(r.cls)];
        for (size_t x = 0; x < W; ++x)
            fresh[x] = coverage[idx][x] & ~mine[x];
        double n = 0, tp = 0;
        bits.sum(fresh.data(), r.cls, n, tp);
        if (tp <= n - tp)
            continue;
        for (size_t x = 0; x < W; ++x)
            mine[x] |= coverage[idx][x];
        kept.push_back(idx);
    }
    return kept;
}

Eigen::VectorXd uncoveredWeights(const std::vector<const std::vector<uint64_t>*>& covers,
                                 const std::vector<int>& active, const Dataset& data,
                                 const Eigen::VectorXd& weights, const Eigen::VectorXd& prior)
{
    std::vector<uint64_t> coveredAny((active.size() + 63) / 64, 0);
    for (const std::vector<uint64_t>* c : covers)
        for (size_t x = 0; x < coveredAny.size(); ++x)
            coveredAny[x] |= (*c)[x];
    Eigen::VectorXd rest = Eigen::VectorXd::Zero(data.classCount());
    for (size_t k = 0; k < active.size(); ++k)
        if (!(coveredAny[k / 64] >> (k % 64) & 1))
            rest(data.cls(active[k])) += weights(active[k]);
    if (rest.sum() <= 0)
        rest = prior;
    return rest;
}

std::vector<Vote> coverageVotes(const std::vector<Rule>& rules,
                                const std::vector<const std::vector<uint64_t>*>& covers, size_t activeCount,
                                int classes, int defaultClass, double defaultConfidence)
{
    const auto C = static_cast<size_t>(classes);
    std::vector<double> sum(activeCount * C, 0.0);
    std::vector<int> count(activeCount * C, 0);
    for (size_t r = 0; r < rules.size(); ++r) {
        const std::vector<uint64_t>& cov = *covers[r];
        const Rule& rule = rules[r];
        for (size_t x = 0; x < cov.size(); ++x) {
            uint64_t b = cov[x];
            while (b) {
                const size_t k = x * 64 + static_cast<size_t>(std::countr_zero(b));
                b &= b - 1;
                sum[k * C + static_cast<size_t>(rule.cls)] += rule.confidence;
                ++count[k * C + static_cast<size_t>(rule.cls)];
            }
        }
    }
    std::vector<Vote> votes(activeCount);
    for (size_t k = 0; k < activeCount; ++k)
        votes[k] = meanVote(&sum[k * C], &count[k * C], classes, defaultClass, defaultConfidence);
    return votes;
}

} // namespace ts::learn::detail
