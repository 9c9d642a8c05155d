#include "learning/ruleset.h"

#include "learning/casebits.h"
#include "learning/globalprune.h"
#include "learning/pessimistic.h"
#include "util/words.h"

#include <QJsonArray>
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <functional>
#include <unordered_map>

namespace ts::learn {

using detail::CaseBits;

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
Rule simplify(const Path& path, const CaseBits& bits, double cf, std::vector<uint64_t>& coverage)
{
    const size_t W = bits.words();
    std::vector<const std::vector<uint64_t>*> sets;
    for (const Condition& c : path.conditions)
        sets.push_back(&bits.holds(c));
    // By position j of the path: prefix(j) = cases meeting the kept conditions before j, suffix(j) = those
    // meeting the kept conditions from j on. A dropped condition's position shares its neighbour's row,
    // so dropping condition b recomputes only the kept rows after b (prefix) and up to b (suffix).
    const size_t r0 = path.conditions.size();
    std::vector<char> kept(r0, 1);
    std::vector<uint64_t> prefixRows((r0 + 1) * W), suffixRows((r0 + 1) * W);
    std::vector<const uint64_t*> prefix(r0 + 1), suffix(r0 + 1);
    prefix[0] = bits.all().data();
    suffix[r0] = bits.all().data();
    auto redoPrefix = [&](size_t from) {
        for (size_t j = from + 1; j <= r0; ++j) {
            if (!kept[j - 1]) {
                prefix[j] = prefix[j - 1];
                continue;
            }
            uint64_t* row = prefixRows.data() + j * W;
            const uint64_t* before = prefix[j - 1];
            const uint64_t* set = sets[j - 1]->data();
            for (size_t x = 0; x < W; ++x)
                row[x] = before[x] & set[x];
            prefix[j] = row;
        }
    };
    auto redoSuffix = [&](size_t to) {
        for (size_t j = to + 1; j-- > 0;) {
            if (!kept[j]) {
                suffix[j] = suffix[j + 1];
                continue;
            }
            uint64_t* row = suffixRows.data() + j * W;
            const uint64_t* after = suffix[j + 1];
            const uint64_t* set = sets[j]->data();
            for (size_t x = 0; x < W; ++x)
                row[x] = after[x] & set[x];
            suffix[j] = row;
        }
    };
    redoPrefix(0);
    if (r0 > 0)
        redoSuffix(r0 - 1);
    size_t remaining = r0;
    double baseN = 0, baseK = 0;
    bits.sum(prefix[r0], path.cls, baseN, baseK);
    for (;;) {
        if (remaining == 0)
            break;
        const double current = errorRate(baseN, baseK, cf);
        int best = -1;
        double bestRate = current + 1e-12, bestN = 0, bestK = 0;
        for (size_t i = 0; i < r0; ++i) {
            if (!kept[i])
                continue;
            // Cases failing only condition i: dropping it adds them.
            double n = 0, k = 0;
            bits.sumFailingOnly(prefix[i], suffix[i + 1], sets[i]->data(), path.cls, n, k);
            const double rate = errorRate(baseN + n, baseK + k, cf);
            if (rate <= bestRate) {
                bestRate = rate;
                best = static_cast<int>(i);
                bestN = n;
                bestK = k;
            }
        }
        if (best < 0)
            break;
        baseN += bestN; // the cases that failed only the dropped condition are covered now
        baseK += bestK;
        const auto b = static_cast<size_t>(best);
        kept[b] = 0;
        --remaining;
        redoPrefix(b);
        redoSuffix(b);
    }
    coverage.assign(prefix[r0], prefix[r0] + W);
    std::vector<size_t> keep;
    for (size_t j = 0; j < r0; ++j)
        if (kept[j])
            keep.push_back(j);
    Rule rule;
    rule.cls = path.cls;
    for (size_t j : keep)
        rule.conditions.push_back(path.conditions[j]);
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

size_t ruleHash(const Rule& r)
{
    size_t h = std::hash<int>{}(r.cls);
    for (const Condition& c : r.conditions) {
        h = h * 1000003u ^ std::hash<int>{}(c.attribute);
        h = h * 1000003u ^ std::hash<int>{}(static_cast<int>(c.op));
        h = h * 1000003u ^ std::hash<float>{}(c.value);
    }
    return h;
}

} // namespace

RuleSet RuleSet::fromTree(const DecisionTree& tree, const Dataset& data, const RowMatrix& rows,
                          const Eigen::VectorXd& weights, double cf, std::vector<Vote>* trainingVotes,
                          bool globalPruning, int budget)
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
    std::vector<std::vector<uint64_t>> coverage;
    const CaseBits bits(data, active, weights);
    std::unordered_multimap<size_t, size_t> seen; // rule hash -> index in candidates
    const size_t W = bits.words();
    for (const Path& p : paths) {
        std::vector<uint64_t> cover;
        Rule r = simplify(p, bits, cf, cover);
        if (r.covered <= 0 || r.confidence <= prior(r.cls))
            continue;
        // Repeats (same class, same conditions in the same order) are found through a hash of the rule.
        const size_t h = ruleHash(r);
        bool repeat = false;
        const auto [from, to] = seen.equal_range(h);
        for (auto it = from; it != to && !repeat; ++it)
            repeat = sameConditions(candidates[it->second], r);
        if (!repeat) {
            seen.emplace(h, candidates.size());
            candidates.push_back(std::move(r));
            coverage.push_back(std::move(cover));
        }
    }

