// DecisionTree (tree.h): pessimistic pruning, counting leaves and classifying. Growing is in
// treegrow.cpp.
#include "core/learning/tree.h"

#include "core/learning/pessimistic.h"

namespace ts::learn {

namespace {

constexpr double kEpsilon = 1e-9;

} // namespace

double DecisionTree::pruneNode(int node, double cf)
{
    TreeNode& n = m_nodes[static_cast<size_t>(node)];
    const double errors = n.weight - (n.weight > 0 ? n.dist.maxCoeff() : 0.0);
    const double asLeaf = errors + extraErrors(n.weight, errors, cf);
    if (n.isLeaf())
        return asLeaf;
    double subtree = 0;
    const std::vector<int> children = n.children;
    for (int c : children)
        subtree += pruneNode(c, cf);
    TreeNode& again = m_nodes[static_cast<size_t>(node)];
    if (asLeaf <= subtree + 0.1) {
        again.attribute = -1;
        again.children.clear();
        again.branchShare.clear();
        return asLeaf;
    }
    return subtree;
}

void DecisionTree::prune(double cf)
{
    if (!m_nodes.empty())
        pruneNode(0, cf);
}

int DecisionTree::leafCount() const
{
    if (m_nodes.empty())
        return 0;
    int leaves = 0;
    std::vector<int> stack{0};
    while (!stack.empty()) {
        const TreeNode& n = m_nodes[static_cast<size_t>(stack.back())];
        stack.pop_back();
        if (n.isLeaf())
            ++leaves;
        else
            stack.insert(stack.end(), n.children.begin(), n.children.end());
    }
    return leaves;
}

void DecisionTree::addTo(int node, const float* row, double share, bool laplace, Eigen::VectorXd& out) const
{
    const TreeNode& n = m_nodes[static_cast<size_t>(node)];
    if (n.isLeaf()) {
        if (laplace)
            out += share * (n.dist.array() + 1).matrix() / (n.weight + m_classes);
        else if (n.weight > kEpsilon)
            out += share * n.dist / n.weight;
        else
            out(n.cls) += share;
        return;
    }
    const float v = row[n.attribute];
    const int k = static_cast<int>(n.children.size());
    int b = -1;
    if (!isMissing(v)) {
        if (n.continuous)
            b = v <= n.threshold ? 0 : 1;
        else if (v >= 0 && v < static_cast<float>(k))
            b = static_cast<int>(v);
    }
    if (b >= 0) {
        addTo(n.children[static_cast<size_t>(b)], row, share, laplace, out);
        return;
    }
    // Unknown: every branch, weighted as the training cases went.
    for (int c = 0; c < k; ++c)
        if (n.branchShare[static_cast<size_t>(c)] > 0)
            addTo(n.children[static_cast<size_t>(c)], row, share * n.branchShare[static_cast<size_t>(c)],
                  laplace, out);
}

Eigen::VectorXd DecisionTree::classify(const float* row, bool laplace) const
{
    Eigen::VectorXd out = Eigen::VectorXd::Zero(m_classes);
    if (!m_nodes.empty())
        addTo(0, row, 1.0, laplace, out);
    return out;
}

int DecisionTree::predict(const float* row) const
{
    Eigen::Index c = 0;
    classify(row).maxCoeff(&c);
    return static_cast<int>(c);
}

} // namespace ts::learn
