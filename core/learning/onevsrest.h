#pragma once
// OneVsRest: Show Me's way of learning several activities at once, for data whose cases each have one
// class (class 0 = "none of them", e.g. the idle slices of a public data set): one boosted model per
// activity, it against everything else, weighted as Show Me weighs it (showme::weightActivity), each
// answering with its confidence; the moment's answer is
// showme::decide() over them, exactly as the live Recogniser decides.

#include "core/learning/boostedmodel.h"

#include <vector>

namespace ts::learn {

class OneVsRest
{
public:
    /// One model per class 1..k-1 of data. A class with no case in data gets no model (confidence 0).
    static Result<OneVsRest> train(const Dataset& data, const BoostOptions& options,
                                   const TrainControl* control = nullptr,
                                   std::vector<TrainReport>* reports = nullptr);
    /// train() on data already compacted (Dataset::compact or compactSubset): the same models.
    static Result<OneVsRest> trainCompacted(const Dataset& data, const BoostOptions& options,
                                            const TrainControl* control = nullptr,
                                            std::vector<TrainReport>* reports = nullptr);

    /// Per activity (class 1..k-1, in that order): its confidence for the case.
    void confidences(const float* row, std::vector<double>& out) const;
    /// The class: 1 + showme::decide(confidences), or 0 when no activity is recognised.
    int predict(const float* row, std::vector<double>* confidences = nullptr) const;

    int activityCount() const { return static_cast<int>(m_models.size()); }
    /// Null for an activity that had no examples.
    const BoostedModel* model(int activity) const;
    /// Rules in the activity's model, every trial counted.
    int ruleCount(int activity) const;

private:
    std::vector<std::optional<BoostedModel>> m_models;
};

} // namespace ts::learn
