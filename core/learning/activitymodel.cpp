#include "core/learning/activitymodel.h"

#include "core/learning/recorder.h"
#include "core/learning/trainingdata.h"
#include "core/util/words.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <cmath>

namespace ts::learn {

float ActivityModel::encode(size_t k, double value) const
{
    const ModelInput& in = inputs[k];
    if (!in.discrete)
        return static_cast<float>(value);
    if (in.twoState)
        return value != 0 ? 1.0f : 0.0f;
    for (const auto& [place, as] : in.sameAs)
        if (place == value) {
            value = as;
            break;
        }
    for (size_t c = 0; c < in.codes.size(); ++c)
        if (in.codes[c] == value)
            return static_cast<float>(c);
    return kMissing; // a place never seen in training: unknown
}

double ModelInput::either(double a, double b)
{
    if (std::isnan(a))
        return b;
    if (std::isnan(b))
        return a;
    return a != 0 || b != 0 ? 1 : 0;
}

QJsonObject ActivityModel::toJson() const
{
    QJsonArray ins;
    for (const ModelInput& in : inputs) {
        QJsonArray codes;
        for (double c : in.codes)
            codes.append(c);
        QJsonObject io{{QStringLiteral("sensor"), in.sensorId},
                       {QStringLiteral("discrete"), in.discrete},
                       {QStringLiteral("twoState"), in.twoState},
                       {QStringLiteral("codes"), codes}};
        if (!in.together.empty()) {
            QJsonArray together;
            for (int id : in.together)
                together.append(id);
            io.insert(QStringLiteral("together"), together);
        }
        if (!in.sameAs.empty()) {
            QJsonArray sameAs;
            for (const auto& [place, as] : in.sameAs)
                sameAs.append(QJsonArray{place, as});
            io.insert(QStringLiteral("sameAs"), sameAs);
        }
        ins.append(io);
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
        for (const QJsonValue& t : io.value(QStringLiteral("together")).toArray())
            in.together.push_back(t.toInt());
        for (const QJsonValue& p : io.value(QStringLiteral("sameAs")).toArray())
            in.sameAs.emplace_back(p.toArray().at(0).toDouble(), p.toArray().at(1).toDouble());
        m.inputs.push_back(std::move(in));
    }
    if (m.inputs.size() != m.model.attributes().size())
        return fail(words::Learning::tr("The saved model is damaged: its sensors do not match its rules."));
    m.positives = o.value(QStringLiteral("positives")).toInt();
    m.negatives = o.value(QStringLiteral("negatives")).toInt();
    return m;
}

ActivityTrainer::ActivityTrainer(ActivityStore& activities) : m_activities(activities) {}

Result<ActivityModel> ActivityTrainer::train(int activityId, const BoostOptions& options,
                                             const TrainControl* control, TrainReport* report)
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
        QStringLiteral(
            "INSERT OR REPLACE INTO models (activity_id, trained_at, model, rules_text) VALUES (?, ?, ?, ?)"),
        {m.activityId, m.trainedAt, QString::fromUtf8(json), m.model.rulesText().join('\n')});
    if (!q)
        return fail(q.error());
    return {};
}

Result<TrainingJob> ActivityTrainer::prepare(int activityId) const
{
    if (!m_activities.find(activityId))
        return fail(words::Learning::tr("That activity no longer exists."));
    auto data = readTrainingData(m_activities);
    if (!data)
        return fail(data.error());
    return makeJob(m_activities, *data, activityId);
}

Result<ActivityModel> ActivityTrainer::load(int activityId) const
{
    auto q = m_activities.database().run(
        QStringLiteral("SELECT model, trained_at FROM models WHERE activity_id = ?"), {activityId});
    if (!q)
        return fail(q.error());
    if (!q->next())
        return fail(words::Learning::tr("This activity has not been learnt yet."));
    const QJsonDocument doc = QJsonDocument::fromJson(q->value(0).toString().toUtf8());
    if (!doc.isObject())
        return fail(
            words::Learning::tr("The saved model is damaged and cannot be read; please train it again."));
    auto m = ActivityModel::fromJson(doc.object(), activityId);
    if (m)
        m->trainedAt = q->value(1).toLongLong();
    return m;
}

QList<ActivityModel> ActivityTrainer::loadAll() const
{
    QList<ActivityModel> out;
    auto q =
        m_activities.database().run(QStringLiteral("SELECT activity_id FROM models ORDER BY activity_id"));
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
