#pragma once
// Global pruning of one rule set (after C5.0): the rules read off a tree are each simplified on their
// own; this looks at the set as a whole and drops every rule whose removal does not raise the set's
// estimated error on the training cases (the cases it then misclassifies, plus each kept rule's
// pessimistic charge for having been fitted on few cases, C4.5's estimate at confidence cf). Weakest
// rules are tried first. A budget, when given, then keeps only the rules that decide most cases.

#include "core/learning/ruleset.h"

#include <cstdint>
#include <vector>

namespace ts::learn {

struct PruneCases
{
    std::vector<double> weight; ///< per case
    std::vector<int> cls;       ///< per case
    int classes = 2;
};

/// The indices (into rules, ascending) of the rules to keep. coverage[r] is rule r's bit set over the
/// cases; the rule set votes as RuleSet::classify does (highest mean confidence, else defaultClass).
std::vector<size_t> globalPrune(const std::vector<Rule>& rules,
                                const std::vector<const std::vector<uint64_t>*>& coverage,
                                const PruneCases& cases, int defaultClass, double cf, int budget = 0);

} // namespace ts::learn
