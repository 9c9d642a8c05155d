#pragma once
// CaseBits: a rule set's training cases as bit sets, so that a rule's coverage is a few word operations per
// condition (rule simplification, rulesimplify.cpp). Internal to the learner.
//
// Guarantees: holds(c) is exactly the cases condition c holds for (an unknown value satisfies none), made
// once per condition and kept while the object lives (references stay valid); sum() and sumFailingOnly()
// are the weights of the cases they name, counted by popcount when the weights take few values (exact for
// such weights: a count times the weight), as integers on bit planes when every weight is a whole multiple
// of its class's unit (exact up to the one multiplication by the unit), else added case by case.

#include "core/learning/dataset.h"
#include "core/learning/rowsets.h"
#include "core/learning/ruleset.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace ts::learn::detail {

/// The training cases as bit sets, so a rule's coverage is a few word operations per condition.
class CaseBits
{
public:
    /// `shared`, when given and every row of data is a case, supplies the conditions' sets (made once for
    /// every rule set on the same rows) instead of making them here.
    CaseBits(const Dataset& data, const std::vector<int>& active, const Eigen::VectorXd& w,
             const RowSets* shared = nullptr)
        : m_data(data), m_active(active), m_words((active.size() + 63) / 64), m_all(m_words, ~uint64_t{0}),
          m_shared(shared && shared->rows() == active.size() &&
                           active.size() == static_cast<size_t>(data.size())
                       ? shared
                       : nullptr)
    {
        if (active.size() % 64)
            m_all.back() = (uint64_t{1} << (active.size() % 64)) - 1;
        for (size_t k = 0; k < active.size(); ++k) {
            m_weight.push_back(w(active[k]));
            m_cls.push_back(data.cls(active[k]));
        }
        groupByWeight();
        if (m_groups.empty())
            planeByMultiple();
        if (m_shared)
            return;
        // Discrete attributes: one set per value, made once.
        for (int a = 0; a < data.attributeCount(); ++a) {
            const Attribute& attr = data.attributes()[static_cast<size_t>(a)];
            m_valueSets.emplace_back();
            if (!attr.isDiscrete())
                continue;
            auto& sets = m_valueSets.back();
            sets.assign(static_cast<size_t>(attr.values.size()), std::vector<uint64_t>(m_words, 0));
            const float* col = data.x().col(a).data();
            for (size_t k = 0; k < active.size(); ++k) {
                const float v = col[active[k]];
                if (v >= 0 && v < static_cast<float>(sets.size()))
                    sets[static_cast<size_t>(v)][k / 64] |= uint64_t{1} << (k % 64);
            }
        }
    }
    size_t words() const { return m_words; }
    /// Every case (no bits past the last case).
    const std::vector<uint64_t>& all() const { return m_all; }

    /// The cases a condition holds for. A threshold's set is made once and kept: the paths of a tree
    /// share most of their conditions, and scanning the cases for each was most of simplification's time.
    const std::vector<uint64_t>& holds(const Condition& c) const
    {
        if (m_shared)
            return m_shared->holds(c);
        if (c.op == Condition::Op::Equal) {
            const auto& sets = m_valueSets[static_cast<size_t>(c.attribute)];
            const int v = static_cast<int>(c.value);
            if (v >= 0 && v < static_cast<int>(sets.size()))
                return sets[static_cast<size_t>(v)];
        }
        uint32_t bits = 0;
        std::memcpy(&bits, &c.value, sizeof bits);
        const uint64_t key =
            (static_cast<uint64_t>(c.attribute) << 34) | (static_cast<uint64_t>(c.op) << 32) | bits;
        auto [it, made] = m_conditionSets.try_emplace(key);
        if (!made)
            return it->second;
        std::vector<uint64_t>& set = it->second;
        set.assign(m_words, 0);
        switch (c.op) { // an unknown value (NaN) compares false: it satisfies no condition
        case Condition::Op::Equal:
            fill(set, c.attribute, [v = c.value](float x) { return x == v; });
            break;
        case Condition::Op::AtMost:
            fill(set, c.attribute, [v = c.value](float x) { return x <= v; });
            break;
        case Condition::Op::Above:
            fill(set, c.attribute, [v = c.value](float x) { return x > v; });
            break;
        }
        return set;
    }

