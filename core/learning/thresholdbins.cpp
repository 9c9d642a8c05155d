// ThresholdBins (tree.h): each continuous attribute's candidate thresholds and every case's bin, and every
// attribute's slot per case one case per row, made once per data set for every tree grown on it.
#include "core/learning/tree.h"

#include <algorithm>

namespace ts::learn {

ThresholdBins::ThresholdBins(const Dataset& data, int maxThresholds) : m_rows(data.size())
{
    const int limit = std::clamp(maxThresholds, 1, static_cast<int>(kMissingBin) - 1);
    m_cuts.resize(static_cast<size_t>(data.attributeCount()));
    m_codes.resize(static_cast<size_t>(data.attributeCount()));
    std::vector<float> values;
    for (int a = 0; a < data.attributeCount(); ++a) {
        if (data.attributes()[static_cast<size_t>(a)].isDiscrete())
            continue;
        const float* col = data.x().col(a).data();
        values.clear();
        for (int i = 0; i < data.size(); ++i)
            if (!isMissing(col[i]))
                values.push_back(col[i]);
        std::sort(values.begin(), values.end()); // once: the distinct values and the quantiles come from it
        std::vector<float>& cuts = m_cuts[static_cast<size_t>(a)];
        size_t distinct = values.empty() ? 0 : 1;
        for (size_t i = 1; i < values.size(); ++i)
            distinct += values[i] != values[i - 1];
        if (distinct <= static_cast<size_t>(limit) + 1) {
            // Every boundary between two values: exactly C4.5's candidates.
            for (size_t i = 0; i + 1 < values.size(); ++i)
                if (values[i] != values[i + 1])
                    cuts.push_back(values[i]);
        } else {
            // Cut at the value quantiles of the cases (each cut a value the data holds).
            const std::vector<float>& all = values;
            for (int k = 1; k <= limit; ++k) {
                const float v = all[std::min(all.size() - 1, all.size() * static_cast<size_t>(k) /
                                                                 (static_cast<size_t>(limit) + 1))];
                if ((cuts.empty() || v > cuts.back()) && v < all.back())
                    cuts.push_back(v);
            }
        }
        std::vector<uint16_t>& code = m_codes[static_cast<size_t>(a)];
        code.resize(static_cast<size_t>(data.size()));
        for (int i = 0; i < data.size(); ++i)
            code[static_cast<size_t>(i)] =
                isMissing(col[i]) ? kMissingBin
                                  : static_cast<uint16_t>(std::lower_bound(cuts.begin(), cuts.end(), col[i]) -
                                                          cuts.begin());
    }
    m_attributes = static_cast<size_t>(data.attributeCount());
    for (int a = 0; a < data.attributeCount(); ++a) {
        const Attribute& attr = data.attributes()[static_cast<size_t>(a)];
        const int n = attr.isDiscrete() ? static_cast<int>(attr.values.size()) + 1 : binCount(a) + 1;
        m_slots.push_back(n);
        m_slotOffset.push_back(m_totalSlots);
        m_totalSlots += n;
    }
    m_slotRows.resize(static_cast<size_t>(data.size()) * m_attributes);
    for (int a = 0; a < data.attributeCount(); ++a) {
        const bool discrete = data.attributes()[static_cast<size_t>(a)].isDiscrete();
        const int unknown = m_slots[static_cast<size_t>(a)] - 1;
        const float* col = data.x().col(a).data();
        const uint16_t* code = discrete ? nullptr : m_codes[static_cast<size_t>(a)].data();
        for (int i = 0; i < data.size(); ++i) {
            int slot = unknown;
            if (discrete) {
                const float v = col[i];
                if (v >= 0 && v < static_cast<float>(unknown)) // NaN fails both
                    slot = static_cast<int>(v);
            } else if (code[i] != kMissingBin) {
                slot = code[i];
            }
            m_slotRows[static_cast<size_t>(i) * m_attributes + static_cast<size_t>(a)] =
                static_cast<uint16_t>(slot);
        }
    }
}

} // namespace ts::learn
