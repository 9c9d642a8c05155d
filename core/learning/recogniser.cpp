#include "core/learning/recogniser.h"

#include <cmath>

namespace ts::learn {

Recogniser::Recogniser(ActivityStore& activities) : m_activities(activities) {}

Status Recogniser::reload()
{
    m_models.clear();
    ActivityTrainer trainer(m_activities);
    for (ActivityModel& m : trainer.loadAll())
        if (m_activities.find(m.activityId))
            m_models.push_back({std::move(m), {}, {}, 0, {}});
    rebuildSlots();
    return {};
}

void Recogniser::setModel(ActivityModel model)
{
    removeModel(model.activityId);
    m_models.push_back({std::move(model), {}, {}, 0, {}});
    rebuildSlots();
}

void Recogniser::removeModel(int activityId)
{
    std::erase_if(m_models, [&](const Loaded& l) { return l.model.activityId == activityId; });
    rebuildSlots();
}

void Recogniser::rebuildSlots()
{
    m_liveIds.clear();
    QHash<int, int> slotOf;
    size_t widest = 0;
    for (Loaded& l : m_models) {
        l.inputSlots.clear();
        l.togetherSlots.clear();
        auto slot = [&](int sensorId) {
            if (!slotOf.contains(sensorId)) {
                slotOf.insert(sensorId, static_cast<int>(m_liveIds.size()));
                m_liveIds.push_back(sensorId);
            }
            return slotOf.value(sensorId);
        };
        for (const ModelInput& in : l.model.inputs) {
            l.inputSlots.push_back(slot(in.sensorId));
            std::vector<int> more;
            for (int id : in.together)
                more.push_back(slot(id));
            l.togetherSlots.push_back(std::move(more));
        }
        widest = std::max(widest, l.model.inputs.size());
    }
    m_live.assign(m_liveIds.size(), 0);
    m_row.assign(widest, 0);
}

void Recogniser::row(const Loaded& l, float* out) const
{
    for (size_t k = 0; k < l.inputSlots.size(); ++k) {
        double v = m_live[static_cast<size_t>(l.inputSlots[k])];
        for (int more : l.togetherSlots[k])
            v = ModelInput::either(v, m_live[static_cast<size_t>(more)]);
        out[k] = std::isnan(v) ? kMissing : l.model.encode(k, v);
    }
}

void Recogniser::classify()
{
    const SensorStore& store = m_activities.sensors();
    for (size_t i = 0; i < m_liveIds.size(); ++i) {
        const SensorState* s = store.find(m_liveIds[i]);
        m_live[i] = s ? s->value : std::nan("");
    }
    for (Loaded& l : m_models) {
        row(l, m_row.data());
        l.confidence = l.model.model.shareOf(1, m_row.data());
    }
}

Status Recogniser::onTick(Millis now)
{
    classify();
    // Decide every activity: recognised ones and, through them, their parents.
    QHash<int, bool> target;
    for (Loaded& l : m_models) {
        l.history.emplace_back(now, l.confidence);
        while (!l.history.empty() && l.history.front().first < now - kHistoryWindow)
            l.history.pop_front();
        if (!target.value(l.model.activityId))
            target.insert(l.model.activityId, showme::recognised(l.confidence));
        if (showme::recognised(l.confidence))
            for (int a : m_activities.ancestors(l.model.activityId))
                target.insert(a, true);
    }
    QList<SensorUpdate> updates;
    const SensorStore& store = m_activities.sensors();
    for (const Activity& a : m_activities.all()) {
        if (!target.contains(a.id))
            continue;
        const bool on = target.value(a.id);
        m_active.insert(a.id, on);
        const SensorState* s = store.find(a.sensorId);
        if (s && (s->value != 0) != on)
            updates.append({a.sensorId, on ? 1.0 : 0.0, std::nullopt});
    }
    if (updates.isEmpty())
        return {};
    return m_activities.sensors().setMany(updates);
}

int Recogniser::currentActivity() const
{
    std::vector<double> confidences;
    for (const Loaded& l : m_models)
        confidences.push_back(l.confidence);
    const int best = showme::decide(confidences);
    return best < 0 ? 0 : m_models[static_cast<size_t>(best)].model.activityId;
}

double Recogniser::confidence(int activityId) const
{
    for (const Loaded& l : m_models)
        if (l.model.activityId == activityId)
            return l.confidence;
    return 0;
}

QList<ActivityConfidence> Recogniser::current() const
{
    QList<ActivityConfidence> out;
    for (const Activity& a : m_activities.all()) {
        ActivityConfidence c;
        c.activityId = a.id;
        c.sensorId = a.sensorId;
        c.name = a.name;
        for (const Loaded& l : m_models)
            if (l.model.activityId == a.id) {
                c.confidence = l.confidence;
                c.hasModel = true;
            }
        c.active = m_active.value(a.id);
        out << c;
    }
    return out;
}

QStringList Recogniser::why(int activityId) const
{
    for (const Loaded& l : m_models) {
        if (l.model.activityId != activityId)
            continue;
        std::vector<float> r(l.model.inputs.size());
        row(l, r.data());
        return l.model.model.decidingRules(r.data());
    }
    return {};
}

std::vector<std::pair<Millis, double>> Recogniser::history(int activityId, Millis window) const
{
    std::vector<std::pair<Millis, double>> out;
    for (const Loaded& l : m_models)
        if (l.model.activityId == activityId && !l.history.empty()) {
            const Millis from = l.history.back().first - window;
            for (const auto& h : l.history)
                if (h.first >= from)
                    out.push_back(h);
        }
    return out;
}

} // namespace ts::learn