    template <typename Test> void fill(std::vector<uint64_t>& set, int attribute, Test test) const
    {
        const float* col = m_data.x().col(attribute).data();
        const size_t n = m_active.size();
        const bool everyCase = n == static_cast<size_t>(m_data.size()); // then case k is row k
        for (size_t word = 0; word < m_words; ++word) {
            uint64_t bits = 0;
            const size_t from = word * 64, to = std::min(n, from + 64);
            for (size_t k = from; k < to; ++k)
                bits |= uint64_t{test(col[everyCase ? k : static_cast<size_t>(m_active[k])])} << (k - from);
            set[word] = bits;
        }
    }

    /// sum() of the cases in both `before` and `after` but not in `set`, without storing that set.
    void sumFailingOnly(const uint64_t* before, const uint64_t* after, const uint64_t* set, int cls,
                        double& n, double& correct) const
    {
        if (!m_groups.empty()) {
            sumGrouped([&](size_t i) { return before[i] & after[i] & ~set[i]; }, cls, n, correct);
            return;
        }
        if (!m_planes.empty()) {
            sumPlanes([&](size_t i) { return before[i] & after[i] & ~set[i]; }, cls, n, correct);
            return;
        }
        sumEach([&](size_t i) { return before[i] & after[i] & ~set[i]; }, cls, n, correct);
    }

    /// Weight of the set cases, and of those in class cls.
    void sum(const uint64_t* bits, int cls, double& n, double& correct) const
    {
        if (!m_groups.empty()) {
            sumGrouped([&](size_t i) { return bits[i]; }, cls, n, correct);
            return;
        }
        if (!m_planes.empty()) {
            sumPlanes([&](size_t i) { return bits[i]; }, cls, n, correct);
            return;
        }
        sumEach([&](size_t i) { return bits[i]; }, cls, n, correct);
    }

private:
    /// Case by case, in case order. Not inlined: inside a caller as large as rule simplification the
    /// two running sums were kept in memory, and each addition waited on a store and a reload.
    template <typename Word>
    [[gnu::noinline]] void sumEach(Word word, int cls, double& n, double& correct) const
    {
        double all = 0, right = 0;
        const double* weight = m_weight.data();
        const int* classOf = m_cls.data();
        for (size_t i = 0; i < m_words; ++i) {
            uint64_t b = word(i);
            while (b) {
                const size_t k = i * 64 + static_cast<size_t>(std::countr_zero(b));
                b &= b - 1;
                all += weight[k];
                right += classOf[k] == cls ? weight[k] : 0.0;
            }
        }
        n = all;
        correct = right;
    }

    /// Cases of few distinct weights (a first trial: counts after compacting, an activity's examples
    /// weighted up) are summed by counting: per group of one weight and class, a popcount per word.
    static constexpr size_t kMaxGroups = 8;
    void groupByWeight()
    {
        std::vector<std::pair<double, int>> kinds;
        std::vector<uint8_t> group(m_weight.size());
        for (size_t k = 0; k < m_weight.size(); ++k) {
            const std::pair<double, int> kind{m_weight[k], m_cls[k]};
            const auto at = std::find(kinds.begin(), kinds.end(), kind);
            if (at == kinds.end() && kinds.size() == kMaxGroups)
                return; // too many: summed case by case
            group[k] = static_cast<uint8_t>(at - kinds.begin());
            if (at == kinds.end())
                kinds.push_back(kind);
        }
        m_groups = std::move(kinds);
        m_groupBits.assign(m_words * m_groups.size(), 0);
        for (size_t k = 0; k < m_weight.size(); ++k)
            m_groupBits[(k / 64) * m_groups.size() + group[k]] |= uint64_t{1} << (k % 64);
    }
    template <typename Word> void sumGrouped(Word word, int cls, double& n, double& correct) const
    {
        const size_t G = m_groups.size();
        std::array<uint64_t, kMaxGroups> count{};
        const uint64_t* g = m_groupBits.data();
        for (size_t i = 0; i < m_words; ++i, g += G) {
            const uint64_t b = word(i);
            if (!b)
                continue;
            for (size_t x = 0; x < G; ++x)
                count[x] += static_cast<uint64_t>(std::popcount(b & g[x]));
        }
        n = correct = 0;
        for (size_t x = 0; x < G; ++x) {
            const double sum = static_cast<double>(count[x]) * m_groups[x].first;
            n += sum;
            if (m_groups[x].second == cls)
                correct += sum;
        }
    }

