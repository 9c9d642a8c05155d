#pragma once
// Recogniser: Show Me's live recognition (paper III-C5). Every tick it reads the live sensor vector
// from the SensorStore, classifies it with every activity's model and sets the activity sensors: 1
// when the activity is recognised (its vote share above 50 %, showmeconfig.h, as `teachshow evaluate`
// judges it), else 0; a recognised sub-activity
// makes its parent (and grandparent) true too. It keeps each activity's confidence for the live
// bars, a short history for the confidence chart, and can say which rules fired ("why").

#include "core/learning/activitymodel.h"

#include <QHash>
#include <deque>

namespace ts::learn {

struct ActivityConfidence
{
    int activityId = 0;
    int sensorId = 0;
    QString name;
    double confidence = 0; ///< 0..1, the model's own figure (0 when it has none)
    bool active = false;   ///< what the activity sensor was set to (includes "implied by a sub-activity")
    bool hasModel = false;
};

class Recogniser
{
public:
    explicit Recogniser(ActivityStore& activities);

    /// Loads every saved model (call at start-up and after the activities changed).
    Status reload();
    /// Uses a freshly trained model at once.
    void setModel(ActivityModel model);
    void removeModel(int activityId);

    /// Classifies the live vector and updates the activity sensors (only those whose value changes).
    Status onTick(Millis now);
    /// Just the classification (no sensor writes): what onTick does first. The hot path.
    void classify();

    double confidence(int activityId) const;
    /// The one answer for this moment, decided as `teachshow evaluate` decides a slice
    /// (showme::decide): the most confident recognised activity, or 0 when none is.
    int currentActivity() const;
    QList<ActivityConfidence> current() const;
    /// The rules behind the activity's current answer, in plain words.
    /// The rules that decide the current answer, the same lines "Read the rules" shows
    /// (BoostedModel::decidingRules).
    QStringList why(int activityId) const;
    /// (time, confidence) over the last `window`; kept for kHistoryWindow.
    std::vector<std::pair<Millis, double>> history(int activityId, Millis window) const;
    static constexpr Millis kHistoryWindow = 10 * kMinute;

    int modelCount() const { return static_cast<int>(m_models.size()); }
    /// When onTick() could next answer differently with no sensor changing (fast headless time jumps
    /// to it). The live vector is sensor values only (ModelInput), so never: a model input that reads
    /// the time (time of day, "minutes since") must answer its next change here.
    Millis nextChange() const { return kNever; }

private:
    struct Loaded
    {
        ActivityModel model;
        std::vector<int> inputSlots;                 ///< per input: its place in m_live
        std::vector<std::vector<int>> togetherSlots; ///< per input: its further sensors' places
        double confidence = 0;
        std::deque<std::pair<Millis, double>> history;
    };
    void rebuildSlots();
    void row(const Loaded& l, float* out) const;

    ActivityStore& m_activities;
    std::vector<Loaded> m_models;
    std::vector<int> m_liveIds; ///< every sensor any model reads
    std::vector<double> m_live; ///< their values this tick (NaN: sensor gone)
    std::vector<float> m_row;
    QHash<int, bool> m_active; ///< activity id -> what we set
};

} // namespace ts::learn
