// DecisionTree::grow (tree.h): C4.5's recursive partitioning on a data set's prepared bins
// (ThresholdBins), gain ratio over the attributes with above-average gain, C4.5's minimum split and
// its MDL penalty for continuous thresholds, unknown values shared out by branch weight. Pruning and
// classifying are in tree.cpp.
#include "core/learning/tree.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace ts::learn {

namespace {

constexpr double kEpsilon = 1e-9;

/// A case of a node: its row, its class (carried, so the node's sums read no other array) and weight.
struct Item
{
    int row;
    int cls;
    double w;
};

/// Entropy (bits) of a class distribution with the given total.
inline double info(const double* dist, int classes, double total)
{
    if (total <= kEpsilon)
        return 0;
    double s = 0;
    for (int c = 0; c < classes; ++c)
        if (dist[c] > kEpsilon)
            s -= dist[c] * std::log2(dist[c]);
    return s / total + std::log2(total);
}

double splitTerm(double part, double total)
{
    return part > kEpsilon ? -(part / total) * std::log2(part / total) : 0;
}

struct Candidate
{
    bool valid = false;
    double gain = 0;
    double splitInfo = 0;
    float threshold = 0;
};

/// Sums in four interleaved parts: a running sum in one register waits for each addition in turn.
double weightOf(const std::vector<Item>& items)
{
    double part[4] = {0, 0, 0, 0};
    size_t i = 0;
    for (; i + 4 <= items.size(); i += 4)
        for (size_t j = 0; j < 4; ++j)
            part[j] += items[i + j].w;
    for (; i < items.size(); ++i)
        part[0] += items[i].w;
    return (part[0] + part[1]) + (part[2] + part[3]);
}

/// What a threshold scan reads: the bins' cut points, class weights per bin (`rows` rows, for the bins
/// `bins` lists, ascending; null: row b is bin b), their total `known` of the node's weight `w`, C4.5's
/// minimum split and the node's information before the cut.
struct Cuts
{
    const std::vector<float>& points;
    const double* hist;
    const uint16_t* bins;
    size_t rows;
    double known, w, minSplit, baseInfo;
};

/// The best threshold of a scan over the bins, written once for any class count: `Classes` is the count
/// when it is known at compile time (2: an activity's model, so the loops over classes unroll and the
/// class weights stay in registers), else 0 and `C` is used. `left` starts at 0, `right` at the class
/// totals; both are moved along the bins.
template <int Classes>
[[gnu::always_inline]] inline Candidate scanCuts(const Cuts& in, int C, double* left, double* right)
{
    const int n = Classes ? Classes : C;
    Candidate out;
    double leftW = 0, bestInfo = 1e300;
    int boundaries = 0;
    for (size_t u = 0; u + 1 < in.rows; ++u) {
        const double* h = in.hist + u * static_cast<size_t>(n);
        double bw = 0;
        for (int c = 0; c < n; ++c) {
            left[c] += h[c];
            right[c] -= h[c];
            bw += h[c];
        }
        if (bw <= kEpsilon)
            continue;
        leftW += bw;
        if (in.known - leftW <= kEpsilon)
            break;
        ++boundaries; // a boundary between two values the node's cases hold
        if (leftW < in.minSplit || in.known - leftW < in.minSplit)
            continue;
        const double rightW = in.known - leftW;
        const double inf =
            leftW / in.known * info(left, n, leftW) + rightW / in.known * info(right, n, rightW);
        if (inf < bestInfo - kEpsilon) {
            bestInfo = inf;
            out.threshold = in.points[in.bins ? in.bins[u] : u];
            out.valid = true;
            out.splitInfo =
                splitTerm(leftW, in.w) + splitTerm(rightW, in.w) + splitTerm(in.w - in.known, in.w);
        }
    }
    if (!out.valid)
        return out;
    out.gain =
        in.known / in.w * (in.baseInfo - bestInfo) - (boundaries > 1 ? std::log2(boundaries) / in.w : 0.0);
    return out;
}

class Grower
{
public:
    Grower(const Dataset& d, const TreeOptions& o, const TrainControl* c, std::vector<TreeNode>& nodes,
           const ThresholdBins& bins)
        : m_d(d), m_opt(o), m_ctl(c), m_nodes(nodes), m_classes(d.classCount()), m_bins(bins)
    {
        size_t off = 0;
        for (int a = 0; a < d.attributeCount(); ++a) {
            const Attribute& attr = d.attributes()[static_cast<size_t>(a)];
            m_values.push_back(static_cast<int>(attr.values.size()));
            m_offset.push_back(off);
            if (attr.isDiscrete()) {
                m_discrete.push_back(a);
                off += static_cast<size_t>((attr.values.size() + 1) * static_cast<size_t>(m_classes));
                m_column.push_back(-1);
            } else {
                m_column.push_back(static_cast<int>(m_continuous.size()));
                m_continuous.push_back(a);
                m_unknownBin.push_back(static_cast<uint16_t>(bins.binCount(a)));
            }
        }
        m_counts.resize(off);
    }