    /// Cases whose weights are whole multiples of one unit per class (the counts of compacted cases, an
    /// activity's examples weighted up) are summed as integers: per class, the multiples' binary digits are
    /// bit planes, so a word's sum is a popcount per plane (or, for a sparse word, the multiples of its
    /// cases). Integer sums do not depend on the order of adding; the class's unit multiplies them once.
    static constexpr int kMaxPlanes = 24;
    void planeByMultiple()
    {
        if (m_weight.empty())
            return;
        int classes = 0;
        for (int c : m_cls)
            classes = std::max(classes, c + 1);
        std::vector<double> unit(static_cast<size_t>(classes), 0.0);
        for (size_t k = 0; k < m_weight.size(); ++k) {
            double& u = unit[static_cast<size_t>(m_cls[k])];
            if (!(m_weight[k] > 0))
                return;
            if (u == 0 || m_weight[k] < u)
                u = m_weight[k];
        }
        m_multiple.resize(m_weight.size());
        std::vector<uint32_t> most(static_cast<size_t>(classes), 0);
        for (size_t k = 0; k < m_weight.size(); ++k) {
            const double u = unit[static_cast<size_t>(m_cls[k])];
            const double m = std::round(m_weight[k] / u);
            if (m >= double(1u << kMaxPlanes) || m * u != m_weight[k]) {
                m_multiple.clear();
                return; // not whole multiples: summed case by case
            }
            m_multiple[k] = static_cast<uint32_t>(m);
            most[static_cast<size_t>(m_cls[k])] =
                std::max(most[static_cast<size_t>(m_cls[k])], m_multiple[k]);
        }
        m_unit = std::move(unit);
        for (int c = 0; c < classes; ++c) {
            m_planeStart.push_back(static_cast<int>(m_planeCount));
            m_planeCount += static_cast<size_t>(std::bit_width(most[static_cast<size_t>(c)]));
        }
        m_planeStart.push_back(static_cast<int>(m_planeCount));
        m_planes.assign(m_words * m_planeCount, 0);
        for (size_t k = 0; k < m_weight.size(); ++k) {
            uint64_t* at =
                m_planes.data() + (k / 64) * m_planeCount + m_planeStart[static_cast<size_t>(m_cls[k])];
            for (uint32_t m = m_multiple[k], b = 0; m; m >>= 1, ++b)
                if (m & 1)
                    at[b] |= uint64_t{1} << (k % 64);
        }
    }
    template <typename Word> void sumPlanes(Word word, int cls, double& n, double& correct) const
    {
        const size_t classes = m_unit.size();
        std::array<uint64_t, kMaxClasses> total{};
        const uint64_t* p = m_planes.data();
        for (size_t i = 0; i < m_words; ++i, p += m_planeCount) {
            uint64_t b = word(i);
            if (!b)
                continue;
            if (static_cast<size_t>(std::popcount(b)) * 2 < m_planeCount) {
                while (b) {
                    const size_t k = i * 64 + static_cast<size_t>(std::countr_zero(b));
                    b &= b - 1;
                    total[static_cast<size_t>(m_cls[k])] += m_multiple[k];
                }
                continue;
            }
            for (size_t c = 0; c < classes; ++c)
                for (int x = m_planeStart[c]; x < m_planeStart[c + 1]; ++x)
                    total[c] += static_cast<uint64_t>(std::popcount(b & p[x])) << (x - m_planeStart[c]);
        }
        n = correct = 0;
        for (size_t c = 0; c < classes; ++c) {
            const double sum = static_cast<double>(total[c]) * m_unit[c];
            n += sum;
            if (static_cast<int>(c) == cls)
                correct = sum;
        }
    }

    const Dataset& m_data;
    const std::vector<int>& m_active;
    size_t m_words;
    std::vector<uint64_t> m_all;
    const RowSets* m_shared;
    std::vector<double> m_weight;
    std::vector<int> m_cls;
    std::vector<std::vector<std::vector<uint64_t>>> m_valueSets;
    std::vector<std::pair<double, int>> m_groups; ///< (weight, class) of each group, when few
    std::vector<uint64_t> m_groupBits;            ///< per word, one mask per group
    std::vector<double> m_unit;                   ///< per class: the unit its weights are multiples of
    std::vector<uint32_t> m_multiple;             ///< per case: its weight in its class's units
    std::vector<int> m_planeStart;                ///< per class: its first plane (and one past the last)
    size_t m_planeCount = 0;
    std::vector<uint64_t> m_planes; ///< per word, every class's planes
    mutable std::unordered_map<uint64_t, std::vector<uint64_t>>
        m_conditionSets; ///< node-based: references stay
};

} // namespace ts::learn::detail
