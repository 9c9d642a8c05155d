#pragma once
// BoostedModel: C5.0-style boosting of C4.5 rule sets, the model Show Me learns per activity and
// `teachshow evaluate` learns with k classes.
//
// All cases start with weight 1 (their count after Dataset::compact()). After each trial the
// misclassified cases' share of the weight moves half-way towards one half; boosting stops early when
// a trial's error is tiny (it cannot improve), at or above one half, or the trial learnt nothing.
// Each trial votes for its class with its confidence; the reported confidence is the winner's share
// of the votes (with a single trial, that trial's own confidence).

#include "core/learning/compiledrules.h"
#include "core/learning/control.h"
#include "core/learning/dataset.h"
#include "core/learning/ruleset.h"
#include "core/util/result.h"

#include <QJsonObject>

namespace ts::learn {

struct BoostOptions
{
    int trials = 10;
    TreeOptions tree;
    /// Boost the trees themselves instead of their rule sets (C5.0's default form). Faster to train,
    /// used by `teachshow evaluate`; such a model has no rules to show and is not saved.
    bool trees = false;
    /// Prune each trial's rule set as a whole (C5.0's global pruning, globalprune.h).
    bool globalPruning = false;
    /// The most rules the whole model may have (0: no limit); boosting stops when they are used up.
    int maxRules = 0;
};

struct FiredRule
{
    int trial = 0;
    int rule = -1; ///< -1: the trial's default class
};

struct Prediction
{
    int cls = 0;
    double confidence = 0;        ///< the winner's share of the votes
    Eigen::VectorXd share;        ///< every class's share (sums to 1)
    std::vector<FiredRule> fired; ///< filled when asked for
};

struct TrainReport
{
    int trialsRun = 0;          ///< trials kept in the model
    std::vector<double> errors; ///< weighted training error of each trial grown
    QString stopReason;         ///< why boosting stopped before the trial limit, in words
};

class BoostedModel
{
public:
    /// Trains on data (compacting it first). Fails with a plain reason when there is nothing to learn
    /// from or the run was cancelled.
    static Result<BoostedModel> train(const Dataset& data, const BoostOptions& options = {},
                                      const TrainControl* control = nullptr, TrainReport* report = nullptr);
    /// Trains on data taken as it is (compact it first for speed; weights count as copies), with `rows`
    /// its cases one per row and `bins` its thresholds (options.tree.maxThresholds): what several models
    /// on the same cases (one per activity) make once and share; `sets`, when given, the rule conditions'
    /// row sets of the same cases (rowsets.h; else made once for this model's trials).
    static Result<BoostedModel> trainPrepared(const Dataset& data, const RowMatrix& rows,
                                              const ThresholdBins& bins, const BoostOptions& options,
                                              const TrainControl* control = nullptr,
                                              TrainReport* report = nullptr,
                                              const detail::RowSets* sets = nullptr);

    Prediction predict(const float* row, bool withRules = false) const;
    /// Just the winning class (no allocation).
    int predictClass(const float* row) const;
    /// Vote share of one class, allocation-free (the recogniser's hot path).
    double shareOf(int cls, const float* row, std::vector<FiredRule>* fired = nullptr) const;

    const std::vector<Attribute>& attributes() const { return m_attributes; }
    const QStringList& classes() const { return m_classes; }
    const std::vector<RuleSet>& trials() const { return m_trials; }
    int trialCount() const { return static_cast<int>(m_trees.empty() ? m_trials.size() : m_trees.size()); }
    int ruleCount() const;

    /// Every trial's rules in plain words, "Trial 1:" headed when boosted.
    QStringList rulesText() const;
    QString describe(const FiredRule& f) const;

    /// The rules as a person reads them ("Read the rules"), translated: every rule of every trial once (a
    /// rule a later trial repeats, with its own confidence, is the first one's line), then one
    /// "OTHERWISE ..." line: what the trials' defaults together answer when no rule fits.
    QStringList readableRules() const;
    /// The lines of readableRules() that decide the answer for `row` ("Why?"): the fitting rules for the
    /// class that wins, or the OTHERWISE line when none of them speaks for it.
    QStringList decidingRules(const float* row) const;

    QJsonObject toJson() const;
    static Result<BoostedModel> fromJson(const QJsonObject& o);

private:
    void tally(const float* row, double* votes, std::vector<FiredRule>* fired) const;
    /// Class names in the person's language ("not %1" for the other class of an activity's model).
    QStringList shownClasses() const;
    /// The class the defaults of all trials give, and its share of their votes.
    std::pair<int, double> defaultAnswer() const;
    /// Index into readableRules() of trial t's rule r (repeats share the first one's line).
    std::vector<std::vector<int>> lineOfRule() const;

    std::vector<Attribute> m_attributes;
    QStringList m_classes;
    std::vector<RuleSet> m_trials;
    std::vector<DecisionTree> m_trees; ///< the tree form (BoostOptions::trees)
    CompiledRules m_compiled;          ///< m_trials flattened: what tally() uses when no rules are asked for
};

} // namespace ts::learn
