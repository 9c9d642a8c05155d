#pragma once
// CompiledRules: a boosted model's rule sets flattened for fast classification (the recogniser's hot
// path). Every distinct condition of every trial (attribute, test, value) becomes one bit; a live
// vector is tested against each condition once, and a rule fires when all of its bits are set, a few
// word operations. The votes are exactly those of RuleSet::classify trial by trial (rules are tallied
// in the same order, so even the rounding is the same); nothing is allocated per vector.

#include "learning/ruleset.h"

#include <cstdint>
#include <vector>

namespace ts::learn {

class CompiledRules
{
public:
    CompiledRules() = default;
    CompiledRules(const std::vector<RuleSet>& trials, int classCount);

    bool empty() const { return m_trialStart.size() < 2; }
    int conditionCount() const { return static_cast<int>(m_conditions.size()); }

    /// Adds each trial's vote to votes[class] (one trial: its confidence for the winner, the rest
    /// shared among the others), as BoostedModel does with the rule sets themselves.
    void tally(const float* row, double* votes) const;

private:
    /// One rule: its bits as (word, mask) pairs at [partStart, partEnd) of m_word / m_mask.
    struct CompiledRule
    {
        uint32_t partStart = 0, partEnd = 0;
        int cls = 0;
        double confidence = 0;
    };
    struct TrialInfo
    {
        int defaultClass = 0;
        double defaultConfidence = 0;
    };
    void evaluate(const float* row, uint64_t* bits) const;

    int m_classes = 0;
    size_t m_words = 0;                  ///< 64-bit words of condition bits
    std::vector<Condition> m_conditions; ///< bit k is m_conditions[k]
    std::vector<CompiledRule> m_rules;   ///< every trial's rules, trial after trial
    std::vector<size_t> m_trialStart;    ///< trial t's rules: [m_trialStart[t], m_trialStart[t + 1])
    std::vector<TrialInfo> m_trials;
    std::vector<uint16_t> m_word;
    std::vector<uint64_t> m_mask;
};

} // namespace ts::learn