    // Per class, most confident first: keep a rule while it adds more true than false positives.
    std::vector<size_t> order(candidates.size());
    for (size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) {
        const Rule& a = candidates[x];
        const Rule& b = candidates[y];
        return a.confidence != b.confidence ? a.confidence > b.confidence : a.covered > b.covered;
    });
    const int C = data.classCount();
    std::vector<std::vector<uint64_t>> coveredByClass(static_cast<size_t>(C), std::vector<uint64_t>(W, 0));
    std::vector<uint64_t> coveredAny(W, 0), fresh(W);
    std::vector<size_t> keptIndex;
    for (size_t idx : order) {
        Rule& r = candidates[idx];
        std::vector<uint64_t>& mine = coveredByClass[static_cast<size_t>(r.cls)];
        for (size_t x = 0; x < W; ++x)
            fresh[x] = coverage[idx][x] & ~mine[x];
        double n = 0, tp = 0;
        bits.sum(fresh.data(), r.cls, n, tp);
        if (tp <= n - tp)
            continue;
        for (size_t x = 0; x < W; ++x) {
            mine[x] |= coverage[idx][x];
            coveredAny[x] |= coverage[idx][x];
        }
        keptIndex.push_back(idx);
        set.m_rules.push_back(r);
    }

    // The default class: the commonest among the cases no rule covers (else the commonest overall).
    auto defaultOf = [&] {
        Eigen::VectorXd rest = Eigen::VectorXd::Zero(C);
        for (size_t k = 0; k < active.size(); ++k)
            if (!(coveredAny[k / 64] >> (k % 64) & 1))
                rest(data.cls(active[k])) += weights(active[k]);
        if (rest.sum() <= 0)
            rest = prior;
        Eigen::Index d = 0;
        rest.maxCoeff(&d);
        return static_cast<int>(d);
    };
    if (globalPruning && !set.m_rules.empty()) {
        PruneCases cases;
        cases.classes = C;
        for (int i : active) {
            cases.weight.push_back(weights(i));
            cases.cls.push_back(data.cls(i));
        }
        std::vector<const std::vector<uint64_t>*> cov;
        for (size_t idx : keptIndex)
            cov.push_back(&coverage[idx]);
        const std::vector<size_t> keep = globalPrune(set.m_rules, cov, cases, defaultOf(), cf, budget);
        std::vector<Rule> rulesLeft;
        std::vector<size_t> indexLeft;
        std::fill(coveredAny.begin(), coveredAny.end(), 0);
        for (size_t r : keep) {
            rulesLeft.push_back(set.m_rules[r]);
            indexLeft.push_back(keptIndex[r]);
            for (size_t x = 0; x < W; ++x)
                coveredAny[x] |= coverage[keptIndex[r]][x];
        }
        set.m_rules = std::move(rulesLeft);
        keptIndex = std::move(indexLeft);
    }
    Eigen::VectorXd rest = Eigen::VectorXd::Zero(C);
    for (size_t k = 0; k < active.size(); ++k)
        if (!(coveredAny[k / 64] >> (k % 64) & 1))
            rest(data.cls(active[k])) += weights(active[k]);
    if (rest.sum() <= 0)
        rest = prior;
    Eigen::Index def = 0;
    rest.maxCoeff(&def);
    set.m_default = static_cast<int>(def);
    const double restSum = rest.sum();
    set.m_defaultConfidence = (rest(def) + 1) / (restSum + 2);

    if (trainingVotes) {
        // Every training case's vote from the kept rules' coverage, without testing each rule on it.
        std::vector<double> sum(active.size() * static_cast<size_t>(C), 0.0);
        std::vector<int> count(active.size() * static_cast<size_t>(C), 0);
        for (size_t r = 0; r < keptIndex.size(); ++r) {
            const auto& cov = coverage[keptIndex[r]];
            const Rule& rule = set.m_rules[r];
            for (size_t x = 0; x < W; ++x) {
                uint64_t b = cov[x];
                while (b) {
                    const size_t k = x * 64 + static_cast<size_t>(std::countr_zero(b));
                    b &= b - 1;
                    sum[k * static_cast<size_t>(C) + static_cast<size_t>(rule.cls)] += rule.confidence;
                    ++count[k * static_cast<size_t>(C) + static_cast<size_t>(rule.cls)];
                }
            }
        }
        trainingVotes->assign(static_cast<size_t>(data.size()), Vote{});
        std::vector<char> done(static_cast<size_t>(data.size()), 0);
        for (size_t k = 0; k < active.size(); ++k) {
            const size_t at = k * static_cast<size_t>(C);
            (*trainingVotes)[static_cast<size_t>(active[k])] =
                meanVote(&sum[at], &count[at], C, set.m_default, set.m_defaultConfidence);
            done[static_cast<size_t>(active[k])] = 1;
        }
        for (int i = 0; i < data.size(); ++i)
            if (!done[static_cast<size_t>(i)])
                (*trainingVotes)[static_cast<size_t>(i)] = set.classify(rows.row(i).data());
    }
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
    return meanVote(sum.data(), count.data(), std::min(m_classes, kMaxClasses), m_default,
                    m_defaultConfidence);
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
            parts << QStringLiteral("%1 = %2").arg(a.name, QCoreApplication::translate("ts::Values", word.toUtf8().constData()));
            break;
        }
        case Condition::Op::AtMost: parts << QStringLiteral("%1 <= %2").arg(a.name, QString::number(c.value)); break;
        case Condition::Op::Above: parts << QStringLiteral("%1 > %2").arg(a.name, QString::number(c.value)); break;
        }
    }
    const QString then = rule.cls < classes.size() ? classes[rule.cls] : QString::number(rule.cls);
    const QString pct = QString::number(qRound(rule.confidence * 100));
    if (parts.isEmpty())
        return words::Learning::tr("ALWAYS %1 [%2%]", "a rule without conditions").arg(then, pct);
    return words::Learning::tr("IF %1 THEN %2 [%3%]", "a learnt rule")
        .arg(parts.join(words::Learning::tr(" AND ", "between the conditions of a rule")), then, pct);
}

