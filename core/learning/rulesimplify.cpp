#include "core/learning/rulesimplify.h"

#include "core/learning/pessimistic.h"

namespace ts::learn::detail {

namespace {

void collectPaths(const DecisionTree& tree, int node, std::vector<Condition>& stack, std::vector<Path>& out)
{
    const TreeNode& n = tree.nodes()[static_cast<size_t>(node)];
    if (n.isLeaf()) {
        if (n.weight > 0)
            out.push_back({stack, n.cls});
        return;
    }
    for (size_t b = 0; b < n.children.size(); ++b) {
        Condition c;
        c.attribute = n.attribute;
        if (n.continuous) {
            c.op = b == 0 ? Condition::Op::AtMost : Condition::Op::Above;
            c.value = n.threshold;
        } else {
            c.op = Condition::Op::Equal;
            c.value = static_cast<float>(b);
        }
        stack.push_back(c);
        collectPaths(tree, n.children[b], stack, out);
        stack.pop_back();
    }
}

double errorRate(double n, double correct, double cf)
{
    if (n <= 0)
        return 1.0;
    const double e = n - correct;
    return (e + extraErrors(n, e, cf)) / n;
}

} // namespace

Rule simplify(const Path& path, const CaseBits& bits, double cf, std::vector<uint64_t>& coverage)
{
    const size_t W = bits.words();
    std::vector<const std::vector<uint64_t>*> sets;
    for (const Condition& c : path.conditions)
        sets.push_back(&bits.holds(c));
    // By position j of the path: prefix(j) = cases meeting the kept conditions before j, suffix(j) = those
    // meeting the kept conditions from j on. A dropped condition's position shares its neighbour's row,
    // so dropping condition b recomputes only the kept rows after b (prefix) and up to b (suffix).
    const size_t r0 = path.conditions.size();
    std::vector<char> kept(r0, 1);
    std::vector<uint64_t> prefixRows((r0 + 1) * W), suffixRows((r0 + 1) * W);
    std::vector<const uint64_t*> prefix(r0 + 1), suffix(r0 + 1);
    prefix[0] = bits.all().data();
    suffix[r0] = bits.all().data();
    auto redoPrefix = [&](size_t from) {
        for (size_t j = from + 1; j <= r0; ++j) {
            if (!kept[j - 1]) {
                prefix[j] = prefix[j - 1];
                continue;
            }
            uint64_t* row = prefixRows.data() + j * W;
            const uint64_t* before = prefix[j - 1];
            const uint64_t* set = sets[j - 1]->data();
            for (size_t x = 0; x < W; ++x)
                row[x] = before[x] & set[x];
            prefix[j] = row;
        }
    };
    auto redoSuffix = [&](size_t to) {
        for (size_t j = to + 1; j-- > 0;) {
            if (!kept[j]) {
                suffix[j] = suffix[j + 1];
                continue;
            }
            uint64_t* row = suffixRows.data() + j * W;
            const uint64_t* after = suffix[j + 1];
            const uint64_t* set = sets[j]->data();
            for (size_t x = 0; x < W; ++x)
                row[x] = after[x] & set[x];
            suffix[j] = row;
        }
    };
    redoPrefix(0);
    if (r0 > 0)
        redoSuffix(r0 - 1);
    size_t remaining = r0;
    double baseN = 0, baseK = 0;
    bits.sum(prefix[r0], path.cls, baseN, baseK);
    for (;;) {
        if (remaining == 0)
            break;
        const double current = errorRate(baseN, baseK, cf);
        int best = -1;
        double bestRate = current + 1e-12, bestN = 0, bestK = 0;
        for (size_t i = 0; i < r0; ++i) {
            if (!kept[i])
                continue;
            // Cases failing only condition i: dropping it adds them.
            double n = 0, k = 0;
            bits.sumFailingOnly(prefix[i], suffix[i + 1], sets[i]->data(), path.cls, n, k);
            const double rate = errorRate(baseN + n, baseK + k, cf);
            if (rate <= bestRate) {
                bestRate = rate;
                best = static_cast<int>(i);
                bestN = n;
                bestK = k;
            }
        }
        if (best < 0)
            break;
        baseN += bestN; // the cases that failed only the dropped condition are covered now
        baseK += bestK;
        const auto b = static_cast<size_t>(best);
        kept[b] = 0;
        --remaining;
        redoPrefix(b);
        redoSuffix(b);
    }
    coverage.assign(prefix[r0], prefix[r0] + W);
    std::vector<size_t> keep;
    for (size_t j = 0; j < r0; ++j)
        if (kept[j])
            keep.push_back(j);
    Rule rule;
    rule.cls = path.cls;
    for (size_t j : keep)
        rule.conditions.push_back(path.conditions[j]);
    rule.covered = baseN;
    rule.correct = baseK;
    rule.confidence = (baseK + 1) / (baseN + 2);
    return rule;
}

std::vector<Path> treePaths(const DecisionTree& tree)
{
    std::vector<Path> paths;
    std::vector<Condition> stack;
    if (!tree.nodes().empty() && !tree.nodes().front().isLeaf())
        collectPaths(tree, 0, stack, paths);
    return paths;
}

} // namespace ts::learn::detail
