#pragma once
// CompiledRules: a boosted model's rule sets flattened for fast classification (the recogniser's hot
// path). The values each attribute's conditions test split its range into a few parts (below the
// lowest, equal to it, between it and the next, ...; and unknown); in each part every condition on the
// attribute is either true or false. So for every part the rules it rules out are kept as one bit set,
// and classifying a vector is, per attribute, finding its part and OR-ing one bit set: what is left
// unset are the rules that fire. Their votes are tallied in rule order, exactly as RuleSet::classify
// does (even the rounding is the same), and nothing is allocated. Very large models, whose bit sets
// would take too much memory, test each rule's conditions instead (the same votes, more slowly).

#include "core/learning/ruleset.h"

#include <cstdint>
#include <vector>

namespace ts::learn {

class CompiledRules
{
public:
    CompiledRules() = default;
    CompiledRules(const std::vector<RuleSet>& trials, int classCount);

    bool empty() const { return m_trials.empty(); }
    int ruleCount() const { return static_cast<int>(m_rules.size()); }
    /// False when the model was too large for the bit sets (each rule is tested instead).
    bool usesBitSets() const { return m_bitSets; }

    /// Adds each trial's vote to votes[class] (one trial: its confidence for the winner, the rest
    /// shared among the others), as BoostedModel does with the rule sets themselves.
    void tally(const float* row, double* votes) const;
    /// The same through each rule's own conditions (the slow path; for tests).
    void tallyByRules(const float* row, double* votes) const;

private:
    struct CompiledRule
    {
        int cls = 0;
        double confidence = 0;
    };
    struct TrialInfo
    {
        size_t begin = 0, end = 0; ///< its rules in m_rules
        int defaultClass = 0;
        double defaultConfidence = 0;
    };
    /// One attribute's parts: values[] sorted; part 2i+1 is values[i] itself, part 2i the open
    /// interval below it (and above values[i-1]); part 2n above the last; part 2n+1 unknown.
    struct AttributeParts
    {
        int attribute = 0;
        std::vector<float> values;
        size_t offset = 0; ///< first word of part 0's bit set in m_ruledOut
    };
    template <typename Fires> void vote(const Fires& fires, double* votes) const;

    int m_classes = 0;
    std::vector<CompiledRule> m_rules; ///< every trial's rules, trial after trial
    std::vector<TrialInfo> m_trials;
    std::vector<std::vector<Condition>> m_conditions; ///< per rule (the slow path)
    bool m_bitSets = false;
    size_t m_ruleWords = 0;
    std::vector<AttributeParts> m_parts;
    std::vector<uint64_t> m_ruledOut;
};

} // namespace ts::learn
