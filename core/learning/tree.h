#pragma once
// DecisionTree: a C4.5 classification tree (Quinlan 1993), grown on a weighted Dataset.
//
// Splits: the best gain ratio among the attributes whose information gain is at least the average;
// a discrete attribute splits by value, a continuous one at a threshold (gain charged log2(#cuts)/N
// as in C4.5 release 8). A split needs two branches with at least minCases cases. Continuous attributes
// try at most maxThresholds thresholds (ThresholdBins: cut once per data set at its value quantiles, so a
// node finds its best threshold in one pass over its cases, without sorting; exact when an attribute has
// no more distinct values than that). A case whose
// value is unknown goes down every branch, its weight shared as the known cases were. Pruning
// replaces a subtree by a leaf when the leaf's pessimistic error (confidence cf) is not worse.

#include "core/learning/control.h"
#include "core/learning/dataset.h"

#include <cstdint>
#include <vector>

namespace ts::learn {

struct TreeOptions
{
    double minCases = 2;
    /// A branch also needs this share of all the training weight (0: none): on a long log, a rule about a
    /// handful of minutes out of weeks is noise more often than habit.
    double minCasesShare = 0;
    double cf = 0.25; ///< pruning confidence; smaller prunes harder
    bool prune = true;
    int maxDepth = 60;        ///< a guard; rules keep their conditions in a 64-bit mask
    int maxThresholds = 1024; ///< thresholds tried per continuous attribute (see ThresholdBins)
};

/// The candidate thresholds of each continuous attribute, and every case's bin: bin b holds the values in
/// (cut[b-1], cut[b]], so "value <= cut[b]" is exactly "bin <= b". Made once per data set; boosting trials
/// (which only change weights) reuse it.
class ThresholdBins
{
public:
    static constexpr uint16_t kMissingBin = 0xffff;
    ThresholdBins() = default;
    ThresholdBins(const Dataset& data, int maxThresholds);

    /// Ascending cut values of attribute a (empty for a discrete one).
    const std::vector<float>& cuts(int a) const { return m_cuts[static_cast<size_t>(a)]; }
    /// Bin of every case for attribute a (kMissingBin: unknown); null for a discrete attribute.
    const uint16_t* codes(int a) const
    {
        const auto& c = m_codes[static_cast<size_t>(a)];
        return c.empty() ? nullptr : c.data();
    }
    int binCount(int a) const { return static_cast<int>(m_cuts[static_cast<size_t>(a)].size()) + 1; }
    int size() const { return m_rows; }

    /// Every attribute's slot for every case, one case per row (what a tree node's histogram counts in one
    /// pass over its cases): a discrete value's index, a continuous value's bin; the attribute's last slot
    /// (slotCount(a) - 1) holds unknown values.
    const uint16_t* slotsOf(int i) const { return m_slotRows.data() + static_cast<size_t>(i) * m_attributes; }
    int slotCount(int a) const { return m_slots[static_cast<size_t>(a)]; }
    /// Where attribute a's slots start in a histogram of all attributes' slots (totalSlots() long).
    int slotOffset(int a) const { return m_slotOffset[static_cast<size_t>(a)]; }
    int totalSlots() const { return m_totalSlots; }

private:
    std::vector<std::vector<float>> m_cuts;
    std::vector<std::vector<uint16_t>> m_codes;
    int m_rows = 0;
    size_t m_attributes = 0;
    std::vector<uint16_t> m_slotRows;
    std::vector<int> m_slots, m_slotOffset;
    int m_totalSlots = 0;
};

struct TreeNode
{
    int attribute = -1; ///< -1: a leaf
    bool continuous = false;
    float threshold = 0;             ///< continuous split: branch 0 is <= threshold, branch 1 is >
    std::vector<int> children;       ///< node indices; discrete: one per value
    std::vector<double> branchShare; ///< share of the known weight that went down each branch
    Eigen::VectorXd dist;            ///< training weight per class at this node
    int cls = 0;                     ///< the majority class
    double weight = 0;

    bool isLeaf() const { return attribute < 0; }
};

class DecisionTree
{
public:
    /// Grows (and prunes, if asked) a tree; `weights` (one per case) replace the dataset's own.
    /// Returns false in `ok` when cancelled.
    /// `bins` (made from the same data with options.maxThresholds) saves making them again.
    static DecisionTree grow(const Dataset& data, const Eigen::VectorXd& weights, const TreeOptions& options,
                             const TrainControl* control = nullptr, bool* ok = nullptr,
                             const ThresholdBins* bins = nullptr);

    /// Class probabilities for one case (attributeCount() values; NaN = unknown). With laplace, each
    /// leaf's distribution is (n_c + 1) / (n + k), so a small pure leaf is not taken as certain.
    Eigen::VectorXd classify(const float* row, bool laplace = false) const;
    int predict(const float* row) const;

    const std::vector<TreeNode>& nodes() const { return m_nodes; }
    int root() const { return 0; }
    int leafCount() const;
    int classCount() const { return m_classes; }

    /// Pruning on its own (grow() calls it when options.prune is set).
    void prune(double cf);

private:
    void addTo(int node, const float* row, double share, bool laplace, Eigen::VectorXd& out) const;
    double pruneNode(int node, double cf);

    std::vector<TreeNode> m_nodes;
    int m_classes = 0;
};

} // namespace ts::learn
