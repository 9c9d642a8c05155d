#pragma once
// SelfCheck: how well Show Me recognises each activity on the person's own demonstrations, told to
// them in plain words after learning ("I recognised it 9 times in 10 on what you showed me"; "I often
// confuse it with ..."). Leave one recording out: for each recording, every activity is learnt from
// the other recordings exactly as "Learn it" learns it (trainingdata.h, showme::boostOptions and the
// same weighting), and its moments are answered as the Recogniser answers live (an activity is
// recognised above 50 %, or when a sub-activity of it is; one answer per moment by showme::decide).
// Every moment is answered once, by models that never saw its recording.
//
// Cost: one training per activity per fold; at most kMaxFolds folds (with more recordings, fold k
// leaves out every kMaxFolds-th recording), so at most kMaxFolds times what "Learn it" itself costs.
// An activity shown in a single recording cannot be checked this way: it needs another demonstration.

#include "core/learning/control.h"
#include "core/learning/trainingdata.h"

#include <vector>

namespace ts::learn {

struct ActivityCheck
{
    int activityId = 0;
    QString name;
    int recordings = 0;   ///< recordings that show it
    int moments = 0;      ///< its moments answered by models that had it from other recordings
    int recognised = 0;   ///< of them, the moments at which it was recognised
    int otherMoments = 0; ///< moments of something else (other activities, what the person is NOT doing)
    int falseAlarms = 0;  ///< of them, the moments at which it was recognised all the same
    int confusedWith = 0; ///< the activity it is often confused with (0: none)
    QString confusedName;

    /// Nothing could be checked: it was shown in one recording only.
    bool needsAnother() const { return moments == 0; }
};

struct SelfCheckResult
{
    std::vector<ActivityCheck> activities; ///< in the order asked
    int folds = 0;
    int trainings = 0; ///< models learnt for the check
};

constexpr int kMaxFolds = 10;
/// "Often": at least one moment in kOftenIn (decision 162).
constexpr int kOftenIn = 5;

/// How many folds the check makes for these moments (one per recording, at most kMaxFolds).
int foldCount(const TrainingData& data);

/// Checks the activities (ids) on the stored moments; fails only when cancelled.
Result<SelfCheckResult> selfCheck(const ActivityStore& activities, const TrainingData& data,
                                  const QList<int>& activityIds, const TrainControl* control = nullptr);

/// The check of one activity in plain words, one or more sentences (translated).
QString describe(const ActivityCheck& check);

} // namespace ts::learn
