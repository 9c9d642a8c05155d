#include "learning/ruleset.h"

#include "learning/pessimistic.h"

#include <QJsonArray>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>

namespace ts::learn {

namespace {

struct Path
{
    std::vector<Condition> conditions;
    int cls = 0;
};

void collectPaths(const DecisionTree& tree, int node, std::vector<Condition>& stack, std::vector<Path>& out)
{
    const TreeNode& n = tree.nodes()[static_cast<size_t>(node)];
    if (n.isLeaf()) {
        if (n.weight > 0)
            out.push_back({stack, n.cls});
        return;
    }
    for (size_t b = 0; b < n.children.size(); ++b) {
        Condition c;
        c.attribute = n.attribute;
        if (n.continuous) {
            c.op = b == 0 ? Condition::Op::AtMost : Condition::Op::Above;
            c.value = n.threshold;
        } else {
            c.op = Condition::Op::Equal;
            c.value = static_cast<float>(b);
        }
        stack.push_back(c);
        collectPaths(tree, n.children[b], stack, out);
        stack.pop_back();
    }
}

double errorRate(double n, double correct, double cf)
{
    if (n <= 0)
        return 1.0;
    const double e = n - correct;
    return (e + extraErrors(n, e, cf)) / n;
}

/// Drops conditions greedily while the pessimistic error rate does not grow; fills the statistics.
Rule simplify(const Path& path, const Dataset& data, const RowMatrix& rows, const std::vector<int>& active,
              const Eigen::VectorXd& w, double cf, std::vector<uint64_t>& masks)
{
    const int c = std::min<int>(static_cast<int>(path.conditions.size()), 64);
    const size_t n = active.size();
    masks.assign(n, 0);
    for (int j = 0; j < c; ++j) {
        const Condition& cond = path.conditions[static_cast<size_t>(j)];
        for (size_t k = 0; k < n; ++k)
            if (!cond.holds(rows.row(active[k]).data()))
                masks[k] |= uint64_t{1} << j;
    }
    uint64_t dropped = 0;
    std::array<double, 64> extraN{}, extraK{};
    double baseN = 0, baseK = 0;
    for (;;) {
        extraN.fill(0);
        extraK.fill(0);
        baseN = baseK = 0;
        for (size_t k = 0; k < n; ++k) {
            const uint64_t eff = masks[k] & ~dropped;
            const int i = active[k];
            const double wi = w(i);
            const bool right = data.cls(i) == path.cls;
            if (eff == 0) {
                baseN += wi;
                baseK += right ? wi : 0;
            } else if ((eff & (eff - 1)) == 0) {
                const int j = std::countr_zero(eff);
                extraN[static_cast<size_t>(j)] += wi;
                extraK[static_cast<size_t>(j)] += right ? wi : 0;
            }
        }
        if (std::popcount(dropped) >= c)
            break;
        const double current = errorRate(baseN, baseK, cf);
        int best = -1;
        double bestRate = current + 1e-12;
        for (int j = 0; j < c; ++j) {
            if (dropped & (uint64_t{1} << j))
                continue;
            const double r = errorRate(baseN + extraN[static_cast<size_t>(j)],
                                       baseK + extraK[static_cast<size_t>(j)], cf);
            if (r <= bestRate) {
                bestRate = r;
                best = j;
            }
        }
        if (best < 0)
            break;
        dropped |= uint64_t{1} << best;
    }
    Rule rule;
    rule.cls = path.cls;
    for (int j = 0; j < c; ++j)
        if (!(dropped & (uint64_t{1} << j)))
            rule.conditions.push_back(path.conditions[static_cast<size_t>(j)]);
    rule.covered = baseN;
    rule.correct = baseK;
    rule.confidence = (baseK + 1) / (baseN + 2);
    return rule;
}

bool sameConditions(const Rule& a, const Rule& b)
{
    if (a.cls != b.cls || a.conditions.size() != b.conditions.size())
        return false;
    for (size_t i = 0; i < a.conditions.size(); ++i) {
        const Condition& x = a.conditions[i];
        const Condition& y = b.conditions[i];
        if (x.attribute != y.attribute || x.op != y.op || x.value != y.value)
            return false;
    }
    return true;
}

} // namespace

RuleSet RuleSet::fromTree(const DecisionTree& tree, const Dataset& data, const RowMatrix& rows,
                          const Eigen::VectorXd& weights, double cf)
{
    RuleSet set;
    set.m_classes = data.classCount();
    std::vector<int> active;
    double total = 0;
    Eigen::VectorXd prior = Eigen::VectorXd::Zero(data.classCount());
    for (int i = 0; i < data.size(); ++i)
        if (weights(i) > 0) {
            active.push_back(i);
            total += weights(i);
            prior(data.cls(i)) += weights(i);
        }
    if (total > 0)
        prior /= total;

    std::vector<Path> paths;
    std::vector<Condition> stack;
    if (!tree.nodes().empty() && !tree.nodes().front().isLeaf())
        collectPaths(tree, 0, stack, paths);

    // Simplify each path; keep rules that beat their class's prior and are not repeats.
    std::vector<Rule> candidates;
    std::vector<uint64_t> masks;
    for (const Path& p : paths) {
        Rule r = simplify(p, data, rows, active, weights, cf, masks);
        if (r.covered <= 0 || r.confidence <= prior(r.cls))
            continue;
        bool repeat = false;
        for (const Rule& q : candidates)
            repeat = repeat || sameConditions(q, r);
        if (!repeat)
            candidates.push_back(std::move(r));
    }

    // Per class, most confident first: keep a rule while it adds more true than false positives.
    std::stable_sort(candidates.begin(), candidates.end(), [](const Rule& a, const Rule& b) {
        return a.confidence != b.confidence ? a.confidence > b.confidence : a.covered > b.covered;
    });
    std::vector<char> coveredByClass(active.size() * static_cast<size_t>(data.classCount()), 0);
    std::vector<char> coveredAny(active.size(), 0);
    for (Rule& r : candidates) {
        double tp = 0, fp = 0;
        std::vector<size_t> newly;
        for (size_t k = 0; k < active.size(); ++k) {
            char& seen = coveredByClass[k * static_cast<size_t>(data.classCount()) + static_cast<size_t>(r.cls)];
            if (seen || !r.fires(rows.row(active[k]).data()))
                continue;
            newly.push_back(k);
            (data.cls(active[k]) == r.cls ? tp : fp) += weights(active[k]);
        }
        if (tp <= fp)
            continue;
        for (size_t k : newly) {
            coveredByClass[k * static_cast<size_t>(data.classCount()) + static_cast<size_t>(r.cls)] = 1;
            coveredAny[k] = 1;
        }
        set.m_rules.push_back(std::move(r));
    }

    // The default class: the commonest among the cases no rule covers (else the commonest overall).
    Eigen::VectorXd rest = Eigen::VectorXd::Zero(data.classCount());
    for (size_t k = 0; k < active.size(); ++k)
        if (!coveredAny[k])
            rest(data.cls(active[k])) += weights(active[k]);
    if (rest.sum() <= 0)
        rest = prior;
    Eigen::Index def = 0;
    rest.maxCoeff(&def);
    set.m_default = static_cast<int>(def);
    const double restSum = rest.sum();
    set.m_defaultConfidence = (rest(def) + 1) / (restSum + 2);
    if (set.m_rules.empty() && total > 0) {
        set.m_default = static_cast<int>(def);
        set.m_defaultConfidence = (prior(def) * total + 1) / (total + 2);
    }
    return set;
}

Vote RuleSet::classify(const float* row, std::vector<int>* fired) const
{
    std::array<double, kMaxClasses> sum{};
    std::array<int, kMaxClasses> count{};
    bool any = false;
    for (size_t r = 0; r < m_rules.size(); ++r) {
        const Rule& rule = m_rules[r];
        if (!rule.fires(row))
            continue;
        any = true;
        sum[static_cast<size_t>(rule.cls)] += rule.confidence;
        ++count[static_cast<size_t>(rule.cls)];
        if (fired)
            fired->push_back(static_cast<int>(r));
    }
    if (!any)
        return {m_default, m_defaultConfidence, true};
    Vote v;
    double best = -1;
    for (int c = 0; c < m_classes && c < kMaxClasses; ++c)
        if (count[static_cast<size_t>(c)] > 0) {
            const double mean = sum[static_cast<size_t>(c)] / count[static_cast<size_t>(c)];
            if (mean > best) {
                best = mean;
                v.cls = c;
            }
        }
    v.confidence = best;
    return v;
}

QString RuleSet::describe(const Rule& rule, const std::vector<Attribute>& attributes, const QStringList& classes)
{
    QStringList parts;
    for (const Condition& c : rule.conditions) {
        const Attribute& a = attributes[static_cast<size_t>(c.attribute)];
        switch (c.op) {
        case Condition::Op::Equal: {
            const int v = static_cast<int>(c.value);
            const QString word = v >= 0 && v < a.values.size() ? a.values[v] : QString::number(c.value);
            parts << QStringLiteral("%1 = %2").arg(a.name, word);
            break;
        }
        case Condition::Op::AtMost: parts << QStringLiteral("%1 <= %2").arg(a.name).arg(c.value); break;
        case Condition::Op::Above: parts << QStringLiteral("%1 > %2").arg(a.name).arg(c.value); break;
        }
    }
    const QString then = rule.cls < classes.size() ? classes[rule.cls] : QString::number(rule.cls);
    const QString pct = QString::number(qRound(rule.confidence * 100));
    if (parts.isEmpty())
        return QStringLiteral("ALWAYS %1 [%2%]").arg(then, pct);
    return QStringLiteral("IF %1 THEN %2 [%3%]").arg(parts.join(QStringLiteral(" AND ")), then, pct);
}

QStringList RuleSet::describeAll(const std::vector<Attribute>& attributes, const QStringList& classes) const
{
    QStringList out;
    for (const Rule& r : m_rules)
        out << describe(r, attributes, classes);
    const QString def = m_default < classes.size() ? classes[m_default] : QString::number(m_default);
    out << QStringLiteral("OTHERWISE %1 [%2%]").arg(def).arg(qRound(m_defaultConfidence * 100));
    return out;
}

QJsonObject RuleSet::toJson() const
{
    QJsonArray rules;
    for (const Rule& r : m_rules) {
        QJsonArray conds;
        for (const Condition& c : r.conditions)
            conds.append(QJsonArray{c.attribute, static_cast<int>(c.op), static_cast<double>(c.value)});
        rules.append(QJsonObject{{QStringLiteral("if"), conds},
                                 {QStringLiteral("then"), r.cls},
                                 {QStringLiteral("covered"), r.covered},
                                 {QStringLiteral("correct"), r.correct},
                                 {QStringLiteral("confidence"), r.confidence}});
    }
    return QJsonObject{{QStringLiteral("rules"), rules},
                       {QStringLiteral("default"), m_default},
                       {QStringLiteral("defaultConfidence"), m_defaultConfidence}};
}

bool RuleSet::fromJson(const QJsonObject& o, int attributeCount, int classCount, RuleSet& out)
{
    out = RuleSet();
    out.m_classes = classCount;
    out.m_default = o.value(QStringLiteral("default")).toInt(-1);
    out.m_defaultConfidence = o.value(QStringLiteral("defaultConfidence")).toDouble(-1);
    if (out.m_default < 0 || out.m_default >= classCount || out.m_defaultConfidence < 0)
        return false;
    for (const QJsonValue& rv : o.value(QStringLiteral("rules")).toArray()) {
        const QJsonObject ro = rv.toObject();
        Rule r;
        r.cls = ro.value(QStringLiteral("then")).toInt(-1);
        r.covered = ro.value(QStringLiteral("covered")).toDouble();
        r.correct = ro.value(QStringLiteral("correct")).toDouble();
        r.confidence = ro.value(QStringLiteral("confidence")).toDouble(-1);
        if (r.cls < 0 || r.cls >= classCount || r.confidence < 0 || r.confidence > 1)
            return false;
        for (const QJsonValue& cv : ro.value(QStringLiteral("if")).toArray()) {
            const QJsonArray ca = cv.toArray();
            if (ca.size() != 3)
                return false;
            Condition c;
            c.attribute = ca[0].toInt(-1);
            const int op = ca[1].toInt(-1);
            c.value = static_cast<float>(ca[2].toDouble());
            if (c.attribute < 0 || c.attribute >= attributeCount || op < 0 || op > 2)
                return false;
            c.op = static_cast<Condition::Op>(op);
            r.conditions.push_back(c);
        }
        out.m_rules.push_back(std::move(r));
    }
    return true;
}

} // namespace ts::learn
