#include "learning/activitymodel.h"

#include "learning/recorder.h"
#include "util/words.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>

#include <algorithm>
#include <map>
#include <set>

namespace ts::learn {

float ActivityModel::encode(size_t k, double value) const
{
    const ModelInput& in = inputs[k];
    if (!in.discrete)
        return static_cast<float>(value);
    if (in.twoState)
        return value != 0 ? 1.0f : 0.0f;
    for (size_t c = 0; c < in.codes.size(); ++c)
        if (in.codes[c] == value)
            return static_cast<float>(c);
    return kMissing; // a place never seen in training: unknown
}

QJsonObject ActivityModel::toJson() const
{
    QJsonArray ins;
    for (const ModelInput& in : inputs) {
        QJsonArray codes;
        for (double c : in.codes)
            codes.append(c);
        ins.append(QJsonObject{{QStringLiteral("sensor"), in.sensorId},
                               {QStringLiteral("discrete"), in.discrete},
                               {QStringLiteral("twoState"), in.twoState},
                               {QStringLiteral("codes"), codes}});
    }
    return QJsonObject{{QStringLiteral("inputs"), ins},
                       {QStringLiteral("positives"), positives},
                       {QStringLiteral("negatives"), negatives},
                       {QStringLiteral("model"), model.toJson()}};
}

Result<ActivityModel> ActivityModel::fromJson(const QJsonObject& o, int activityId)
{
    ActivityModel m;
    m.activityId = activityId;
    auto model = BoostedModel::fromJson(o.value(QStringLiteral("model")).toObject());
    if (!model)
        return fail(model.error());
    m.model = std::move(model).value();
    for (const QJsonValue& v : o.value(QStringLiteral("inputs")).toArray()) {
        const QJsonObject io = v.toObject();
        ModelInput in;
        in.sensorId = io.value(QStringLiteral("sensor")).toInt();
        in.discrete = io.value(QStringLiteral("discrete")).toBool();
        in.twoState = io.value(QStringLiteral("twoState")).toBool();
        for (const QJsonValue& c : io.value(QStringLiteral("codes")).toArray())
            in.codes.push_back(c.toDouble());
        m.inputs.push_back(std::move(in));
    }
    if (m.inputs.size() != m.model.attributes().size())
        return fail(words::Learning::tr("The saved model is damaged: its sensors do not match its rules."));
    m.positives = o.value(QStringLiteral("positives")).toInt();
    m.negatives = o.value(QStringLiteral("negatives")).toInt();
    return m;
}

ActivityTrainer::ActivityTrainer(ActivityStore& activities) : m_activities(activities) {}

Result<ActivityModel> ActivityTrainer::train(int activityId, const BoostOptions& options, const TrainControl* control,
                                             TrainReport* report)
{
    auto job = prepare(activityId);
    if (!job)
        return fail(job.error());
    auto m = job->run(options, control, report);
    if (!m)
        return m;
    m->trainedAt = m_activities.sensors().clock().now();
    if (Status s = save(*m); !s)
        return fail(s.error());
    return m;
}

Result<ActivityModel> TrainingJob::run(const BoostOptions& options, const TrainControl* control,
                                       TrainReport* report) const
{
    Dataset weighted = data;
    showme::weightActivity(weighted);
    auto model = BoostedModel::train(weighted, options, control, report);
    if (!model)
        return fail(model.error());
    ActivityModel m = shape;
    m.model = std::move(model).value();
    return m;
}

Status ActivityTrainer::save(const ActivityModel& m)
{
    const QByteArray json = QJsonDocument(m.toJson()).toJson(QJsonDocument::Compact);
    auto q = m_activities.database().run(
        QStringLiteral("INSERT OR REPLACE INTO models (activity_id, trained_at, model, rules_text) VALUES (?, ?, ?, ?)"),
        {m.activityId, m.trainedAt, QString::fromUtf8(json), m.model.rulesText().join('\n')});
    if (!q)
        return fail(q.error());
    return {};
}

Result<TrainingJob> ActivityTrainer::prepare(int activityId) const
{
    const auto activity = m_activities.find(activityId);
    if (!activity)
        return fail(words::Learning::tr("That activity no longer exists."));
    Database& db = m_activities.database();
    const SensorStore& store = m_activities.sensors();

    // Every sample, and whether it shows this activity (or a sub-activity of it).
    const QList<int> family = m_activities.withDescendants(activityId);
    QSet<int> positiveSamples;
    {
        QStringList ids;
        for (int f : family)
            ids << QString::number(f);
        auto q = db.run(QStringLiteral("SELECT DISTINCT sample_id FROM sample_labels WHERE activity_id IN (%1)").arg(ids.join(',')));
        if (!q)
            return fail(q.error());
        while (q->next())
            positiveSamples.insert(q->value(0).toInt());
    }
    auto q = db.run(QStringLiteral("SELECT id, vector FROM samples ORDER BY id"));
    if (!q)
        return fail(q.error());
    std::vector<QHash<int, double>> vectors;
    std::vector<int> cls;
    while (q->next()) {
        vectors.push_back(Recorder::decodeVector(q->value(1).toByteArray()));
        cls.push_back(positiveSamples.contains(q->value(0).toInt()) ? 1 : 0);
    }
    const int pos = static_cast<int>(std::count(cls.begin(), cls.end(), 1));
    const int neg = static_cast<int>(cls.size()) - pos;
    if (vectors.empty())
        return fail(words::Learning::tr("Nothing has been recorded yet. Please show me \"%1\" first.").arg(activity->name));
    if (pos == 0)
        return fail(words::Learning::tr("There is no recording of \"%1\" yet. Please show it to me first.").arg(activity->name));
    if (neg == 0)
        return fail(words::Learning::tr("Everything recorded so far is \"%1\", so there is nothing to tell it apart from. "
                                   "Please also record what you are NOT doing, or another activity.")
                        .arg(activity->name));

    // The inputs: every input sensor seen in the samples that the house still has.
    std::map<int, std::set<double>> seen;
    for (const auto& v : vectors)
        for (auto it = v.begin(); it != v.end(); ++it)
            seen[it.key()].insert(it.value());
    ActivityModel m;
    m.activityId = activityId;
    std::vector<Attribute> attrs;
    QHash<int, QString> placeNames;
    if (auto pq = db.run(QStringLiteral("SELECT id, name FROM locations")))
        while (pq->next())
            placeNames.insert(pq->value(0).toInt(), pq->value(1).toString());
    for (const auto& [id, values] : seen) {
        const SensorState* s = store.find(id);
        if (!s || !Recorder::isInput(*s))
            continue;
        ModelInput in;
        in.sensorId = id;
        const bool binary = std::all_of(values.begin(), values.end(), [](double v) { return v == 0 || v == 1; });
        if (s->kind == SensorKind::Location) {
            QStringList words;
            for (double v : values) {
                in.codes.push_back(v);
                words << (v == 0 ? QStringLiteral("nowhere") : placeNames.value(static_cast<int>(v), QString::number(v)));
            }
            attrs.push_back(Attribute::discrete(s->name, words));
        } else if (binary) {
            in.twoState = true;
            in.codes = {0, 1};
            attrs.push_back(Attribute::discrete(s->name, {s->inactiveWord, s->activeWord}));
        } else {
            in.discrete = false;
            attrs.push_back(Attribute::continuous(s->name));
        }
        m.inputs.push_back(std::move(in));
    }
    Dataset data(attrs, {QStringLiteral("not %1").arg(activity->name), activity->name});
    data.resize(static_cast<int>(vectors.size()));
    for (size_t i = 0; i < vectors.size(); ++i) {
        for (size_t k = 0; k < m.inputs.size(); ++k) {
            const auto it = vectors[i].find(m.inputs[k].sensorId);
            data.setValue(static_cast<int>(i), static_cast<int>(k), it == vectors[i].end() ? kMissing : m.encode(k, *it));
        }
        data.setClass(static_cast<int>(i), cls[i]);
    }
    m.positives = pos;
    m.negatives = neg;
    return TrainingJob{std::move(data), std::move(m)};
}

Result<ActivityModel> ActivityTrainer::load(int activityId) const
{
    auto q = m_activities.database().run(QStringLiteral("SELECT model, trained_at FROM models WHERE activity_id = ?"), {activityId});
    if (!q)
        return fail(q.error());
    if (!q->next())
        return fail(words::Learning::tr("This activity has not been learnt yet."));
    const QJsonDocument doc = QJsonDocument::fromJson(q->value(0).toString().toUtf8());
    if (!doc.isObject())
        return fail(words::Learning::tr("The saved model is damaged and cannot be read; please train it again."));
    auto m = ActivityModel::fromJson(doc.object(), activityId);
    if (m)
        m->trainedAt = q->value(1).toLongLong();
    return m;
}

QList<ActivityModel> ActivityTrainer::loadAll() const
{
    QList<ActivityModel> out;
    auto q = m_activities.database().run(QStringLiteral("SELECT activity_id FROM models ORDER BY activity_id"));
    if (!q)
        return out;
    QList<int> ids;
    while (q->next())
        ids << q->value(0).toInt();
    for (int id : ids)
        if (auto m = load(id))
            out << std::move(m).value();
    return out;
}

} // namespace ts::learn
