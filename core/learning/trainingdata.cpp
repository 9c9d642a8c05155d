#include "core/learning/trainingdata.h"

#include "core/learning/recorder.h"
#include "core/util/words.h"

#include <algorithm>
#include <map>
#include <set>

namespace ts::learn {

Result<TrainingData> readTrainingData(const ActivityStore& activities)
{
    Database& db = activities.database();
    TrainingData out;
    QHash<int, qsizetype> indexOf; // sample id -> moment
    auto q = db.run(QStringLiteral("SELECT id, recording_id, vector FROM samples ORDER BY id"));
    if (!q)
        return fail(q.error());
    while (q->next()) {
        indexOf.insert(q->value(0).toInt(), static_cast<qsizetype>(out.moments.size()));
        out.moments.push_back({q->value(1).toInt(), Recorder::decodeVector(q->value(2).toByteArray()), {}});
    }
    auto l = db.run(QStringLiteral("SELECT sample_id, activity_id FROM sample_labels"));
    if (!l)
        return fail(l.error());
    while (l->next())
        if (const auto it = indexOf.find(l->value(0).toInt()); it != indexOf.end())
            out.moments[static_cast<size_t>(*it)].labels.insert(l->value(1).toInt());
    if (auto pq = db.run(QStringLiteral("SELECT id, name FROM locations")))
        while (pq->next())
            out.placeNames.insert(pq->value(0).toInt(), pq->value(1).toString());
    out.groups = storedPlaceGroups(db);
    return out;
}

bool shows(const StoredMoment& m, const QList<int>& family)
{
    return std::any_of(family.begin(), family.end(), [&](int a) { return m.labels.contains(a); });
}

Result<TrainingJob> makeJob(const ActivityStore& activities, const TrainingData& data, int activityId,
                            const std::vector<char>* use)
{
    const auto activity = activities.find(activityId);
    if (!activity)
        return fail(words::Learning::tr("That activity no longer exists."));
    const SensorStore& store = activities.sensors();
    const QList<int> family = activities.withDescendants(activityId);

    std::vector<QHash<int, double>> vectors;
    std::vector<int> cls;
    for (size_t i = 0; i < data.moments.size(); ++i)
        if (!use || (*use)[i]) {
            vectors.push_back(data.moments[i].vector);
            cls.push_back(shows(data.moments[i], family) ? 1 : 0);
        }
    const int pos = static_cast<int>(std::count(cls.begin(), cls.end(), 1));
    const int neg = static_cast<int>(cls.size()) - pos;
    if (vectors.empty())
        return fail(words::Learning::tr("Nothing has been recorded yet. Please show me \"%1\" first.")
                        .arg(activity->name));
    if (pos == 0)
        return fail(words::Learning::tr("There is no recording of \"%1\" yet. Please show it to me first.")
                        .arg(activity->name));
    if (neg == 0)
        return fail(words::Learning::tr(
                        "Everything recorded so far is \"%1\", so there is nothing to tell it apart from. "
                        "Please also record what you are NOT doing, or another activity.")
                        .arg(activity->name));

    QList<int> locationSensors;
    for (const SensorState& s : store.all())
        if (s.kind == SensorKind::Location && Recorder::isInput(s))
            locationSensors << s.id;
    // The groups these moments do not tell apart are joined (decision 160).
    std::vector<const PlaceGroup*> joinedGroups;
    for (const PlaceGroup& g : data.groups)
        if (!keptApart(g, vectors, cls, locationSensors)) {
            joinedGroups.push_back(&g);
            for (auto& v : vectors)
                v = joined(g, v, locationSensors);
        }
    auto groupOfPlace = [&](double v) -> const PlaceGroup* {
        for (const PlaceGroup* g : joinedGroups)
            if (g->places.contains(static_cast<int>(v)))
                return g;
        return nullptr;
    };
    auto groupOfSensor = [&](int id) -> const PlaceGroup* {
        for (const PlaceGroup* g : joinedGroups)
            if (!g->sensors.isEmpty() && g->sensors.first() == id)
                return g;
        return nullptr;
    };

    // The inputs: every input sensor seen in the moments that the house still has.
    std::map<int, std::set<double>> seen;
    for (const auto& v : vectors)
        for (auto it = v.begin(); it != v.end(); ++it)
            seen[it.key()].insert(it.value());
    ActivityModel m;
    m.activityId = activityId;
    std::vector<Attribute> attrs;
    for (const auto& [id, values] : seen) {
        const SensorState* s = store.find(id);
        if (!s || !Recorder::isInput(*s))
            continue;
        ModelInput in;
        in.sensorId = id;
        const bool binary =
            std::all_of(values.begin(), values.end(), [](double v) { return v == 0 || v == 1; });
        if (s->kind == SensorKind::Location) {
            QStringList words;
            for (double v : values) {
                in.codes.push_back(v);
                const PlaceGroup* g = groupOfPlace(v);
                words << (v == 0 ? QStringLiteral("nowhere")
                          : g    ? g->name
                                 : data.placeNames.value(static_cast<int>(v), QString::number(v)));
                if (g)
                    for (int other : g->places.mid(1))
                        in.sameAs.emplace_back(other, v);
            }
            attrs.push_back(Attribute::discrete(s->name, words));
        } else if (binary) {
            in.twoState = true;
            in.codes = {0, 1};
            QString name = s->name;
            if (const PlaceGroup* g = groupOfSensor(id)) {
                name = g->name;
                in.together.assign(g->sensors.begin() + 1, g->sensors.end());
            }
            attrs.push_back(Attribute::discrete(name, {s->inactiveWord, s->activeWord}));
        } else {
            in.discrete = false;
            attrs.push_back(Attribute::continuous(s->name));
        }
        m.inputs.push_back(std::move(in));
    }
    Dataset set(attrs, {QStringLiteral("not %1").arg(activity->name), activity->name});
    set.resize(static_cast<int>(vectors.size()));
    for (size_t i = 0; i < vectors.size(); ++i) {
        for (size_t k = 0; k < m.inputs.size(); ++k) {
            const auto it = vectors[i].find(m.inputs[k].sensorId);
            set.setValue(static_cast<int>(i), static_cast<int>(k),
                         it == vectors[i].end() ? kMissing : m.encode(k, *it));
        }
        set.setClass(static_cast<int>(i), cls[i]);
    }
    m.positives = pos;
    m.negatives = neg;
    return TrainingJob{std::move(set), std::move(m)};
}

} // namespace ts::learn
