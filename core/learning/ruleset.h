#pragma once
// RuleSet: the rules read off a C4.5 tree (C4.5rules), the form a person can check.
//
// Each path of the tree becomes a rule; conditions are dropped greedily while the rule's pessimistic
// error on the training cases does not grow; rules with no lift over their class's prior are dropped;
// per class, rules are kept (most confident first) while they add more true than false positives; a
// default class covers the rest; optionally the whole set is then pruned (globalprune.h). A rule's confidence
// is the Laplace ratio (correct+1)/(covered+2). To classify, every rule that fires votes with its confidence;
// the class with the highest mean wins; when none fires, the default class does.

#include "core/learning/dataset.h"
#include "core/learning/tree.h"
#include "core/util/result.h"

#include <QJsonObject>
#include <vector>

namespace ts::learn {

namespace detail {
class RowSets;
}

struct Condition
{
    enum class Op { Equal, AtMost, Above };
    int attribute = 0;
    Op op = Op::Equal;
    float value = 0;

    /// An unknown value satisfies no condition.
    bool holds(const float* row) const
    {
        const float v = row[attribute];
        if (isMissing(v))
            return false;
        switch (op) {
        case Op::Equal:
            return v == value;
        case Op::AtMost:
            return v <= value;
        case Op::Above:
            return v > value;
        }
        return false;
    }
};

struct Rule
{
    std::vector<Condition> conditions;
    int cls = 0;
    double covered = 0;    ///< training weight the rule covers
    double correct = 0;    ///< of which in its class
    double confidence = 0; ///< Laplace: (correct + 1) / (covered + 2)

    bool fires(const float* row) const
    {
        for (const Condition& c : conditions)
            if (!c.holds(row))
                return false;
        return true;
    }
};

/// The most classes a rule set votes among (votes are tallied on the stack).
constexpr int kMaxClasses = 64;

struct Vote
{
    int cls = 0;
    double confidence = 0;
    bool byDefault = false;
};

/// The one voting rule (classify(), the training votes and CompiledRules use it): given, per class, the
/// sum of the confidences of the rules that fired and their count, the class with the highest mean wins
/// (the lowest class on a tie); when none fired, the default.
inline Vote meanVote(const double* sum, const int* count, int classes, int defaultClass,
                     double defaultConfidence)
{
    Vote v{defaultClass, defaultConfidence, true};
    double best = -1;
    for (int c = 0; c < classes; ++c)
        if (count[c] > 0 && sum[c] / count[c] > best) {
            best = sum[c] / count[c];
            v = {c, best, false};
        }
    return v;
}

class RuleSet
{
public:
    /// Rules from a tree grown on `data` with case weights `weights`.
    /// `rows` is data.x() one case per row (see RowMatrix). `trainingVotes`, when given, receives the
    /// rule set's vote on every case of data (what classify() would answer, found much faster).
    /// With globalPruning the set is then pruned as a whole (globalprune.h), to at most `budget` rules
    /// when budget > 0. `shared` (made from data) holds the conditions' row sets for every rule set on the
    /// same rows (rowsets.h); without it they are made here.
    static RuleSet fromTree(const DecisionTree& tree, const Dataset& data, const RowMatrix& rows,
                            const Eigen::VectorXd& weights, double cf,
                            std::vector<Vote>* trainingVotes = nullptr, bool globalPruning = false,
                            int budget = 0, const detail::RowSets* shared = nullptr);

    /// The winning class and its mean confidence; `fired` (if given) receives the firing rules' indices.
    Vote classify(const float* row, std::vector<int>* fired = nullptr) const;

    const std::vector<Rule>& rules() const { return m_rules; }
    int defaultClass() const { return m_default; }
    double defaultConfidence() const { return m_defaultConfidence; }
    int classCount() const { return m_classes; }

    /// "IF Microwave = On AND Kettle = Off THEN Preparing food [80%]".
    static QString describe(const Rule& rule, const std::vector<Attribute>& attributes,
                            const QStringList& classes);
    QStringList describeAll(const std::vector<Attribute>& attributes, const QStringList& classes) const;

    QJsonObject toJson() const;
    /// Fails (returns false) on a malformed object or one that does not fit the attribute count.
    /// Reads what toJson() wrote; the reason in words when it is damaged.
    static Result<RuleSet> fromJson(const QJsonObject& o, int attributeCount, int classCount);

private:
    std::vector<Rule> m_rules;
    int m_default = 0;
    double m_defaultConfidence = 0.5;
    int m_classes = 0;
};

} // namespace ts::learn
