#pragma once
// Files `teachshow evaluate` writes: the slices as ARFF (Weka's format, one train/test pair per
// leave-one-day-out fold, so Weka's J48 runs on exactly the same cases), ROC points as CSV, and the
// ROC picture (the paper's Fig. 5) as SVG; and the JSON form of what it prints (`--json`).

#include "core/learning/evaluator.h"
#include "core/learning/eventlog.h"

#include <QJsonObject>

namespace ts::learn::evalreport {

/// Writes fold-NN-train.arff and fold-NN-test.arff into folder (created if needed).
Status exportFolds(const SliceSet& slices, const QString& folder, const QString& relation, int maxFolds = 0);
Status writeArff(const Dataset& data, const std::vector<int>& rows, const QString& path,
                 const QString& relation);
/// "class,threshold,tpr,fpr" lines.
QString rocCsv(const EvalResult& r);
QString rocSvg(const EvalResult& r, const QString& title);
Status writeText(const QString& path, const QString& text);

/// The data set as read: name, house, format, sizes, every skipped line and every warning.
QJsonObject logJson(const EventLog& log);
/// One representation's figures (per class: precision, recall, F1 and, per activity model, its rules).
QJsonObject resultJson(const EvalResult& r, const QString& representation);

} // namespace ts::learn::evalreport
