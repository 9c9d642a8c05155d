#include "learning/rowsets.h"

#include <algorithm>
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
/// 64 rows at a time: the tests into bytes (a loop the compiler vectorises), then 8 bytes of 0/1 packed
/// into one byte of the word by a multiplication.
template <typename Test> void fill(std::vector<uint64_t>& set, const float* col, size_t n, Test test)
{
    alignas(8) uint8_t byte[64];
    for (size_t word = 0; word < set.size(); ++word) {
        const size_t from = word * 64, count = std::min<size_t>(64, n - from);
        for (size_t j = 0; j < count; ++j)
            byte[j] = test(col[from + j]) ? 1 : 0;
        for (size_t j = count; j < 64; ++j)
            byte[j] = 0;
        uint64_t bits = 0;
        for (size_t g = 0; g < 8; ++g) {
            uint64_t eight = 0;
            std::memcpy(&eight, byte + 8 * g, 8);
            // Byte j of `eight` (0 or 1) lands on bit 56 + j; little-endian byte order is row order.
            bits |= ((eight * 0x0102040810204080ull) >> 56) << (8 * g);
        }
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