    bool cancelled = false;
    double total = 0;
    double settled = 0;

    /// `hist`, when given, is the node's histogram (see histogram()), made by its parent.
    int build(std::vector<Item>& items, int depth, std::vector<double>* hist = nullptr);

private:
    using Hist = std::vector<double>;
    /// A node this large counts all its attributes in one histogram (one pass over its cases), and its
    /// largest child's histogram is its own less its siblings' (no pass at all).
    bool dense(size_t cases) const { return cases * 4 >= static_cast<size_t>(m_bins.totalSlots()); }
    /// Class weights per slot of every attribute (ThresholdBins::slotsOf), slot-major.
    void histogram(const std::vector<Item>& items, Hist& out) const;
    /// A node too small for one histogram, in one pass over its rows: every discrete attribute's value x
    /// class weights, and its cases' continuous bins attribute by attribute, so continuous()
    /// reads them in order instead of gathering them from the whole data set once per attribute.
    void countDiscrete(const std::vector<Item>& items);
    Candidate discrete(int a, double w, const Eigen::VectorXd& dist, const double* counts);
    Candidate continuous(const std::vector<Item>& items, int a, double w);
    /// The best threshold from class weights per bin: `rows` histogram rows (each C long) for the bins
    /// `bins` lists (ascending; null: row b is bin b), `known` their total and `right` its class totals.
    Candidate bestCut(int a, double w, const double* h, const uint16_t* bins, size_t rows, double known,
                      std::vector<double>& right);
    int leaf(int node);
    Eigen::VectorXd classTotals(const std::vector<Item>& items) const
    {
        const size_t C = static_cast<size_t>(m_classes);
        if (C == 2) // the four parts of each class in registers: the same additions in the same order
            return twoClassTotals(items);
        m_parts.assign(4 * C, 0.0);
        for (size_t i = 0; i < items.size(); ++i)
            m_parts[(i & 3) * C + static_cast<size_t>(items[i].cls)] += items[i].w;
        Eigen::VectorXd out(m_classes);
        for (size_t c = 0; c < C; ++c)
            out(static_cast<Eigen::Index>(c)) =
                (m_parts[c] + m_parts[C + c]) + (m_parts[2 * C + c] + m_parts[3 * C + c]);
        return out;
    }
    static Eigen::VectorXd twoClassTotals(const std::vector<Item>& items)
    {
        // Adding 0 to the other class's part leaves it as it was (the parts start at +0 and every weight
        // is positive), so each part is the sum the general loop makes.
        double p0[4] = {0, 0, 0, 0}, p1[4] = {0, 0, 0, 0};
        size_t i = 0;
        for (; i + 4 <= items.size(); i += 4)
            for (size_t j = 0; j < 4; ++j) {
                const Item& it = items[i + j];
                p0[j] += it.cls == 0 ? it.w : 0.0;
                p1[j] += it.cls == 1 ? it.w : 0.0;
            }
        for (size_t j = 0; i < items.size(); ++i, ++j) {
            const Item& it = items[i];
            p0[j] += it.cls == 0 ? it.w : 0.0;
            p1[j] += it.cls == 1 ? it.w : 0.0;
        }
        Eigen::VectorXd out(2);
        out(0) = (p0[0] + p0[1]) + (p0[2] + p0[3]);
        out(1) = (p1[0] + p1[1]) + (p1[2] + p1[3]);
        return out;
    }
    mutable std::vector<double> m_parts;

