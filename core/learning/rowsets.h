#pragma once
// RowSets: the rows of a data set each rule condition holds for, as bit sets over every row, made once
// per data set and shared by every rule set learnt on it (the boosting trials, and every activity of a
// fold, which only relabel and reweight the same cases). Internal to the learner.
//
// Guarantees: holds(c) is bit for bit what CaseBits would make for condition c when every row is a case
// (an unknown value satisfies none); a set is made on first use and its reference stays valid while the
// object lives; safe to use from several threads at once. Only x() and the attributes of the data are
// read, so relabelling or reweighting the data set does not change the sets.

#include "core/learning/dataset.h"
#include "core/learning/ruleset.h"

#include <cstdint>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace ts::learn::detail {

class RowSets
{
public:
    explicit RowSets(const Dataset& data);

    size_t rows() const { return m_rows; }
    /// The rows condition c holds for (one bit per row, in row order).
    const std::vector<uint64_t>& holds(const Condition& c) const;

private:
    const Dataset& m_data;
    size_t m_rows;
    size_t m_words;
    std::vector<std::vector<std::vector<uint64_t>>> m_valueSets; ///< discrete: per attribute, per value
    mutable std::mutex m_lock;
    mutable std::unordered_map<uint64_t, std::vector<uint64_t>>
        m_conditionSets; ///< node-based: references stay
};

} // namespace ts::learn::detail
