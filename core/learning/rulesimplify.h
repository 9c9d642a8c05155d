#pragma once
// Rule simplification (C4.5rules): a tree's paths, each made a rule by dropping its conditions greedily
// while the pessimistic error on the training cases does not grow. Internal to the learner (ruleset.cpp).
//
// Guarantees: treePaths() gives every path to a leaf that holds weight, in the tree's order; simplify()
// returns the rule with its training statistics and its coverage as a bit set over the cases of `bits`.

#include "core/learning/casebits.h"
#include "core/learning/ruleset.h"
#include "core/learning/tree.h"

#include <cstdint>
#include <vector>

namespace ts::learn::detail {

struct Path
{
    std::vector<Condition> conditions;
    int cls = 0;
};

/// Every path from the root to a leaf with weight (none when the tree is one leaf).
std::vector<Path> treePaths(const DecisionTree& tree);

/// Drops conditions greedily while the pessimistic error rate does not grow; fills the statistics, and
/// `coverage` with the cases the rule covers.
Rule simplify(const Path& path, const CaseBits& bits, double cf, std::vector<uint64_t>& coverage);

} // namespace ts::learn::detail
