#pragma once
// ActivityModel: one activity's learnt model (it against everything else) with the sensors it reads,
// trained from the stored Show Me samples by ActivityTrainer and kept in the models table as JSON.
//
// Positives are the samples labelled with the activity or one of its sub-activities; negatives are
// every other sample recorded (other activities and "what I am not doing"). Two-state sensors become
// discrete attributes worded with the sensor's own on/off words, location sensors discrete attributes
// worded with the place names, any other number a continuous attribute.

#include "learning/activitystore.h"
#include "learning/boostedmodel.h"

namespace ts::learn {

struct ModelInput
{
    int sensorId = 0;
    bool discrete = true;
    std::vector<double> codes; ///< discrete: the sensor value of each attribute value
    bool twoState = false;     ///< discrete 0/1: any non-zero value is the second code
};

struct ActivityModel
{
    int activityId = 0;
    Millis trainedAt = 0;
    std::vector<ModelInput> inputs;
    BoostedModel model;
    int positives = 0, negatives = 0;

    /// The attribute value of one sensor value for input k.
    float encode(size_t k, double value) const;
    QJsonObject toJson() const;
    static Result<ActivityModel> fromJson(const QJsonObject& o, int activityId);
};

class ActivityTrainer
{
public:
    explicit ActivityTrainer(ActivityStore& activities);

    /// Trains the activity's model from every stored sample and saves it (replacing an older one).
    /// Refuses, saving nothing, when there is nothing to learn from or nothing to contrast it with.
    Result<ActivityModel> train(int activityId, const BoostOptions& options = {}, const TrainControl* control = nullptr,
                                TrainReport* report = nullptr);
    Result<ActivityModel> load(int activityId) const;
    /// Every saved model that can be read (damaged ones are skipped).
    QList<ActivityModel> loadAll() const;

private:
    ActivityStore& m_activities;
};

} // namespace ts::learn
