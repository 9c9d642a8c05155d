#include "core/learning/rowsets.h"

#include <algorithm>
#ifdef __SSE2__
#include <emmintrin.h>
#endif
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
/// Four rows per comparison where SSE2 is there (every x86-64): a packed compare and its sign mask.
/// NaN compares false in both forms, so an unknown value satisfies no condition either way.
template <typename Test, typename Packed>
void fill(std::vector<uint64_t>& set, const float* col, size_t n, Test test, [[maybe_unused]] Packed packed)
{
    for (size_t word = 0; word < set.size(); ++word) {
        const size_t from = word * 64, count = std::min<size_t>(64, n - from);
        uint64_t bits = 0;
        size_t j = 0;
#ifdef __SSE2__
        for (; j + 4 <= count; j += 4)
            bits |= static_cast<uint64_t>(_mm_movemask_ps(packed(_mm_loadu_ps(col + from + j)))) << j;
#endif
        for (; j < count; ++j)
            bits |= uint64_t{test(col[from + j])} << j;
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
    const uint64_t key =
        (static_cast<uint64_t>(c.attribute) << 34) | (static_cast<uint64_t>(c.op) << 32) | bits;
    const std::lock_guard<std::mutex> hold(m_lock);
    auto [it, made] = m_conditionSets.try_emplace(key);
    if (!made)
        return it->second;
    std::vector<uint64_t>& set = it->second;
    set.assign(m_words, 0);
    const float* col = m_data.x().col(c.attribute).data();
    const float v = c.value;
#ifdef __SSE2__
    const __m128 vs = _mm_set1_ps(v);
    const auto eq = [vs](__m128 x) { return _mm_cmpeq_ps(x, vs); };
    const auto atMost = [vs](__m128 x) { return _mm_cmple_ps(x, vs); };
    const auto above = [vs](__m128 x) { return _mm_cmpgt_ps(x, vs); };
#else
    const auto eq = nullptr, atMost = nullptr, above = nullptr; // no packed form
#endif
    const auto isEqual = [v](float x) { return x == v; };
    const auto isAtMost = [v](float x) { return x <= v; };
    const auto isAbove = [v](float x) { return x > v; };
    switch (c.op) { // an unknown value (NaN) compares false: it satisfies no condition
    case Condition::Op::Equal:
        fill(set, col, m_rows, isEqual, eq);
        break;
    case Condition::Op::AtMost:
        fill(set, col, m_rows, isAtMost, atMost);
        break;
    case Condition::Op::Above:
        fill(set, col, m_rows, isAbove, above);
        break;
    }
    return set;
}

} // namespace ts::learn::detail
