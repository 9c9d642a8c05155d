#include "core/learning/boostedmodel.h"

#include "core/learning/rowsets.h"
#include "core/util/words.h"

#include <QHash>
#include <QJsonArray>
#include <algorithm>
#include <array>
#include <optional>

namespace ts::learn {

namespace {
constexpr double kTinyError = 1e-3;
/// Boosting stops when this many trials in a row (after the last good one) left the combined vote on the
/// training cases worse than the first trial alone (they are dropped at the end unless a later one undoes
/// that). Three leaves the Kasteren figures as they were; two changed them (docs/decisions.md).
constexpr size_t kPatience = 3;

Vote treeVote(const DecisionTree& tree, const float* row)
{
    const Eigen::VectorXd p = tree.classify(row, true);
    Eigen::Index best = 0;
    const double conf = p.maxCoeff(&best);
    return {static_cast<int>(best), conf, false};
}
} // namespace

Result<BoostedModel> BoostedModel::train(const Dataset& input, const BoostOptions& options,
                                         const TrainControl* control, TrainReport* report)
{
    if (input.size() == 0)
        return fail(QStringLiteral("There are no examples to learn from."));
    if (input.classCount() < 2 || input.classCount() > kMaxClasses)
        return fail(QStringLiteral("A model needs between 2 and %1 classes.").arg(kMaxClasses));
    const Dataset data = input.compact();
    const RowMatrix rows = toRows(data.x());
    const ThresholdBins bins(data, options.tree.maxThresholds); // once: every trial reuses them
    return trainPrepared(data, rows, bins, options, control, report);
}

Result<BoostedModel> BoostedModel::trainPrepared(const Dataset& data, const RowMatrix& rows,
                                                 const ThresholdBins& bins, const BoostOptions& options,
                                                 const TrainControl* control, TrainReport* report,
                                                 const detail::RowSets* sets)
{
    if (data.size() == 0)
        return fail(QStringLiteral("There are no examples to learn from."));
    if (data.classCount() < 2 || data.classCount() > kMaxClasses)
        return fail(QStringLiteral("A model needs between 2 and %1 classes.").arg(kMaxClasses));
    BoostedModel model;
    model.m_attributes = data.attributes();
    model.m_classes = data.classes();
    TrainReport local;
    TrainReport& rep = report ? *report : local;
    rep = TrainReport();

    std::optional<detail::RowSets> ownSets;
    if (!sets && !options.trees)
        sets = &ownSets.emplace(data); // every trial's rule set tests conditions of the same rows
    Eigen::VectorXd w = data.weights();
    const double total = w.sum();
    const int trials = std::max(1, options.trials);
    std::vector<char> wrong(static_cast<size_t>(data.size()));
    // The composite's votes on the training cases: trials after the last one that left the combined
    // vote at least as good as the first trial alone are dropped.
    Eigen::MatrixXd votes = Eigen::MatrixXd::Zero(data.size(), data.classCount());
    double bestComposite = 2;
    size_t bestTrials = 1;
    bool stoppedWorse = false;
    for (int t = 0; t < trials; ++t) {
        TrainControl inner;
        if (control) {
            inner.cancel = control->cancel;
            inner.progress = [control, t, trials](double d) { control->report((t + 0.8 * d) / trials); };
        }
        bool ok = true;
        const DecisionTree tree = DecisionTree::grow(data, w, options.tree, &inner, &ok, &bins);
        if (!ok || (control && control->cancelled()))
            return fail(QStringLiteral("Training was cancelled."));
        std::vector<Vote> ruleVotes;
        const int budget = options.maxRules > 0 ? std::max(1, options.maxRules - model.ruleCount()) : 0;
        RuleSet rules = options.trees ? RuleSet()
                                      : RuleSet::fromTree(tree, data, rows, w, options.tree.cf, &ruleVotes,
                                                          options.globalPruning, budget, sets);
        const bool learnt = options.trees ? tree.leafCount() > 1 : !rules.rules().empty();
        double err = 0, composite = 0;
        for (int i = 0; i < data.size(); ++i) {
            const Vote v =
                options.trees ? treeVote(tree, rows.row(i).data()) : ruleVotes[static_cast<size_t>(i)];
            wrong[static_cast<size_t>(i)] = v.cls != data.cls(i);
            if (wrong[static_cast<size_t>(i)])
                err += w(i);
            votes(i, v.cls) += v.confidence;
            Eigen::Index winner = 0;
            votes.row(i).maxCoeff(&winner);
            if (winner != data.cls(i))
                composite += data.weight(i);
        }
        err /= total;
        composite /= total;
        rep.errors.push_back(err);
        if (t > 0 && (!learnt || err >= 0.5)) {
            rep.stopReason =
                !learnt
                    ? QStringLiteral("Trial %1 learnt no rules, so boosting stopped.").arg(t + 1)
                    : QStringLiteral("Trial %1 was no better than chance, so boosting stopped.").arg(t + 1);
            break;
        }
        model.m_trials.push_back(std::move(rules));
        if (options.trees)
            model.m_trees.push_back(tree);
        if (model.m_trials.size() == 1)
            bestComposite = composite;
        if (composite <= bestComposite + 1e-9)
            bestTrials = model.m_trials.size();
        if (control)
            control->report(static_cast<double>(t + 1) / trials);
        if (t + 1 == trials)
            break;
        if (options.maxRules > 0 && model.ruleCount() >= options.maxRules) {
            rep.stopReason =
                QStringLiteral("The model has its %1 rules, so boosting stopped.").arg(options.maxRules);
            break;
        }
        if (model.m_trials.size() >= bestTrials + kPatience) {
            // The last trials all left the combined vote worse than the first trial alone: they will be
            // dropped, and so would every later one unless it undid that, which trials boosted onto
            // mislabelled cases do not.
            stoppedWorse = true;
            break;
        }
        if (err < kTinyError || err >= 0.5 || !learnt) {
            rep.stopReason =
                err < kTinyError
                    ? QStringLiteral("Trial %1 made almost no mistakes, so boosting stopped.").arg(t + 1)
                    : QStringLiteral("Trial %1 found nothing to boost, so boosting stopped.").arg(t + 1);
            break;
        }
        // Move the misclassified share half-way towards one half, then back to the original total.
        const double target = (err + 0.5) / 2;
        const double up = target / err, down = (1 - target) / (1 - err);
        for (int i = 0; i < data.size(); ++i)
            w(i) *= wrong[static_cast<size_t>(i)] ? up : down;
        w *= total / w.sum();
    }
    if (bestTrials < model.m_trials.size()) {
        // Later trials made the vote worse on the training cases themselves: keep the best prefix.
        rep.stopReason =
            stoppedWorse
                ? QStringLiteral(
                      "Trials %1 to %2 made the combined vote worse than one trial, so boosting stopped "
                      "and they were dropped.")
                      .arg(bestTrials + 1)
                      .arg(model.m_trials.size())
                : QStringLiteral(
                      "Trials after %1 made the combined vote worse than one trial, so they were dropped.")
                      .arg(bestTrials);
        model.m_trials.resize(bestTrials);
        if (options.trees)
            model.m_trees.resize(bestTrials);
    }
    if (!options.trees)
        model.m_compiled = CompiledRules(model.m_trials, static_cast<int>(model.m_classes.size()));
    rep.trialsRun = static_cast<int>(model.m_trials.size());
    if (control)
        control->report(1.0);
    return model;
}

void BoostedModel::tally(const float* row, double* votes, std::vector<FiredRule>* fired) const
{
    const bool trees = !m_trees.empty();
    if (!fired && !trees && !m_compiled.empty()) {
        m_compiled.tally(row, votes);
        return;
    }
    std::vector<int> ruleIds;
    for (size_t t = 0; t < m_trials.size(); ++t) {
        ruleIds.clear();
        const Vote v =
            trees ? treeVote(m_trees[t], row) : m_trials[t].classify(row, fired ? &ruleIds : nullptr);
        if (m_trials.size() == 1) {
            // One trial: its own confidence for the winner, the rest shared by the others.
            const int k = static_cast<int>(m_classes.size());
            for (int c = 0; c < k; ++c)
                votes[c] = c == v.cls ? v.confidence : (1 - v.confidence) / (k - 1);
        } else {
            votes[v.cls] += v.confidence;
        }
        if (fired && !trees) {
            if (v.byDefault)
                fired->push_back({static_cast<int>(t), -1});
            for (int r : ruleIds)
                if (m_trials[t].rules()[static_cast<size_t>(r)].cls == v.cls)
                    fired->push_back({static_cast<int>(t), r});
        }
    }
}

Prediction BoostedModel::predict(const float* row, bool withRules) const
{
    std::array<double, kMaxClasses> votes{};
    Prediction p;
    tally(row, votes.data(), withRules ? &p.fired : nullptr);
    const int k = static_cast<int>(m_classes.size());
    double sum = 0;
    for (int c = 0; c < k; ++c)
        sum += votes[static_cast<size_t>(c)];
    p.share = Eigen::VectorXd::Zero(k);
    for (int c = 0; c < k; ++c)
        p.share(c) = sum > 0 ? votes[static_cast<size_t>(c)] / sum : 1.0 / k;
    Eigen::Index best = 0;
    p.confidence = p.share.maxCoeff(&best);
    p.cls = static_cast<int>(best);
    return p;
}

int BoostedModel::predictClass(const float* row) const
{
    std::array<double, kMaxClasses> votes{};
    tally(row, votes.data(), nullptr);
    int best = 0;
    for (int c = 1; c < static_cast<int>(m_classes.size()); ++c)
        if (votes[static_cast<size_t>(c)] > votes[static_cast<size_t>(best)])
            best = c;
    return best;
}

double BoostedModel::shareOf(int cls, const float* row, std::vector<FiredRule>* fired) const
{
    std::array<double, kMaxClasses> votes{};
    tally(row, votes.data(), fired);
    double sum = 0;
    for (int c = 0; c < static_cast<int>(m_classes.size()); ++c)
        sum += votes[static_cast<size_t>(c)];
    return sum > 0 ? votes[static_cast<size_t>(cls)] / sum : 0.0;
}

int BoostedModel::ruleCount() const
{
    int n = 0;
    for (const RuleSet& t : m_trials)
        n += static_cast<int>(t.rules().size());
    return n;
}

QStringList BoostedModel::rulesText() const
{
    QStringList out;
    for (size_t t = 0; t < m_trials.size(); ++t) {
        if (m_trials.size() > 1)
            out << QStringLiteral("Trial %1:").arg(t + 1);
        out << m_trials[t].describeAll(m_attributes, m_classes);
    }
    return out;
}

QString BoostedModel::describe(const FiredRule& f) const
{
    if (f.trial < 0 || f.trial >= static_cast<int>(m_trials.size()))
        return {};
    const RuleSet& t = m_trials[static_cast<size_t>(f.trial)];
    if (f.rule < 0 || f.rule >= static_cast<int>(t.rules().size())) {
        const QString def = m_classes.value(t.defaultClass());
        return QStringLiteral("OTHERWISE %1 [%2%]")
            .arg(def, QString::number(qRound(t.defaultConfidence() * 100)));
    }
    return RuleSet::describe(t.rules()[static_cast<size_t>(f.rule)], m_attributes, m_classes);
}

QStringList BoostedModel::shownClasses() const
{
    QStringList out = m_classes;
    // An activity's model (ActivityTrainer, OneVsRest) calls its other class "not <activity>".
    if (out.size() == 2 && out[0] == QStringLiteral("not %1").arg(out[1]))
        out[0] = words::Learning::tr("not %1", "the other class of an activity's model: not that activity")
                     .arg(out[1]);
    return out;
}

std::pair<int, double> BoostedModel::defaultAnswer() const
{
    if (m_trials.empty())
        return {0, 0.0};
    if (m_trials.size() == 1)
        return {m_trials.front().defaultClass(), m_trials.front().defaultConfidence()};
    std::array<double, kMaxClasses> votes{};
    double sum = 0;
    for (const RuleSet& t : m_trials) {
        votes[static_cast<size_t>(t.defaultClass())] += t.defaultConfidence();
        sum += t.defaultConfidence();
    }
    int best = 0;
    for (int c = 1; c < static_cast<int>(m_classes.size()); ++c)
        if (votes[static_cast<size_t>(c)] > votes[static_cast<size_t>(best)])
            best = c;
    return {best, sum > 0 ? votes[static_cast<size_t>(best)] / sum : 0.0};
}

namespace {
QString ruleKey(const Rule& r)
{
    QString k = QString::number(r.cls);
    for (const Condition& c : r.conditions)
        k += QStringLiteral("|%1,%2,%3")
                 .arg(c.attribute)
                 .arg(static_cast<int>(c.op))
                 .arg(static_cast<double>(c.value), 0, 'g', 9);
    return k;
}
} // namespace

std::vector<std::vector<int>> BoostedModel::lineOfRule() const
{
    std::vector<std::vector<int>> out(m_trials.size());
    QHash<QString, int> seen;
    for (size_t t = 0; t < m_trials.size(); ++t)
        for (const Rule& r : m_trials[t].rules()) {
            const QString key = ruleKey(r);
            const auto it = seen.constFind(key);
            const int line = it != seen.constEnd() ? *it : static_cast<int>(seen.size());
            if (it == seen.constEnd())
                seen.insert(key, line);
            out[t].push_back(line);
        }
    return out;
}

QStringList BoostedModel::readableRules() const
{
    const QStringList classes = shownClasses();
    const auto lines = lineOfRule();
    QStringList out;
    for (size_t t = 0; t < m_trials.size(); ++t)
        for (size_t r = 0; r < m_trials[t].rules().size(); ++r)
            if (lines[t][r] == out.size())
                out << RuleSet::describe(m_trials[t].rules()[r], m_attributes, classes);
    const auto [cls, share] = defaultAnswer();
    out << words::Learning::tr("OTHERWISE %1 [%2%]", "when no learnt rule fits")
               .arg(classes.value(cls), QString::number(qRound(share * 100)));
    return out;
}

QStringList BoostedModel::decidingRules(const float* row) const
{
    const Prediction p = predict(row, true);
    const QStringList all = readableRules();
    const auto lines = lineOfRule();
    QStringList out;
    std::vector<int> shown;
    for (const FiredRule& f : p.fired) {
        if (f.rule < 0 || f.trial < 0 || f.trial >= static_cast<int>(m_trials.size()))
            continue;
        const RuleSet& t = m_trials[static_cast<size_t>(f.trial)];
        if (f.rule >= static_cast<int>(t.rules().size()) ||
            t.rules()[static_cast<size_t>(f.rule)].cls != p.cls)
            continue;
        const int line = lines[static_cast<size_t>(f.trial)][static_cast<size_t>(f.rule)];
        if (std::find(shown.begin(), shown.end(), line) == shown.end())
            shown.push_back(line);
    }
    std::sort(shown.begin(), shown.end()); // in the order "Read the rules" lists them
    for (int line : shown)
        out << all[line];
    if (out.isEmpty())
        out << all.back();
    return out;
}

QJsonObject BoostedModel::toJson() const
{
    QJsonArray attrs;
    for (const Attribute& a : m_attributes) {
        QJsonObject o{{QStringLiteral("name"), a.name},
                      {QStringLiteral("type"),
                       a.isDiscrete() ? QStringLiteral("discrete") : QStringLiteral("continuous")}};
        if (a.isDiscrete())
            o.insert(QStringLiteral("values"), QJsonArray::fromStringList(a.values));
        attrs.append(o);
    }
    QJsonArray trials;
    for (const RuleSet& t : m_trials)
        trials.append(t.toJson());
    return QJsonObject{{QStringLiteral("format"), QStringLiteral("teachshow-boosted-rules")},
                       {QStringLiteral("version"), 1},
                       {QStringLiteral("attributes"), attrs},
                       {QStringLiteral("classes"), QJsonArray::fromStringList(m_classes)},
                       {QStringLiteral("trials"), trials}};
}

Result<BoostedModel> BoostedModel::fromJson(const QJsonObject& o)
{
    if (o.value(QStringLiteral("format")).toString() != QStringLiteral("teachshow-boosted-rules") ||
        o.value(QStringLiteral("version")).toInt() != 1)
        return fail(QStringLiteral("The saved model is not in a form this version understands."));
    BoostedModel m;
    for (const QJsonValue& v : o.value(QStringLiteral("attributes")).toArray()) {
        const QJsonObject a = v.toObject();
        const QString name = a.value(QStringLiteral("name")).toString();
        if (a.value(QStringLiteral("type")).toString() == QStringLiteral("continuous")) {
            m.m_attributes.push_back(Attribute::continuous(name));
        } else {
            QStringList values;
            for (const QJsonValue& x : a.value(QStringLiteral("values")).toArray())
                values << x.toString();
            m.m_attributes.push_back(Attribute::discrete(name, values));
        }
    }
    for (const QJsonValue& v : o.value(QStringLiteral("classes")).toArray())
        m.m_classes << v.toString();
    if (m.m_classes.size() < 2 || m.m_classes.size() > kMaxClasses)
        return fail(QStringLiteral("The saved model is damaged: it does not list its classes."));
    for (const QJsonValue& v : o.value(QStringLiteral("trials")).toArray()) {
        auto t = RuleSet::fromJson(v.toObject(), static_cast<int>(m.m_attributes.size()),
                                   static_cast<int>(m.m_classes.size()));
        if (!t)
            return fail(QStringLiteral("The saved model is damaged: one of its rules cannot be read (%1).")
                            .arg(t.error()));
        m.m_trials.push_back(std::move(t).value());
    }
    if (m.m_trials.empty())
        return fail(QStringLiteral("The saved model is damaged: it has no rules."));
    m.m_compiled = CompiledRules(m.m_trials, static_cast<int>(m.m_classes.size()));
    return m;
}

} // namespace ts::learn
