#include "learning/dataset.h"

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

Eigen::VectorXd Dataset::classWeights() const
{
    Eigen::VectorXd c = Eigen::VectorXd::Zero(classCount());
    for (int i = 0; i < size(); ++i)
        c(m_y(i)) += m_w(i);
    return c;
}

namespace {

size_t hashRow(const Dataset& d, int i)
{
    size_t h = static_cast<size_t>(d.cls(i)) * 0x9E3779B97F4A7C15ull;
    for (int a = 0; a < d.attributeCount(); ++a) {
        const float v = d.value(i, a);
        quint32 bits = 0;
        if (!isMissing(v))
            std::memcpy(&bits, &v, sizeof bits);
        else
            bits = 0x7fc00000u;
        h = (h ^ bits) * 0x100000001B3ull;
    }
    return h;
}

bool sameRow(const Dataset& d, int i, int j)
{
    if (d.cls(i) != d.cls(j))
        return false;
    for (int a = 0; a < d.attributeCount(); ++a) {
        const float u = d.value(i, a), v = d.value(j, a);
        if (!(u == v || (isMissing(u) && isMissing(v))))
            return false;
    }
    return true;
}

} // namespace

Dataset Dataset::compact() const
{
    std::unordered_multimap<size_t, int> seen;
    seen.reserve(static_cast<size_t>(size()));
    std::vector<int> keep;
    std::vector<double> weight;
    std::vector<int> target(static_cast<size_t>(size()));
    for (int i = 0; i < size(); ++i) {
        const size_t h = hashRow(*this, i);
        int found = -1;
        auto range = seen.equal_range(h);
        for (auto it = range.first; it != range.second; ++it)
            if (sameRow(*this, keep[static_cast<size_t>(it->second)], i)) {
                found = it->second;
                break;
            }
        if (found < 0) {
            found = static_cast<int>(keep.size());
            keep.push_back(i);
            weight.push_back(0);
            seen.emplace(h, found);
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
    for (int k = 0; k < n; ++k) {
        const int i = rows[static_cast<size_t>(k)];
        out.m_x.row(k) = m_x.row(i);
        out.m_y(k) = m_y(i);
        out.m_w(k) = m_w(i);
    }
    return out;
}

} // namespace ts::learn