QStringList RuleSet::describeAll(const std::vector<Attribute>& attributes, const QStringList& classes) const
{
    QStringList out;
    for (const Rule& r : m_rules)
        out << describe(r, attributes, classes);
    const QString def = m_default < classes.size() ? classes[m_default] : QString::number(m_default);
    out << words::Learning::tr("OTHERWISE %1 [%2%]", "when no learnt rule fits")
               .arg(def, QString::number(qRound(m_defaultConfidence * 100)));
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

Result<RuleSet> RuleSet::fromJson(const QJsonObject& o, int attributeCount, int classCount)
{
    RuleSet out;
    out.m_classes = classCount;
    out.m_default = o.value(QStringLiteral("default")).toInt(-1);
    out.m_defaultConfidence = o.value(QStringLiteral("defaultConfidence")).toDouble(-1);
    if (out.m_default < 0 || out.m_default >= classCount || out.m_defaultConfidence < 0)
        return fail(QStringLiteral("its answer when no rule applies is missing or not one of its classes"));
    const QJsonArray rules = o.value(QStringLiteral("rules")).toArray();
    for (qsizetype i = 0; i < rules.size(); ++i) {
        const QJsonObject ro = rules[i].toObject();
        Rule r;
        r.cls = ro.value(QStringLiteral("then")).toInt(-1);
        r.covered = ro.value(QStringLiteral("covered")).toDouble();
        r.correct = ro.value(QStringLiteral("correct")).toDouble();
        r.confidence = ro.value(QStringLiteral("confidence")).toDouble(-1);
        if (r.cls < 0 || r.cls >= classCount || r.confidence < 0 || r.confidence > 1)
            return fail(QStringLiteral("rule %1 has no class or no confidence between 0 and 1").arg(i + 1));
        for (const QJsonValue& cv : ro.value(QStringLiteral("if")).toArray()) {
            const QJsonArray ca = cv.toArray();
            Condition c;
            c.attribute = ca.size() == 3 ? ca[0].toInt(-1) : -1;
            const int op = ca.size() == 3 ? ca[1].toInt(-1) : -1;
            c.value = ca.size() == 3 ? static_cast<float>(ca[2].toDouble()) : 0.0f;
            if (c.attribute < 0 || c.attribute >= attributeCount || op < 0 || op > 2)
                return fail(QStringLiteral("rule %1 has a condition on no known attribute").arg(i + 1));
            c.op = static_cast<Condition::Op>(op);
            r.conditions.push_back(c);
        }
        out.m_rules.push_back(std::move(r));
    }
    return out;
}

} // namespace ts::learn
