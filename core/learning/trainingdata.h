#pragma once
// TrainingData: every stored Show Me moment read once from the database (its input vector, the
// activities it is labelled with, the recording it belongs to), and from it the yes/no data set of one
// activity, on all moments or on a chosen part of them (the self-check leaves one recording out).
// ActivityTrainer::prepare and the self-check (selfcheck.h) both build their data here, so the check
// learns exactly as "Learn it" does: the same inputs, the same joined places (placegroups.h).

#include "core/learning/activitymodel.h"
#include "core/learning/placegroups.h"

#include <QHash>
#include <QSet>
#include <vector>

namespace ts::learn {

struct StoredMoment
{
    int recordingId = 0;
    QHash<int, double> vector; ///< sensor id -> value
    QSet<int> labels;          ///< activity ids it is labelled with
};

struct TrainingData
{
    std::vector<StoredMoment> moments; ///< in the order they were stored
    QHash<int, QString> placeNames;
    std::vector<PlaceGroup> groups;
};

/// On the database's thread: every stored moment, the place names and the house's place groups.
Result<TrainingData> readTrainingData(const ActivityStore& activities);

/// The activity's data set (it against everything else) from the moments `use` marks (all when null),
/// or the plain reason there is nothing to learn. Places of one group are joined unless these moments
/// tell them apart for this activity.
Result<TrainingJob> makeJob(const ActivityStore& activities, const TrainingData& data, int activityId,
                            const std::vector<char>* use = nullptr);

/// Whether a moment shows the activity (or one of its sub-activities): `family` from withDescendants.
bool shows(const StoredMoment& m, const QList<int>& family);

} // namespace ts::learn
