#pragma once
// What a rule set decides from its rules' coverage (bit sets over the training cases, casebits.h):
// which rules each class keeps, the default class of the cases left uncovered, and every training case's
// vote. Internal to the learner (ruleset.cpp).
//
// Guarantees: the same answers as testing every rule on every case (votes by meanVote, ruleset.h).

#include "core/learning/casebits.h"
#include "core/learning/ruleset.h"

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace ts::learn::detail {

/// Per class, most confident first (then most covered; ties in candidate order): the candidates kept,
/// in that order, each while it adds more true than false positives to its class's coverage so far.
std::vector<size_t> keepByClass(const std::vector<Rule>& candidates,
                                const std::vector<std::vector<uint64_t>>& coverage, const CaseBits& bits,
                                int classes);

/// Per class, the weight of the active cases that none of `covers` covers; `prior` when that is none.
Eigen::VectorXd uncoveredWeights(const std::vector<const std::vector<uint64_t>*>& covers,
                                 const std::vector<int>& active, const Dataset& data,
                                 const Eigen::VectorXd& weights, const Eigen::VectorXd& prior);

/// Each active case's vote (by position in `active`) from the rules' coverage: covers[r] is rules[r]'s.
std::vector<Vote> coverageVotes(const std::vector<Rule>& rules,
                                const std::vector<const std::vector<uint64_t>*>& covers, size_t activeCount,
                                int classes, int defaultClass, double defaultConfidence);

} // namespace ts::learn::detail
