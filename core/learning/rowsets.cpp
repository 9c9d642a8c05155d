#include "learning/rowsets.h"

#include <cstring>

namespace ts::learn::detail {

RowSets::RowSets(const Dataset& data)
    : m_data(data), m_rows(static_cast<size_t>(data.size())), m_words((m_rows + 63) / 64)
{
    // Discrete attributes: one set per value, made at once (every rule set tests most of them).
    for (int a = 0; a < data.attributeCount(); ++a) {
        const Attribute& attr = data.attributes()[static_cast<size_t>(a)];
        m_valueSets.emplace_back();
        if (!attr.isDiscrete())
            continue;
        auto& sets = m_valueSets.back();
        sets.assign(static_cast<size_t>(attr.values.size()), std::vector<uint64_t>(m_words, 0));
        const float* col = data.x().col(a).data();
        for (size_t k = 0; k < m_rows; ++k) {
            const float v = col[k];
            if (v >= 0 && v < static_cast<float>(sets.size()))
                sets[static_cast<size_t>(v)][k / 64] |= uint64_t{1} << (k % 64);
        }
    }
}

namespace {
template <typename Test> void fill(std::vector<uint64_t>& set, const float* col, size_t n, Test test)
{
    for (size_t word = 0; word < set.size(); ++word) {
        uint64_t bits = 0;
        const size_t from = word * 64, to = std::min(n, from + 64);
        for (size_t k = from; k < to; ++k)
            bits |= uint64_t{test(col[k])} << (k - from);
        set[word] = bits;
    }
}
} // namespace

const std::vector<uint64_t>& RowSets::holds(const Condition& c) const
{
    if (c.op == Condition::Op::Equal) {
        const auto& sets = m_valueSets[static_cast<size_t>(c.attribute)];
        const int v = static_cast<int>(c.value);
        if (v >= 0 && v < static_cast<int>(sets.size()))
            return sets[static_cast<size_t>(v)];
    }
    uint32_t bits = 0;
    std::memcpy(&bits, &c.value, sizeof bits);
    const uint64_t key = (static_cast<uint64_t>(c.attribute) << 34) | (static_cast<uint64_t>(c.op) << 32) | bits;
    const std::lock_guard<std::mutex> hold(m_lock);
    auto [it, made] = m_conditionSets.try_emplace(key);
    if (!made)
        return it->second;
    std::vector<uint64_t>& set = it->second;
    set.assign(m_words, 0);
    const float* col = m_data.x().col(c.attribute).data();
    switch (c.op) { // an unknown value (NaN) compares false: it satisfies no condition
    case Condition::Op::Equal: fill(set, col, m_rows, [v = c.value](float x) { return x == v; }); break;
    case Condition::Op::AtMost: fill(set, col, m_rows, [v = c.value](float x) { return x <= v; }); break;
    case Condition::Op::Above: fill(set, col, m_rows, [v = c.value](float x) { return x > v; }); break;
    }
    return set;
}

} // namespace ts::learn::detail
