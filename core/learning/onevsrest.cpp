#include "core/learning/onevsrest.h"

#include "core/learning/rowsets.h"
#include "core/learning/showmeconfig.h"

namespace ts::learn {

Result<OneVsRest> OneVsRest::train(const Dataset& input, const BoostOptions& options,
                                   const TrainControl* control, std::vector<TrainReport>* reports)
{
    // Compacted once for every activity (cases alike in values and class are alike for each model too).
    return trainCompacted(input.compact(), options, control, reports);
}

Result<OneVsRest> OneVsRest::trainCompacted(const Dataset& data, const BoostOptions& options,
                                            const TrainControl* control, std::vector<TrainReport>* reports)
{
    OneVsRest out;
    const int k = data.classCount();
    const Eigen::VectorXd perClass = data.classWeights();
    if (reports)
        reports->assign(static_cast<size_t>(std::max(0, k - 1)), TrainReport());
    // The cases, their rows and their thresholds are the same for every activity: made once (each model
    // only relabels them and weights them anew).
    const RowMatrix rows = toRows(data.x());
    const ThresholdBins bins(data, options.tree.maxThresholds);
    Dataset binary(data.attributes(), {QString(), QString()});
    binary.resize(data.size());
    binary.x() = data.x();
    const detail::RowSets sets(binary); // the rule conditions' rows: the same for every activity
    for (int a = 1; a < k; ++a) {
        if (control && control->cancelled())
            return fail(QStringLiteral("Training was cancelled."));
        const QString name = data.classes()[a];
        if (perClass(a) <= 0 || perClass(a) >= data.totalWeight()) {
            out.m_models.emplace_back();
            continue;
        }
        binary.setClasses({QStringLiteral("not %1").arg(name), name});
        for (int i = 0; i < data.size(); ++i) {
            binary.setClass(i, data.cls(i) == a ? 1 : 0);
            binary.setWeight(i, data.weight(i));
        }
        showme::weightActivity(binary);
        TrainControl inner;
        if (control) {
            inner.cancel = control->cancel;
            inner.progress = [control, a, k](double d) { control->report((a - 1 + d) / (k - 1)); };
        }
        auto m = BoostedModel::trainPrepared(binary, rows, bins, options, &inner,
                                             reports ? &(*reports)[static_cast<size_t>(a - 1)] : nullptr,
                                             options.trees ? nullptr : &sets);
        if (!m)
            return fail(m.error());
        out.m_models.emplace_back(std::move(m).value());
    }
    return out;
}

void OneVsRest::confidences(const float* row, std::vector<double>& out) const
{
    out.resize(m_models.size());
    for (size_t a = 0; a < m_models.size(); ++a)
        out[a] = m_models[a] ? m_models[a]->shareOf(1, row) : 0.0;
}

int OneVsRest::predict(const float* row, std::vector<double>* confidences) const
{
    std::vector<double> local;
    std::vector<double>& c = confidences ? *confidences : local;
    this->confidences(row, c);
    return showme::decide(c) + 1;
}

const BoostedModel* OneVsRest::model(int activity) const
{
    if (activity < 0 || activity >= static_cast<int>(m_models.size()) ||
        !m_models[static_cast<size_t>(activity)])
        return nullptr;
    return &*m_models[static_cast<size_t>(activity)];
}

int OneVsRest::ruleCount(int activity) const
{
    const BoostedModel* m = model(activity);
    return m ? m->ruleCount() : 0;
}

} // namespace ts::learn
