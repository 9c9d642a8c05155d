#include "core/learning/dataset.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

namespace ts::learn {

Attribute Attribute::discrete(QString name, QStringList values)
{
    Attribute a;
    a.name = std::move(name);
    a.type = Type::Discrete;
    a.values = std::move(values);
    return a;
}

Attribute Attribute::continuous(QString name)
{
    Attribute a;
    a.name = std::move(name);
    a.type = Type::Continuous;
    return a;
}

Dataset::Dataset(std::vector<Attribute> attributes, QStringList classes)
    : m_attributes(std::move(attributes)), m_classes(std::move(classes)),
      m_x(0, static_cast<Eigen::Index>(m_attributes.size()))
{
}

void Dataset::resize(int n)
{
    m_x.resize(n, attributeCount());
    m_y = Eigen::VectorXi::Zero(n);
    m_w = Eigen::VectorXd::Ones(n);
}

void Dataset::setCase(int i, const float* row, int cls, double weight)
{
    for (int a = 0; a < attributeCount(); ++a)
        m_x(i, a) = row[a];
    m_y(i) = cls;
    m_w(i) = weight;
}

RowMatrix toRows(const Eigen::MatrixXf& x)
{
    // In blocks of rows, so that both the columns read and the rows written stay in the cache.
    RowMatrix out(x.rows(), x.cols());
    constexpr Eigen::Index kBlock = 256;
    for (Eigen::Index from = 0; from < x.rows(); from += kBlock) {
        const Eigen::Index to = std::min(x.rows(), from + kBlock);
        for (Eigen::Index a = 0; a < x.cols(); ++a) {
            const float* col = x.col(a).data();
            for (Eigen::Index i = from; i < to; ++i)
                out.data()[i * x.cols() + a] = col[i];
        }
    }
    return out;
}

Eigen::VectorXd Dataset::classWeights() const
{
    Eigen::VectorXd c = Eigen::VectorXd::Zero(classCount());
    for (int i = 0; i < size(); ++i)
        c(m_y(i)) += m_w(i);
    return c;
}

namespace {

using Rows = RowMatrix;

size_t hashRow(const Dataset& d, const Rows& x, int i)
{
    size_t h = static_cast<size_t>(d.cls(i)) * 0x9E3779B97F4A7C15ull;
    const float* r = x.row(i).data();
    for (int a = 0; a < d.attributeCount(); ++a) {
        const float v = r[a];
        quint32 bits = 0;
        if (!isMissing(v))
            std::memcpy(&bits, &v, sizeof bits);
        else
            bits = 0x7fc00000u;
        h = (h ^ bits) * 0x100000001B3ull;
    }
    return h;
}

bool sameRow(const Dataset& d, const Rows& x, int i, int j)
{
    if (d.cls(i) != d.cls(j))
        return false;
    const float* ri = x.row(i).data();
    const float* rj = x.row(j).data();
    for (int a = 0; a < d.attributeCount(); ++a) {
        const float u = ri[a], v = rj[a];
        if (!(u == v || (isMissing(u) && isMissing(v))))
            return false;
    }
    return true;
}

} // namespace

std::vector<int> Dataset::firstIdentical() const
{
    std::unordered_multimap<size_t, int> seen;
    seen.reserve(static_cast<size_t>(size()));
    std::vector<int> first(static_cast<size_t>(size()));
    const Rows x = toRows(m_x); // one case per row: hashing and comparing read it in order
    for (int i = 0; i < size(); ++i) {
        const size_t h = hashRow(*this, x, i);
        int found = -1;
        auto range = seen.equal_range(h);
        for (auto it = range.first; it != range.second; ++it)
            if (sameRow(*this, x, it->second, i)) {
                found = it->second;
                break;
            }
        if (found < 0) {
            found = i;
            seen.emplace(h, i);
        }
        first[static_cast<size_t>(i)] = found;
    }
    return first;
}

Dataset Dataset::compact() const
{
    std::vector<int> all(static_cast<size_t>(size()));
    for (int i = 0; i < size(); ++i)
        all[static_cast<size_t>(i)] = i;
    return compactSubset(all, firstIdentical());
}

Dataset Dataset::compactSubset(const std::vector<int>& rows, const std::vector<int>& first) const
{
    // A group's case is its first listed member; weights are summed in the listed order (as compact()
    // of the subset would: its first-seen order is the listed order).
    std::vector<int> at(static_cast<size_t>(size()), -1); // group (its first case) -> index in the result
    std::vector<int> keep;
    std::vector<double> weight;
    for (int i : rows) {
        int& found = at[static_cast<size_t>(first[static_cast<size_t>(i)])];
        if (found < 0) {
            found = static_cast<int>(keep.size());
            keep.push_back(i);
            weight.push_back(0);
        }
        weight[static_cast<size_t>(found)] += m_w(i);
    }
    Dataset out = subset(keep);
    for (int k = 0; k < out.size(); ++k)
        out.m_w(k) = weight[static_cast<size_t>(k)];
    return out;
}

Dataset Dataset::subset(const std::vector<int>& rows) const
{
    Dataset out(m_attributes, m_classes);
    const int n = static_cast<int>(rows.size());
    out.resize(n);
    // Column by column: the matrix is stored by column, so this reads and writes memory in order.
    for (int a = 0; a < attributeCount(); ++a) {
        const float* from = m_x.col(a).data();
        float* to = out.m_x.col(a).data();
        for (int k = 0; k < n; ++k)
            to[k] = from[rows[static_cast<size_t>(k)]];
    }
    for (int k = 0; k < n; ++k) {
        const int i = rows[static_cast<size_t>(k)];
        out.m_y(k) = m_y(i);
        out.m_w(k) = m_w(i);
    }
    return out;
}

} // namespace ts::learn
