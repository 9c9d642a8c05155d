#include "core/learning/globalprune.h"

#include "core/learning/pessimistic.h"

#include <algorithm>
#include <bit>
#include <numeric>

namespace ts::learn {

namespace {

/// Per case, the kept rules' votes: sum of confidences and count per class.
class Tally
{
public:
    Tally(size_t cases, int classes)
        : m_c(static_cast<size_t>(classes)), m_sum(cases * m_c, 0.0), m_count(cases * m_c, 0)
    {
    }

    void add(size_t k, const Rule& r, int sign)
    {
        m_sum[k * m_c + static_cast<size_t>(r.cls)] += sign * r.confidence;
        m_count[k * m_c + static_cast<size_t>(r.cls)] += sign;
    }
    /// The class the kept rules give case k (defaultClass when none fires); `without` leaves one rule out.
    int decision(size_t k, int defaultClass, const Rule* without = nullptr) const
    {
        int best = -1;
        double bestMean = -1;
        for (size_t c = 0; c < m_c; ++c) {
            double s = m_sum[k * m_c + c];
            int n = m_count[k * m_c + c];
            if (without && static_cast<size_t>(without->cls) == c) {
                s -= without->confidence;
                --n;
            }
            if (n > 0 && s / n > bestMean) {
                bestMean = s / n;
                best = static_cast<int>(c);
            }
        }
        return best < 0 ? defaultClass : best;
    }

private:
    size_t m_c;
    std::vector<double> m_sum;
    std::vector<int> m_count;
};

template <typename F> void forEachCase(const std::vector<uint64_t>& bits, size_t cases, F f)
{
    for (size_t x = 0; x < bits.size(); ++x) {
        uint64_t b = bits[x];
        while (b) {
            const size_t k = x * 64 + static_cast<size_t>(std::countr_zero(b));
            b &= b - 1;
            if (k < cases)
                f(k);
        }
    }
}

double charge(const Rule& r, double cf)
{
    return extraErrors(r.covered, r.covered - r.correct, cf);
}

} // namespace

std::vector<size_t> globalPrune(const std::vector<Rule>& rules,
                                const std::vector<const std::vector<uint64_t>*>& coverage,
                                const PruneCases& cases, int defaultClass, double cf, int budget)
{
    const size_t n = cases.weight.size();
    Tally tally(n, cases.classes);
    std::vector<char> kept(rules.size(), 1);
    for (size_t r = 0; r < rules.size(); ++r)
        forEachCase(*coverage[r], n, [&](size_t k) { tally.add(k, rules[r], 1); });

    // Weakest first: the rules that cover the least weight.
    std::vector<size_t> order(rules.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return rules[a].correct < rules[b].correct; });
    bool dropped = true;
    while (dropped) {
        dropped = false;
        for (size_t r : order) {
            // A rule of the default class is what "Why?" shows for it: kept (the budget still bounds them).
            if (!kept[r] || rules[r].cls == defaultClass)
                continue;
            // Change in training errors if r goes, against the charge r carries.
            double delta = 0;
            forEachCase(*coverage[r], n, [&](size_t k) {
                const int truth = cases.cls[k];
                const bool before = tally.decision(k, defaultClass) != truth;
                const bool after = tally.decision(k, defaultClass, &rules[r]) != truth;
                delta += (static_cast<int>(after) - static_cast<int>(before)) * cases.weight[k];
            });
            if (delta <= charge(rules[r], cf) + 1e-9) {
                kept[r] = 0;
                dropped = true;
                forEachCase(*coverage[r], n, [&](size_t k) { tally.add(k, rules[r], -1); });
            }
        }
    }
    std::vector<size_t> out;
    for (size_t r = 0; r < rules.size(); ++r)
        if (kept[r])
            out.push_back(r);
    if (budget > 0 && static_cast<int>(out.size()) > budget) {
        // Over the budget: keep the rules that are right about the most weight.
        std::stable_sort(out.begin(), out.end(), [&](size_t a, size_t b) {
            return rules[a].correct - (rules[a].covered - rules[a].correct) >
                   rules[b].correct - (rules[b].covered - rules[b].correct);
        });
        out.resize(static_cast<size_t>(budget));
        std::sort(out.begin(), out.end());
    }
    return out;
}

} // namespace ts::learn
