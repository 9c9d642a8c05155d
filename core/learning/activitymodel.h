#pragma once
// ActivityModel: one activity's learnt model (it against everything else) with the sensors it reads,
// trained from the stored Show Me samples by ActivityTrainer and kept in the models table as JSON.
//
// Positives are the samples labelled with the activity or one of its sub-activities; negatives are
// every other sample recorded (other activities and "what I am not doing"). Two-state sensors become
// discrete attributes worded with the sensor's own on/off words, location sensors discrete attributes
// worded with the place names, any other number a continuous attribute. The places and pressure
// sensors of one piece of furniture are one input unless the demonstrations tell them apart
// (placegroups.h, trainingdata.h).

#include "core/learning/activitystore.h"
#include "core/learning/boostedmodel.h"
#include "core/learning/showmeconfig.h"

namespace ts::learn {

struct ModelInput
{
    int sensorId = 0;
    bool discrete = true;
    std::vector<double> codes; ///< discrete: the sensor value of each attribute value
    bool twoState = false;     ///< discrete 0/1: any non-zero value is the second code
    /// Two-state: more sensors read as this one, on when any is (the seats of one sofa, placegroups.h).
    std::vector<int> together;
    /// Location: places that count as another place (a seat of the sofa as the sofa's first seat).
    std::vector<std::pair<double, double>> sameAs;

    /// What a two-state input reads from one more of its sensors: on when either is (NaN: unknown).
    static double either(double a, double b);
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

/// The data for one training run, read from the database: plain values, so run() may be called on a
/// worker thread (Qt's database connections belong to the thread that opened them).
struct TrainingJob
{
    Dataset data;
    ActivityModel shape; ///< inputs and counts; run() adds the learnt model
    Result<ActivityModel> run(const BoostOptions& options = showme::boostOptions(),
                              const TrainControl* control = nullptr, TrainReport* report = nullptr) const;
};

class ActivityTrainer
{
public:
    explicit ActivityTrainer(ActivityStore& activities);

    /// On the database's thread: the samples as a dataset, or the plain reason there is nothing to learn.
    Result<TrainingJob> prepare(int activityId) const;
    /// On the database's thread: stores a model (replacing the activity's older one).
    Status save(const ActivityModel& model);

    /// prepare(), run() and save() in one go, on the calling thread.
    /// Trains the activity's model from every stored sample and saves it (replacing an older one).
    /// Refuses, saving nothing, when there is nothing to learn from or nothing to contrast it with.
    Result<ActivityModel> train(int activityId, const BoostOptions& options = showme::boostOptions(),
                                const TrainControl* control = nullptr, TrainReport* report = nullptr);
    Result<ActivityModel> load(int activityId) const;
    /// Every saved model that can be read (damaged ones are skipped).
    QList<ActivityModel> loadAll() const;

private:
    ActivityStore& m_activities;
};

} // namespace ts::learn
