#include "core/learning/selfcheck.h"

#include "core/learning/showmeconfig.h"
#include "core/util/words.h"

#include <QMap>
#include <cmath>
#include <map>
#include <set>

namespace ts::learn {

namespace {

/// The fold of each moment: its recording's place among the recordings, modulo the fold count.
std::vector<int> foldsOf(const TrainingData& data, int folds)
{
    std::set<int> recordings;
    for (const StoredMoment& m : data.moments)
        recordings.insert(m.recordingId);
    std::map<int, int> index;
    for (int r : recordings)
        index.emplace(r, static_cast<int>(index.size()));
    std::vector<int> out;
    for (const StoredMoment& m : data.moments)
        out.push_back(index[m.recordingId] % folds);
    return out;
}

/// The moment's vector as the model reads it, as Recogniser::row reads the live sensors.
void rowOf(const ActivityModel& m, const QHash<int, double>& v, std::vector<float>& out)
{
    out.resize(m.inputs.size());
    for (size_t k = 0; k < m.inputs.size(); ++k) {
        const ModelInput& in = m.inputs[k];
        double x = v.value(in.sensorId, std::nan(""));
        for (int more : in.together)
            x = ModelInput::either(x, v.value(more, std::nan("")));
        out[k] = std::isnan(x) ? kMissing : m.encode(k, x);
    }
}

int tenths(int part, int whole)
{
    return whole > 0 ? qRound(10.0 * part / whole) : 0;
}

} // namespace

int foldCount(const TrainingData& data)
{
    std::set<int> recordings;
    for (const StoredMoment& m : data.moments)
        recordings.insert(m.recordingId);
    return std::min(static_cast<int>(recordings.size()), kMaxFolds);
}

Result<SelfCheckResult> selfCheck(const ActivityStore& activities, const TrainingData& data,
                                  const QList<int>& activityIds, const TrainControl* control)
{
    SelfCheckResult out;
    const size_t n = static_cast<size_t>(activityIds.size());
    std::vector<QList<int>> family(n);
    for (size_t a = 0; a < n; ++a) {
        family[a] = activities.withDescendants(activityIds[static_cast<qsizetype>(a)]);
        ActivityCheck c;
        c.activityId = activityIds[static_cast<qsizetype>(a)];
        if (const auto act = activities.find(c.activityId))
            c.name = act->name;
        std::set<int> recordings;
        for (const StoredMoment& m : data.moments)
            if (shows(m, family[a]))
                recordings.insert(m.recordingId);
        c.recordings = static_cast<int>(recordings.size());
        out.activities.push_back(c);
    }
    auto related = [&](size_t a, size_t b) {
        return family[a].contains(activityIds[static_cast<qsizetype>(b)]) ||
               family[b].contains(activityIds[static_cast<qsizetype>(a)]);
    };
    out.folds = foldCount(data);
    if (out.folds < 2 || n == 0)
        return out; // one recording: nothing can be held out
    const std::vector<int> foldOf = foldsOf(data, out.folds);

    // Per activity and other activity: its moments answered as the other; the other's moments on
    // which it was recognised, and how many of the other's moments it was asked about.
    std::vector<std::vector<int>> answeredAs(n, std::vector<int>(n, 0));
    std::vector<std::vector<int>> alarmsOn(n, std::vector<int>(n, 0));
    std::vector<std::vector<int>> askedOn(n, std::vector<int>(n, 0));
    std::vector<float> row;
    for (int f = 0; f < out.folds; ++f) {
        std::vector<char> use(data.moments.size());
        for (size_t i = 0; i < use.size(); ++i)
            use[i] = foldOf[i] != f;
        std::vector<std::optional<ActivityModel>> models(n);
        for (size_t a = 0; a < n; ++a) {
            auto job = makeJob(activities, data, activityIds[static_cast<qsizetype>(a)], &use);
            if (!job)
                continue; // nothing of it (or nothing else) outside this fold
            TrainControl part;
            if (control) {
                part.cancel = control->cancel;
                part.progress = [&, f, a](double d) {
                    control->report((double(f) * double(n) + double(a) + d) /
                                    (double(out.folds) * double(n)));
                };
            }
            auto model = job->run(showme::boostOptions(), &part);
            if (control && control->cancelled())
                return fail(words::Learning::tr("The check was stopped."));
            ++out.trainings;
            if (model)
                models[a] = std::move(model).value();
        }
        for (size_t i = 0; i < data.moments.size(); ++i) {
            if (foldOf[i] != f)
                continue;
            const StoredMoment& m = data.moments[i];
            std::vector<double> conf(n, 0);
            for (size_t a = 0; a < n; ++a)
                if (models[a]) {
                    rowOf(*models[a], m.vector, row);
                    conf[a] = models[a]->model.shareOf(1, row.data());
                }
            const int answer = showme::decide(conf);
            for (size_t a = 0; a < n; ++a) {
                if (!models[a])
                    continue;
                // Recognised as live: its own model, or a sub-activity's.
                bool on = showme::recognised(conf[a]);
                for (size_t d = 0; d < n && !on; ++d)
                    on = d != a && family[a].contains(activityIds[static_cast<qsizetype>(d)]) &&
                         showme::recognised(conf[d]);
                ActivityCheck& c = out.activities[a];
                if (shows(m, family[a])) {
                    ++c.moments;
                    c.recognised += on ? 1 : 0;
                    if (answer >= 0 && !related(a, static_cast<size_t>(answer)))
                        ++answeredAs[a][static_cast<size_t>(answer)];
                    continue;
                }
                ++c.otherMoments;
                c.falseAlarms += on ? 1 : 0;
                for (size_t b = 0; b < n; ++b)
                    if (b != a && !related(a, b) && shows(m, family[b])) {
                        ++askedOn[a][b];
                        alarmsOn[a][b] += on ? 1 : 0;
                    }
            }
        }
    }
    // "Often confused with": the other activity with the largest share, if at least one in kOftenIn
    // (and two moments at least) of its own moments were answered as it, or of the other's moments
    // were taken for it.
    for (size_t a = 0; a < n; ++a) {
        ActivityCheck& c = out.activities[a];
        double best = 0;
        for (size_t b = 0; b < n; ++b) {
            double share = 0;
            if (answeredAs[a][b] >= 2 && answeredAs[a][b] * kOftenIn >= c.moments)
                share = double(answeredAs[a][b]) / c.moments;
            if (alarmsOn[a][b] >= 2 && alarmsOn[a][b] * kOftenIn >= askedOn[a][b])
                share = std::max(share, double(alarmsOn[a][b]) / askedOn[a][b]);
            if (share > best) {
                best = share;
                c.confusedWith = activityIds[static_cast<qsizetype>(b)];
                c.confusedName = out.activities[b].name;
            }
        }
    }
    if (control)
        control->report(1.0);
    return out;
}

QString describe(const ActivityCheck& c)
{
    if (c.needsAnother())
        return words::Learning::tr(
                   "“%1”: I cannot tell yet how well I recognise it. Please show it to me once more: then I "
                   "can check myself on one demonstration while learning from the others.")
            .arg(c.name);
    QString how;
    const int t = tenths(c.recognised, c.moments);
    if (c.recognised == c.moments)
        how = words::Learning::tr("I recognised it every time on what you showed me.");
    else if (c.recognised == 0)
        how = words::Learning::tr("I did not recognise it on what you showed me. Please show me more of it.");
    else if (t == 0)
        how = words::Learning::tr(
            "I hardly ever recognised it on what you showed me. Please show me more of it.");
    else if (t == 10)
        how = words::Learning::tr("I recognised it nearly every time on what you showed me.");
    else
        how = t == 1 ? words::Learning::tr("I recognised it 1 time in 10 on what you showed me.")
                     : words::Learning::tr("I recognised it %1 times in 10 on what you showed me.").arg(t);
    if (!c.confusedName.isEmpty())
        how += QLatin1Char(' ') + words::Learning::tr("I often confuse it with “%1”.").arg(c.confusedName);
    else if (c.falseAlarms >= 2 && c.falseAlarms * kOftenIn >= c.otherMoments) {
        const int f = std::max(1, tenths(c.falseAlarms, c.otherMoments));
        how +=
            QLatin1Char(' ') +
            (f == 1 ? words::Learning::tr(
                          "I also thought it was happening 1 time in 10 when you were doing something else.")
                    : words::Learning::tr(
                          "I also thought it was happening %1 times in 10 when you were doing something "
                          "else.")
                          .arg(f));
    }
    return words::Learning::tr("“%1”: %2").arg(c.name, how);
}

} // namespace ts::learn
