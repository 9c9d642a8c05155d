#include "learning/compiledrules.h"

#include <algorithm>
#include <array>
#include <map>
#include <tuple>

namespace ts::learn {

namespace {
constexpr size_t kStackWords = 256; ///< condition bits kept on the stack (16,384 conditions)
}

CompiledRules::CompiledRules(const std::vector<RuleSet>& trials, int classCount) : m_classes(classCount)
{
    // Number the distinct conditions; the float value is compared bit for bit as the rules hold it.
    std::map<std::tuple<int, int, float>, uint32_t> index;
    auto bitOf = [&](const Condition& c) {
        const auto key = std::make_tuple(c.attribute, static_cast<int>(c.op), c.value);
        const auto it = index.find(key);
        if (it != index.end())
            return it->second;
        const auto k = static_cast<uint32_t>(m_conditions.size());
        index.emplace(key, k);
        m_conditions.push_back(c);
        return k;
    };
    m_trialStart.push_back(0);
    for (const RuleSet& t : trials) {
        for (const Rule& r : t.rules()) {
            std::vector<uint32_t> bits;
            for (const Condition& c : r.conditions)
                bits.push_back(bitOf(c));
            std::sort(bits.begin(), bits.end());
            CompiledRule cr;
            cr.cls = r.cls;
            cr.confidence = r.confidence;
            cr.partStart = static_cast<uint32_t>(m_word.size());
            for (uint32_t b : bits) {
                const auto word = static_cast<uint16_t>(b / 64);
                const uint64_t mask = uint64_t{1} << (b % 64);
                if (m_word.size() > cr.partStart && m_word.back() == word)
                    m_mask.back() |= mask;
                else {
                    m_word.push_back(word);
                    m_mask.push_back(mask);
                }
            }
            cr.partEnd = static_cast<uint32_t>(m_word.size());
            m_rules.push_back(cr);
        }
        m_trialStart.push_back(m_rules.size());
        m_trials.push_back({t.defaultClass(), t.defaultConfidence()});
    }
    m_words = (m_conditions.size() + 63) / 64;
}

void CompiledRules::evaluate(const float* row, uint64_t* bits) const
{
    std::fill(bits, bits + m_words, 0);
    for (size_t k = 0; k < m_conditions.size(); ++k)
        if (m_conditions[k].holds(row))
            bits[k / 64] |= uint64_t{1} << (k % 64);
}

void CompiledRules::tally(const float* row, double* votes) const
{
    std::array<uint64_t, kStackWords> onStack;
    std::vector<uint64_t> onHeap;
    uint64_t* bits = onStack.data();
    if (m_words > kStackWords) {
        onHeap.resize(m_words);
        bits = onHeap.data();
    }
    evaluate(row, bits);
    const size_t trials = m_trials.size();
    for (size_t t = 0; t < trials; ++t) {
        std::array<double, kMaxClasses> sum{};
        std::array<int, kMaxClasses> count{};
        bool any = false;
        for (size_t r = m_trialStart[t]; r < m_trialStart[t + 1]; ++r) {
            const CompiledRule& rule = m_rules[r];
            bool fires = true;
            for (uint32_t p = rule.partStart; p < rule.partEnd && fires; ++p)
                fires = (m_mask[p] & ~bits[m_word[p]]) == 0;
            if (!fires)
                continue;
            any = true;
            sum[static_cast<size_t>(rule.cls)] += rule.confidence;
            ++count[static_cast<size_t>(rule.cls)];
        }
        int cls = m_trials[t].defaultClass;
        double confidence = m_trials[t].defaultConfidence;
        if (any) {
            double best = -1;
            for (int c = 0; c < m_classes && c < kMaxClasses; ++c)
                if (count[static_cast<size_t>(c)] > 0) {
                    const double mean = sum[static_cast<size_t>(c)] / count[static_cast<size_t>(c)];
                    if (mean > best) {
                        best = mean;
                        cls = c;
                    }
                }
            confidence = best;
        }
        if (trials == 1) {
            for (int c = 0; c < m_classes; ++c)
                votes[c] = c == cls ? confidence : (1 - confidence) / (m_classes - 1);
        } else {
            votes[cls] += confidence;
        }
    }
}

} // namespace ts::learn
