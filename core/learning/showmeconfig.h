#pragma once
// The one configuration Show Me learns and recognises with in the window, and what `teachshow evaluate`
// judges by default: one boosted rule-set model per activity (it against everything else); an activity
// is happening when its confidence is above 50 %; where one answer is needed for a moment (a slice of
// the evaluation, "what am I doing now?") the most confident recognised activity wins, a tie going to
// the one listed first, and when none is recognised the answer is "none of them".
// Each activity's examples are weighted up when they are rare (weightActivity). The Recogniser, the
// ActivityTrainer and the evaluation all read it from here.

#include "core/learning/boostedmodel.h"
#include "core/learning/features.h"

#include <algorithm>
#include <vector>

namespace ts::learn::showme {

constexpr double kThreshold = 0.5;
/// The most rules an activity's model has, every trial counted: what a carer can read in "Read the rules".
constexpr int kMaxRules = 30;

inline bool recognised(double confidence)
{
    return confidence > kThreshold;
}

/// A branch of a tree needs at least this share of the examples' weight (and 2 cases): on 28 days of
/// slices about 40, while a demonstration of minutes keeps the 2 cases of C4.5 (decision 171).
constexpr double kMinCasesShare = 0.001;

/// How each activity's model is learnt: 10 boosting trials of rule sets, pruned to a readable size.
inline BoostOptions boostOptions()
{
    BoostOptions o;
    o.trials = 10;
    o.trees = false;
    o.globalPruning = true;
    o.maxRules = kMaxRules;
    o.tree.minCasesShare = kMinCasesShare;
    return o;
}

/// An activity's examples count up to this many times more, towards as much weight as everything else.
constexpr double kMaxUpWeight = 8;

/// Weights a yes/no data set (class 1 = the activity) as Show Me learns it: rare activities' examples
/// count more (up to kMaxUpWeight times), so they are not drowned by the rest (decisions 86, 172).
inline void weightActivity(Dataset& binary)
{
    const Eigen::VectorXd perClass = binary.classWeights();
    if (perClass.size() != 2 || perClass(1) <= 0)
        return;
    const double up = std::clamp(perClass(0) / perClass(1), 1.0, kMaxUpWeight);
    for (int i = 0; i < binary.size(); ++i)
        if (binary.cls(i) == 1)
            binary.setWeight(i, binary.weight(i) * up);
}

/// The features for examples spanning `days` calendar days (see features.h).
inline FeatureOptions featureOptions(int days)
{
    return features::forSpan(days);
}

/// The single answer for a moment: the index of the most confident recognised activity (the first on a
/// tie), or -1 when none is above the threshold.
inline int decide(const std::vector<double>& confidences)
{
    int best = -1;
    for (size_t a = 0; a < confidences.size(); ++a)
        if (recognised(confidences[a]) &&
            (best < 0 || confidences[a] > confidences[static_cast<size_t>(best)]))
            best = static_cast<int>(a);
    return best;
}

} // namespace ts::learn::showme