    const Dataset& m_d;
    const TreeOptions& m_opt;
    const TrainControl* m_ctl;
    std::vector<TreeNode>& m_nodes;
    int m_classes;
    std::vector<double> m_counts; ///< per discrete attribute: (values + 1) x classes, at m_offset[a]
    std::vector<size_t> m_offset;
    std::vector<int> m_discrete;        ///< the discrete attributes
    std::vector<int> m_continuous;      ///< the continuous attributes
    std::vector<int> m_column;          ///< per attribute: its place in m_continuous (-1: discrete)
    std::vector<uint16_t> m_unknownBin; ///< per continuous attribute: its slot for an unknown value
    std::vector<uint16_t> m_nodeBins;   ///< countDiscrete(): per continuous attribute, each case's bin
    std::vector<int> m_values;          ///< values per attribute
    const ThresholdBins& m_bins;
    std::vector<double> m_hist; ///< continuous(): bins x classes
    struct BinCase
    {
        uint16_t bin;
        int cls;
        double w;
    };
    std::vector<BinCase> m_byBin; ///< continuous(), a small node: its cases by bin
    std::vector<uint16_t> m_used; ///< the bins m_hist has rows for, ascending
    int m_sinceReport = 0;
};

int Grower::leaf(int node)
{
    settled += m_nodes[static_cast<size_t>(node)].weight;
    if (m_ctl && ++m_sinceReport >= 64) {
        m_sinceReport = 0;
        m_ctl->report(total > 0 ? std::min(1.0, settled / total) : 1.0);
    }
    return node;
}

void Grower::countDiscrete(const std::vector<Item>& items)
{
    std::fill(m_counts.begin(), m_counts.end(), 0.0);
    const int C = m_classes;
    const size_t n = items.size();
    m_nodeBins.resize(n * m_continuous.size());
    for (size_t i = 0; i < n; ++i) {
        const Item& it = items[i];
        // A discrete value's slot: its index, or k when unknown; a continuous one's: its bin, or the bin
        // count when unknown.
        const uint16_t* slot = m_bins.slotsOf(it.row);
        const int c = it.cls;
        for (int a : m_discrete)
            m_counts[m_offset[static_cast<size_t>(a)] + static_cast<size_t>(slot[a] * C + c)] += it.w;
        for (size_t j = 0; j < m_continuous.size(); ++j) {
            const uint16_t b = slot[m_continuous[j]];
            m_nodeBins[j * n + i] = b == m_unknownBin[j] ? ThresholdBins::kMissingBin : b;
        }
    }
}

void Grower::histogram(const std::vector<Item>& items, Hist& out) const
{
    const size_t C = static_cast<size_t>(m_classes);
    const int A = m_d.attributeCount();
    out.assign(static_cast<size_t>(m_bins.totalSlots()) * C, 0.0);
    std::vector<size_t> base(static_cast<size_t>(A));
    for (int a = 0; a < A; ++a)
        base[static_cast<size_t>(a)] = static_cast<size_t>(m_bins.slotOffset(a)) * C;
    double* h = out.data();
    for (const Item& it : items) {
        const uint16_t* slot = m_bins.slotsOf(it.row);
        const size_t c = static_cast<size_t>(it.cls);
        for (int a = 0; a < A; ++a)
            h[base[static_cast<size_t>(a)] + slot[a] * C + c] += it.w;
    }
}

Candidate Grower::discrete(int a, double w, const Eigen::VectorXd& dist, const double* counts)
{
    const int k = m_values[static_cast<size_t>(a)];
    const int C = m_classes;
    Candidate out;
    double unknown = 0;
    for (int c = 0; c < C; ++c)
        unknown += counts[k * C + c];
    const double known = w - unknown;
    if (known < 2 * m_opt.minCases)
        return out;
    std::vector<double> knownDist(static_cast<size_t>(C));
    for (int c = 0; c < C; ++c)
        knownDist[static_cast<size_t>(c)] = dist(c) - counts[k * C + c];
    double branchInfo = 0, split = splitTerm(unknown, w);
    int bigBranches = 0;
    for (int v = 0; v < k; ++v) {
        const double* bd = counts + v * C;
        double bw = 0;
        for (int c = 0; c < C; ++c)
            bw += bd[c];
        if (bw >= m_opt.minCases)
            ++bigBranches;
        branchInfo += bw / known * info(bd, C, bw);
        split += splitTerm(bw, w);
    }
    if (bigBranches < 2)
        return out;
    out.valid = true;
    out.gain = known / w * (info(knownDist.data(), C, known) - branchInfo);
    out.splitInfo = split;
    return out;
}

Candidate Grower::continuous(const std::vector<Item>& items, int a, double w)
{
    const int C = m_classes;
    // The node's own cases, in order (countDiscrete()): bins and classes.
    const uint16_t* code =
        m_nodeBins.data() + static_cast<size_t>(m_column[static_cast<size_t>(a)]) * items.size();
    const int B = m_bins.binCount(a);
    double known = 0;
    std::vector<double> right(static_cast<size_t>(C), 0.0);
    // The node's class weights per bin: a histogram when the node is large next to the bin count, else
    // its cases sorted by bin (what a few cases in many bins need); either way no value is compared.
    m_used.clear();
    const bool sparse = items.size() * 4 < static_cast<size_t>(B);
    if (!sparse)
        m_hist.assign(static_cast<size_t>(B) * static_cast<size_t>(C), 0.0);
    else
        m_byBin.clear();
    // Two classes (an activity's model): the class totals in registers. Adding 0 to the other class's
    // total changes nothing, so the sums are those of the general loop, in the same order.
    double right0 = 0, right1 = 0;
    for (size_t i = 0; i < items.size(); ++i) {
        const Item& it = items[i];
        const uint16_t b = code[i];
        if (b == ThresholdBins::kMissingBin)
            continue;
        const int c = it.cls;
        if (sparse)
            m_byBin.push_back({b, c, it.w});
        else
            m_hist[static_cast<size_t>(b) * static_cast<size_t>(C) + static_cast<size_t>(c)] += it.w;
        if (C == 2) {
            right0 += c == 0 ? it.w : 0.0;
            right1 += c == 1 ? it.w : 0.0;
        } else {
            right[static_cast<size_t>(c)] += it.w;
        }
        known += it.w;
    }
    if (C == 2) {
        right[0] = right0;
        right[1] = right1;
    }
    if (sparse) {
        std::sort(m_byBin.begin(), m_byBin.end(),
                  [](const BinCase& x, const BinCase& y) { return x.bin < y.bin; });
        // Packed: one histogram row per bin the node's cases fall in.
        m_hist.clear();
        for (const BinCase& bc : m_byBin) {
            if (m_used.empty() || m_used.back() != bc.bin) {
                m_used.push_back(bc.bin);
                m_hist.resize(m_hist.size() + static_cast<size_t>(C), 0.0);
            }
            m_hist[m_hist.size() - static_cast<size_t>(C) + static_cast<size_t>(bc.cls)] += bc.w;
        }
    } else {
        for (int b = 0; b < B; ++b)
            m_used.push_back(static_cast<uint16_t>(b));
    }
    return bestCut(a, w, m_hist.data(), sparse ? m_used.data() : nullptr,
                   sparse ? m_used.size() : static_cast<size_t>(B), known, right);
}

Candidate Grower::bestCut(int a, double w, const double* hist, const uint16_t* bins, size_t rows,
                          double known, std::vector<double>& right)
{
    const int C = m_classes;
    if (known < 2 * m_opt.minCases)
        return {};
    // C4.5's: a tenth of a class's share, between 2 and 25 cases; never under the tree's own minimum.
    const double minSplit = std::max(m_opt.minCases, std::clamp(0.1 * known / C, 2.0, 25.0));
    const double baseInfo = info(right.data(), C, known);
    const Cuts cuts{m_bins.cuts(a), hist, bins, rows, known, w, minSplit, baseInfo};
    if (C == 2) { // an activity's model: its four class weights in registers
        double left2[2] = {0, 0}, right2[2] = {right[0], right[1]};
        return scanCuts<2>(cuts, C, left2, right2);
    }
    std::vector<double> left(static_cast<size_t>(C), 0.0);
    return scanCuts<0>(cuts, C, left.data(), right.data());
}

int Grower::build(std::vector<Item>& items, int depth, Hist* given)
{
    const int node = static_cast<int>(m_nodes.size());
    m_nodes.emplace_back();
    {
        TreeNode& n = m_nodes.back();
        n.dist = classTotals(items);
        n.weight = n.dist.sum();
        n.dist.maxCoeff(&n.cls);
    }
    if (m_ctl && m_ctl->cancelled()) {
        cancelled = true;
        return node;
    }
    const Eigen::VectorXd dist = m_nodes[static_cast<size_t>(node)].dist;
    const double w = dist.sum();
    if (w < 2 * m_opt.minCases || dist.maxCoeff() >= w - kEpsilon || depth >= m_opt.maxDepth)
        return leaf(node);

    std::vector<Candidate> cands(static_cast<size_t>(m_d.attributeCount()));
    const bool isDense = dense(items.size());
    Hist own;
    Hist* hist = given;
    if (isDense && !hist)
        histogram(items, *(hist = &own));
    else if (!isDense)
        countDiscrete(items);
    const size_t C = static_cast<size_t>(m_classes);
    double gainSum = 0;
    int possible = 0;
    for (int a = 0; a < m_d.attributeCount(); ++a) {
        Candidate& c = cands[static_cast<size_t>(a)];
        if (!isDense) {
            c = m_d.attributes()[static_cast<size_t>(a)].isDiscrete()
                    ? discrete(a, w, dist, m_counts.data() + m_offset[static_cast<size_t>(a)])
                    : continuous(items, a, w);
        } else {
            const double* h = hist->data() + static_cast<size_t>(m_bins.slotOffset(a)) * C;
            if (m_d.attributes()[static_cast<size_t>(a)].isDiscrete()) {
                c = discrete(a, w, dist, h);
            } else {
                // Bins 0..B-1, then the unknown slot.
                const size_t B = static_cast<size_t>(m_bins.binCount(a));
                std::vector<double> right(C, 0.0);
                double known = 0;
                if (C == 2) { // in registers, the same additions in the same order
                    double r0 = 0, r1 = 0;
                    for (size_t b = 0; b < B; ++b) {
                        r0 += h[2 * b];
                        known += h[2 * b];
                        r1 += h[2 * b + 1];
                        known += h[2 * b + 1];
                    }
                    right[0] = r0;
                    right[1] = r1;
                } else {
                    for (size_t b = 0; b < B; ++b)
                        for (size_t k = 0; k < C; ++k) {
                            right[k] += h[b * C + k];
                            known += h[b * C + k];
                        }
                }
                c = bestCut(a, w, h, nullptr, B, known, right);
            }
        }
        if (c.valid && c.splitInfo > kEpsilon) {
            gainSum += c.gain;
            ++possible;
        } else {
            c.valid = false;
        }
    }
    int best = -1;
    double bestRatio = 0;
    const double average = possible ? gainSum / possible : 0;
    for (int a = 0; a < m_d.attributeCount(); ++a) {
        const Candidate& c = cands[static_cast<size_t>(a)];
        if (!c.valid || c.gain <= kEpsilon || c.gain < average - 1e-3)
            continue;
        const double ratio = c.gain / c.splitInfo;
        if (ratio > bestRatio + kEpsilon) {
            bestRatio = ratio;
            best = a;
        }
    }
    if (best < 0)
        return leaf(node);

    const Attribute& attr = m_d.attributes()[static_cast<size_t>(best)];
    const int k = attr.isDiscrete() ? static_cast<int>(attr.values.size()) : 2;
    const float threshold = cands[static_cast<size_t>(best)].threshold;
    const float* col = m_d.x().col(best).data();
    auto branchOf = [&](float v) {
        if (isMissing(v))
            return -1;
        if (!attr.isDiscrete())
            return v <= threshold ? 0 : 1;
        return v >= 0 && v < static_cast<float>(k) ? static_cast<int>(v) : -1;
    };
    std::vector<std::vector<Item>> parts(static_cast<size_t>(k));
    std::vector<double> share(static_cast<size_t>(k), 0.0);
    std::vector<Item> unknown;
    if (k == 2) // a threshold's two branches: room for every case in each, so no push_back moves them
        for (auto& part : parts)
            part.reserve(items.size());
    for (const Item& it : items) {
        const int b = branchOf(col[it.row]);
        (b < 0 ? unknown : parts[static_cast<size_t>(b)]).push_back(it);
    }
    for (int b = 0; b < k; ++b)
        share[static_cast<size_t>(b)] = weightOf(parts[static_cast<size_t>(b)]);
    double known = 0;
    for (double s : share)
        known += s;
    for (double& s : share)
        s /= known;
    for (const Item& it : unknown)
        for (int b = 0; b < k; ++b)
            if (share[static_cast<size_t>(b)] > 0)
                parts[static_cast<size_t>(b)].push_back(
                    {it.row, it.cls, it.w * share[static_cast<size_t>(b)]});
    std::vector<Item>().swap(items); // the children own the cases now

    // Children's histograms: every one but the largest counted, the largest is this node's less theirs.
    std::vector<Hist> childHist;
    if (isDense) {
        size_t largest = 0;
        for (size_t b = 1; b < parts.size(); ++b)
            if (parts[b].size() > parts[largest].size())
                largest = b;
        if (dense(parts[largest].size())) {
            childHist.resize(parts.size());
            Hist& big = childHist[largest];
            big = *hist;
            for (size_t b = 0; b < parts.size(); ++b) {
                if (b == largest || parts[b].empty())
                    continue;
                histogram(parts[b], childHist[b]);
                for (size_t x = 0; x < big.size(); ++x)
                    big[x] -= childHist[b][x];
            }
            for (double& v : big)
                if (v < kEpsilon)
                    v = 0; // what rounding leaves of a slot the largest child has no case in
        }
    }
    Hist().swap(own);

    std::vector<int> children;
    for (int b = 0; b < k && !cancelled; ++b) {
        if (parts[static_cast<size_t>(b)].empty()) {
            // An empty branch predicts its parent's class.
            const int empty = static_cast<int>(m_nodes.size());
            m_nodes.emplace_back();
            m_nodes.back().dist = Eigen::VectorXd::Zero(m_classes);
            m_nodes.back().cls = m_nodes[static_cast<size_t>(node)].cls;
            children.push_back(empty);
            continue;
        }
        Hist* h = nullptr;
        if (!childHist.empty() && dense(parts[static_cast<size_t>(b)].size()))
            h = &childHist[static_cast<size_t>(b)];
        children.push_back(build(parts[static_cast<size_t>(b)], depth + 1, h));
        std::vector<Item>().swap(parts[static_cast<size_t>(b)]);
        if (!childHist.empty())
            Hist().swap(childHist[static_cast<size_t>(b)]);
    }
    TreeNode& n = m_nodes[static_cast<size_t>(node)];
    n.attribute = best;
    n.continuous = !attr.isDiscrete();
    n.threshold = threshold;
    n.children = std::move(children);
    n.branchShare = std::move(share);
    return node;
}

} // namespace

DecisionTree DecisionTree::grow(const Dataset& data, const Eigen::VectorXd& weights,
                                const TreeOptions& options, const TrainControl* control, bool* ok,
                                const ThresholdBins* bins)
{
    std::optional<ThresholdBins> own;
    if (!bins || bins->size() != data.size())
        bins = &own.emplace(data, options.maxThresholds);
    DecisionTree tree;
    tree.m_classes = data.classCount();
    std::vector<Item> items;
    items.reserve(static_cast<size_t>(data.size()));
    double total = 0;
    for (int i = 0; i < data.size(); ++i)
        if (weights(i) > 0) {
            items.push_back({i, data.cls(i), weights(i)});
            total += weights(i);
        }
    TreeOptions o = options;
    o.minCases = std::max(o.minCases, o.minCasesShare * total);
    Grower g(data, o, control, tree.m_nodes, *bins);
    g.total = total;
    g.build(items, 0);
    if (ok)
        *ok = !g.cancelled;
    if (!g.cancelled && options.prune)
        tree.prune(options.cf);
    return tree;
}

} // namespace ts::learn
