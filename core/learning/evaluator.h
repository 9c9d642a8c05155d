#pragma once
// Leave-one-day-out evaluation on time slices: each day is tested once by models trained on all the other
// days; the answers are pooled into one confusion matrix. By default the learner is Show Me's own (one
// boosted rule-set model per activity, decided as the live Recogniser decides, showmeconfig.h); the
// multi-class boosted learner (one model with k classes) is there for comparison with J48.
// Figures: time-slice accuracy (share of slices right), class accuracy (mean per-class recall),
// per-class precision / recall / F1, and ROC points per class (the class's vote share as the score).
// The folds are independent, so several are trained at once (one per core by default); their answers are
// pooled in the order of the days, so the figures are the same for any number of threads.

#include "core/learning/boostedmodel.h"
#include "core/learning/slicer.h"

namespace ts::learn {

struct EvalOptions
{
    BoostOptions boost;
    bool oneModelPerActivity = true; ///< Show Me's form; false: one multi-class model
    int maxFolds = 0; ///< 0: every day; otherwise only the first maxFolds days are tested (quick runs)
    int threads = 0;  ///< folds trained at once: 0, one per core; 1, each on the calling thread in turn
};

struct ClassFigures
{
    QString name;
    int support = 0; ///< slices of this class
    double precision = 0, recall = 0, f1 = 0;
};

struct RocPoint
{
    double threshold = 0, tpr = 0, fpr = 0;
};

struct EvalResult
{
    QStringList classes;
    Eigen::MatrixXi confusion; ///< rows: truth, columns: answer
    double sliceAccuracy = 0;
    double classAccuracy = 0;
    double majority = 0; ///< share of the commonest class among the tested slices
    std::vector<ClassFigures> perClass;
    std::vector<std::vector<RocPoint>> roc; ///< per class
    double trainSeconds = 0;                ///< summed over folds (each fold's wall clock)
    double wallSeconds = 0;                 ///< the whole evaluation on the clock (folds overlap)
    int threads = 1;                        ///< folds that were trained at once
    double meanTrials = 0;
    int folds = 0;
    std::vector<double> meanRules; ///< per class (one model per activity): rules per fold's model, mean
    std::vector<int> maxRules;     ///< and the most in any fold
};

Result<EvalResult> leaveOneDayOut(const SliceSet& slices, const EvalOptions& options,
                                  const TrainControl* control = nullptr);

/// Per-fold rows of the slices: the test day's slices and everything else.
void foldRows(const SliceSet& slices, int day, std::vector<int>& train, std::vector<int>& test);

} // namespace ts::learn
