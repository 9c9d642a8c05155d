#include "core/learning/compiledrules.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <map>

namespace ts::learn {

namespace {
constexpr size_t kMaxWords = size_t{1} << 19; ///< bit sets of at most 4 MB; larger models test each rule

/// Whether condition c holds in part p of an attribute whose condition values are `values`.
bool holdsInPart(const Condition& c, const std::vector<float>& values, size_t p)
{
    const size_t n = values.size();
    if (p == 2 * n + 1)
        return false; // unknown
    const size_t j =
        static_cast<size_t>(std::lower_bound(values.begin(), values.end(), c.value) - values.begin());
    const size_t i = p / 2;
    const bool point = p % 2 == 1;
    switch (c.op) {
    case Condition::Op::Equal:
        return point && i == j;
    case Condition::Op::AtMost:
        return j >= i;
    case Condition::Op::Above:
        return j < i;
    }
    return false;
}

size_t partOf(const std::vector<float>& values, float v)
{
    const size_t n = values.size();
    if (isMissing(v))
        return 2 * n + 1;
    const size_t i = static_cast<size_t>(std::lower_bound(values.begin(), values.end(), v) - values.begin());
    return i < n && values[i] == v ? 2 * i + 1 : 2 * i;
}
} // namespace

CompiledRules::CompiledRules(const std::vector<RuleSet>& trials, int classCount) : m_classes(classCount)
{
    for (const RuleSet& t : trials) {
        TrialInfo info;
        info.begin = m_rules.size();
        for (const Rule& r : t.rules()) {
            m_rules.push_back({r.cls, r.confidence});
            m_conditions.push_back(r.conditions);
        }
        info.end = m_rules.size();
        info.defaultClass = t.defaultClass();
        info.defaultConfidence = t.defaultConfidence();
        m_trials.push_back(info);
    }

    // Per attribute, the values its conditions test; a condition on NaN never holds (its rule never fires).
    std::map<int, std::vector<float>> values;
    std::vector<size_t> dead;
    for (size_t r = 0; r < m_conditions.size(); ++r)
        for (const Condition& c : m_conditions[r]) {
            if (std::isnan(c.value))
                dead.push_back(r);
            else
                values[c.attribute].push_back(c.value);
        }
    m_ruleWords = (m_rules.size() + 63) / 64;
    size_t words = m_ruleWords; // the first bit set: rules that never fire
    for (auto& [a, v] : values) {
        std::sort(v.begin(), v.end());
        v.erase(std::unique(v.begin(), v.end()), v.end());
        words += (2 * v.size() + 2) * m_ruleWords;
    }
    if (words > kMaxWords)
        return;
    m_bitSets = true;
    m_ruledOut.assign(words, 0);
    for (size_t r : dead)
        m_ruledOut[r / 64] |= uint64_t{1} << (r % 64);
    size_t offset = m_ruleWords;
    std::map<int, size_t> indexOf;
    for (auto& [a, v] : values) {
        indexOf[a] = m_parts.size();
        m_parts.push_back({a, std::move(v), offset});
        offset += (2 * m_parts.back().values.size() + 2) * m_ruleWords;
    }
    for (size_t r = 0; r < m_conditions.size(); ++r)
        for (const Condition& c : m_conditions[r]) {
            if (std::isnan(c.value))
                continue;
            const AttributeParts& ap = m_parts[indexOf[c.attribute]];
            for (size_t p = 0; p < 2 * ap.values.size() + 2; ++p)
                if (!holdsInPart(c, ap.values, p))
                    m_ruledOut[ap.offset + p * m_ruleWords + r / 64] |= uint64_t{1} << (r % 64);
        }
}

template <typename Fires> void CompiledRules::vote(const Fires& fires, double* votes) const
{
    const size_t trials = m_trials.size();
    for (size_t t = 0; t < trials; ++t) {
        const TrialInfo& info = m_trials[t];
        std::array<double, kMaxClasses> sum;
        std::array<int, kMaxClasses> count;
        std::fill_n(sum.begin(), m_classes, 0.0);
        std::fill_n(count.begin(), m_classes, 0);
        bool any = false;
        fires(info.begin, info.end, [&](size_t r) {
            any = true;
            sum[static_cast<size_t>(m_rules[r].cls)] += m_rules[r].confidence;
            ++count[static_cast<size_t>(m_rules[r].cls)];
        });
        const Vote v = any ? meanVote(sum.data(), count.data(), std::min(m_classes, kMaxClasses),
                                      info.defaultClass, info.defaultConfidence)
                           : Vote{info.defaultClass, info.defaultConfidence, true};
        const int cls = v.cls;
        const double confidence = v.confidence;
        if (trials == 1) {
            for (int c = 0; c < m_classes; ++c)
                votes[c] = c == cls ? confidence : (1 - confidence) / (m_classes - 1);
        } else {
            votes[cls] += confidence;
        }
    }
}

void CompiledRules::tally(const float* row, double* votes) const
{
    if (!m_bitSets) {
        tallyByRules(row, votes);
        return;
    }
    constexpr size_t kStackWords = 512; // 32,768 rules
    std::array<uint64_t, kStackWords> onStack;
    std::vector<uint64_t> onHeap;
    uint64_t* out = onStack.data();
    if (m_ruleWords > kStackWords) {
        onHeap.resize(m_ruleWords);
        out = onHeap.data();
    }
    std::copy_n(m_ruledOut.begin(), m_ruleWords, out);
    for (const AttributeParts& ap : m_parts) {
        const uint64_t* set =
            m_ruledOut.data() + ap.offset + partOf(ap.values, row[ap.attribute]) * m_ruleWords;
        for (size_t x = 0; x < m_ruleWords; ++x)
            out[x] |= set[x];
    }
    vote(
        [&](size_t begin, size_t end, const auto& fire) {
            for (size_t x = begin / 64; x * 64 < end; ++x) {
                uint64_t b = ~out[x];
                if (x * 64 < begin)
                    b &= ~uint64_t{0} << (begin % 64);
                if ((x + 1) * 64 > end && end % 64)
                    b &= (uint64_t{1} << (end % 64)) - 1;
                while (b) {
                    fire(x * 64 + static_cast<size_t>(std::countr_zero(b)));
                    b &= b - 1;
                }
            }
        },
        votes);
}

void CompiledRules::tallyByRules(const float* row, double* votes) const
{
    vote(
        [&](size_t begin, size_t end, const auto& fire) {
            for (size_t r = begin; r < end; ++r) {
                bool fires = true;
                for (const Condition& c : m_conditions[r])
                    fires = fires && c.holds(row);
                if (fires)
                    fire(r);
            }
        },
        votes);
}

} // namespace ts::learn
