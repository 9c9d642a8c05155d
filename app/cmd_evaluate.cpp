// `teachshow evaluate`: the Show Me learner on a public sensor/activity log, by the field's standard
// protocol (60 s slices, leave one day out, raw / change point / last fired). With no options it judges
// exactly what Show Me runs in the window (showmeconfig.h); the options are for comparison, including
// the multi-class learner and the files to compare it with Weka's J48 (scripts/j48.sh) on the same folds.
#include "app/commands.h"
#include "core/learning/evalreport.h"
#include "core/learning/evaluator.h"
#include "core/learning/eventlog.h"
#include "core/learning/onevsrest.h"
#include "core/learning/showmeconfig.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTextStream>

namespace ts::app {

namespace {

using namespace ts::learn;

QString pct(double v)
{
    return QString::number(100 * v, 'f', 1);
}

struct Setup
{
    QList<Representation> reps;
    SliceOptions slices;
    EvalOptions eval;
    bool showMeFeatures = true;
    QString form;
};

/// Reads the options; an empty string when they are fine, else what is wrong.
QString readOptions(const QCommandLineParser& parser, const EventLog& log, Setup& s)
{
    const QString repText = parser.value(QStringLiteral("representation"));
    if (repText == QStringLiteral("all"))
        s.reps = {Representation::Raw, Representation::ChangePoint, Representation::LastFired};
    for (const QString& r : repText.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        if (r == QStringLiteral("all"))
            continue;
        const auto rep = representationFromName(r.trimmed());
        if (!rep)
            return QStringLiteral("\"%1\" is not a representation; use raw, change, last or all.").arg(r);
        s.reps << *rep;
    }
    const QString features = parser.value(QStringLiteral("features")).trimmed().toLower();
    s.showMeFeatures = features == QStringLiteral("showme");
    if (s.showMeFeatures) {
        const FeatureOptions f = showme::featureOptions(log.dayCount());
        s.slices.timeOfDay = f.timeOfDay;
        s.slices.sinceFired = f.sinceChanged;
    }
    for (const QString& f :
         (s.showMeFeatures ? QString() : features).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const QString n = f.trimmed();
        if (!QStringList{"time", "since", "previous", "all", "none"}.contains(n))
            return QStringLiteral("\"%1\" is not a feature; use showme, time, since, previous, all or none.")
                .arg(f);
        s.slices.timeOfDay |= n == QStringLiteral("time") || n == QStringLiteral("all");
        s.slices.sinceFired |= n == QStringLiteral("since") || n == QStringLiteral("all");
        s.slices.previousActivity |= n == QStringLiteral("previous") || n == QStringLiteral("all");
    }
    bool ok = false;
    s.eval.boost = showme::boostOptions();
    s.eval.boost.trials = parser.value(QStringLiteral("trials")).toInt(&ok);
    if (!ok || s.eval.boost.trials < 1 || s.eval.boost.trials > 100)
        return QStringLiteral("--trials takes a number from 1 to 100.");
    s.eval.maxFolds = parser.value(QStringLiteral("folds")).toInt(&ok);
    if (!ok || s.eval.maxFolds < 0)
        return QStringLiteral("--folds takes a number (0: every day).");
    s.eval.threads = parser.value(QStringLiteral("threads")).toInt(&ok);
    if (!ok || s.eval.threads < 0 || s.eval.threads > 64)
        return QStringLiteral("--threads takes a number from 0 (one per core) to 64.");
    const QString learner = parser.value(QStringLiteral("learner"));
    if (learner != QStringLiteral("showme") && learner != QStringLiteral("multiclass"))
        return QStringLiteral("--learner is showme or multiclass.");
    s.eval.oneModelPerActivity = learner == QStringLiteral("showme");
    if (!s.eval.oneModelPerActivity)
        s.eval.boost.tree.minCasesShare = 0; // the multi-class model is compared with J48: C4.5's own minimum
    s.form = parser.value(QStringLiteral("form"));
    if (s.form.isEmpty())
        s.form = s.eval.oneModelPerActivity ? QStringLiteral("rules") : QStringLiteral("trees");
    if (s.form != QStringLiteral("trees") && s.form != QStringLiteral("rules"))
        return QStringLiteral("--form is trees or rules.");
    s.eval.boost.trees = s.form == QStringLiteral("trees");
    return {};
}

QString describeSetup(const Setup& s, const EventLog& log)
{
    QStringList extras;
    if (s.slices.timeOfDay)
        extras << QStringLiteral("the hour of day");
    if (s.slices.sinceFired)
        extras << QStringLiteral("the minutes since each sensor changed");
    if (s.slices.previousActivity)
        extras << QStringLiteral("the previous activity");
    const QString features =
        extras.isEmpty() ? QStringLiteral("the sensors alone") : extras.join(QStringLiteral(", "));
    const bool live = s.showMeFeatures && s.eval.oneModelPerActivity && s.form == QStringLiteral("rules") &&
                      s.eval.boost.trials == showme::boostOptions().trials;
    if (live)
        return QStringLiteral(
                   "Judging exactly what Show Me uses in the window: one model per activity (boosted rule "
                   "sets, up to %1 trials); an activity is recognised above %2 %, the most confident one "
                   "wins a slice (the first listed on a tie), and none above %2 % means \"none of them\" "
                   "(idle).\nFeatures: %3, as Show Me uses them for examples spanning %4 days.\n")
            .arg(s.eval.boost.trials)
            .arg(qRound(showme::kThreshold * 100))
            .arg(features)
            .arg(log.dayCount());
    return QStringLiteral(
               "Comparing (not what Show Me uses in the window; run without options for that): %1, "
               "boosted %2 (up to %3 trials).\nFeatures: %4.\n")
        .arg(s.eval.oneModelPerActivity ? QStringLiteral("one model per activity")
                                        : QStringLiteral("one multi-class model"),
             s.form)
        .arg(s.eval.boost.trials)
        .arg(features);
}

void printFigures(QTextStream& out, const EvalResult& r, bool perActivity)
{
    out << QStringLiteral("  time-slice accuracy %1 %   class accuracy %2 %   majority class %3 %\n")
               .arg(pct(r.sliceAccuracy), pct(r.classAccuracy), pct(r.majority));
    out << QStringLiteral("  %1 folds, training %2 s in all (%3 trials per model on average); %4 s on the "
                          "clock, %5 at a time\n")
               .arg(r.folds)
               .arg(r.trainSeconds, 0, 'f', 2)
               .arg(r.meanTrials, 0, 'f', 1)
               .arg(r.wallSeconds, 0, 'f', 2)
               .arg(r.threads);
    out << QStringLiteral("  %1 %2 %3 %4 %5%6\n")
               .arg(QStringLiteral("activity"), -22)
               .arg(QStringLiteral("slices"), 7)
               .arg(QStringLiteral("precision"), 10)
               .arg(QStringLiteral("recall"), 7)
               .arg(QStringLiteral("F1"), 6)
               .arg(perActivity ? QStringLiteral("  rules (mean / most in a fold)") : QString());
    for (size_t c = 0; c < r.perClass.size(); ++c) {
        const ClassFigures& f = r.perClass[c];
        const QString rules =
            perActivity && c > 0
                ? QStringLiteral("  %1 / %2").arg(r.meanRules[c], 0, 'f', 1).arg(r.maxRules[c])
                : QString();
        out << QStringLiteral("  %1 %2 %3 %4 %5%6\n")
                   .arg(f.name.left(22), -22)
                   .arg(f.support, 7)
                   .arg(pct(f.precision), 10)
                   .arg(pct(f.recall), 7)
                   .arg(pct(f.f1), 6)
                   .arg(rules);
    }
}

int run(QCommandLineParser& parser)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    const bool json = parser.isSet(QStringLiteral("json"));
    auto log = logimport::load(parser.value(QStringLiteral("data")),
                               ImportOptions{parser.isSet(QStringLiteral("strict"))});
    if (!log) {
        err << log.error() << Qt::endl;
        return 1;
    }
    Setup setup;
    if (const QString wrong = readOptions(parser, *log, setup); !wrong.isEmpty()) {
        err << wrong << Qt::endl;
        return 1;
    }
    const QString outDir = parser.value(QStringLiteral("out"));
    if (!outDir.isEmpty() && !QDir().mkpath(outDir)) {
        err << QStringLiteral("Cannot create the folder %1.").arg(outDir) << Qt::endl;
        return 1;
    }
    if (!json) {
        out << describeSetup(setup, *log);
        if (!log->skipped.empty())
            out << QStringLiteral("Skipped %1 lines that could not be read (--strict refuses instead):\n")
                       .arg(log->skipped.size());
        for (const SkippedLine& l : log->skipped)
            out << QStringLiteral("  %1, line %2: %3\n").arg(l.file, QString::number(l.line), l.what);
        for (const QString& w : log->warnings)
            out << QStringLiteral("Warning: %1\n").arg(w);
        out << '\n';
        out.flush();
    }
    QJsonArray results;
    for (Representation rep : setup.reps) {
        setup.slices.representation = rep;
        const QString name = representationName(rep);
        const SliceSet slices = makeSlices(*log, setup.slices);
        if (!json)
            out << QStringLiteral(
                       "%1: %2 sensors, %3 activities, %4 slices of %5 s, %6 days; representation %7\n")
                       .arg(log->title(), QString::number(log->sensors.size()),
                            QString::number(log->activities.size()), QString::number(slices.data.size()),
                            QString::number(setup.slices.width / kSecond),
                            QString::number(slices.dayName.size()), name);
        out.flush();
        auto r = leaveOneDayOut(slices, setup.eval);
        if (!r) {
            err << r.error() << Qt::endl;
            return 1;
        }
        QJsonObject result = evalreport::resultJson(*r, name);
        if (!json)
            printFigures(out, *r, setup.eval.oneModelPerActivity);
        if (setup.eval.oneModelPerActivity) {
            // The rules a carer would read: each activity's model learnt from every day.
            auto all = OneVsRest::train(slices.data, setup.eval.boost);
            QJsonObject rulesJson;
            if (all && !json)
                out << QStringLiteral("  Rules per activity, learnt from every day:\n");
            for (int a = 0; all && a < all->activityCount(); ++a) {
                const BoostedModel* m = all->model(a);
                const QString activity = slices.data.classes()[a + 1];
                const QStringList rules = m ? m->rulesText() : QStringList();
                rulesJson.insert(activity, QJsonArray::fromStringList(rules));
                if (json)
                    continue;
                out << QStringLiteral("  %1 (%2 rules):\n").arg(activity).arg(m ? m->ruleCount() : 0);
                for (const QString& line : rules)
                    out << QStringLiteral("    %1\n").arg(line);
            }
            result.insert(QStringLiteral("rules"), rulesJson);
        }
        results.append(result);
        if (!outDir.isEmpty()) {
            const QDir dir(outDir);
            Status s = evalreport::writeText(dir.filePath(QStringLiteral("roc-%1.csv").arg(name)),
                                             evalreport::rocCsv(*r));
            if (s)
                s = evalreport::writeText(
                    dir.filePath(QStringLiteral("roc-%1.svg").arg(name)),
                    evalreport::rocSvg(*r,
                                       QStringLiteral("%1, %2: ROC per activity").arg(log->source, name)));
            if (s)
                s = evalreport::exportFolds(slices, dir.filePath(QStringLiteral("arff/%1").arg(name)),
                                            QStringLiteral("%1-%2").arg(log->source, name),
                                            setup.eval.maxFolds);
            if (!s) {
                err << s.error() << Qt::endl;
                return 1;
            }
            if (!json)
                out << QStringLiteral("  wrote %1/roc-%2.csv, roc-%2.svg and arff/%2/fold-*.arff\n")
                           .arg(outDir, name);
        }
        if (!json)
            out << '\n';
        out.flush();
    }
    if (json)
        out << QJsonDocument(QJsonObject{{QStringLiteral("data"), evalreport::logJson(*log)},
                                         {QStringLiteral("configuration"), describeSetup(setup, *log)},
                                         {QStringLiteral("results"), results}})
                   .toJson(QJsonDocument::Indented);
    return 0;
}

} // namespace

Command evaluateCommand()
{
    Command c;
    c.name = QStringLiteral("evaluate");
    c.summary =
        QStringLiteral("Judge the Show Me learner on a public sensor/activity log (leave one day out).");
    c.needs = Command::Needs::Core;
    c.addOptions = [](QCommandLineParser& p) {
        p.addOption({QStringLiteral("data"),
                     QStringLiteral("The data set: a Kasteren or UCI ADL folder, or a CASAS event file."),
                     QStringLiteral("DIR"), QStringLiteral("../shared/data/kasteren-2008")});
        p.addOption({QStringLiteral("representation"), QStringLiteral("raw, change, last, or all (default)."),
                     QStringLiteral("LIST"), QStringLiteral("all")});
        p.addOption(
            {QStringLiteral("features"),
             QStringLiteral("showme (default: what Show Me uses for data of this length), or time, since, "
                            "previous (comma-separated), all or none."),
             QStringLiteral("LIST"), QStringLiteral("showme")});
        p.addOption(
            {QStringLiteral("learner"),
             QStringLiteral("showme (default: one model per activity, as in the window) or multiclass."),
             QStringLiteral("NAME"), QStringLiteral("showme")});
        p.addOption({QStringLiteral("trials"), QStringLiteral("Boosting trials (default 10)."),
                     QStringLiteral("N"), QStringLiteral("10")});
        p.addOption(
            {QStringLiteral("form"),
             QStringLiteral("Boost rules (Show Me's default) or trees (the multi-class default, as J48)."),
             QStringLiteral("FORM")});
        p.addOption({QStringLiteral("folds"), QStringLiteral("Test only the first N days (default 0: all)."),
                     QStringLiteral("N"), QStringLiteral("0")});
        p.addOption({QStringLiteral("threads"),
                     QStringLiteral("Folds trained at once (default 0: one per core; the figures are the "
                                    "same for any number)."),
                     QStringLiteral("N"), QStringLiteral("0")});
        p.addOption(
            {QStringLiteral("strict"),
             QStringLiteral("Refuse the data set at its first bad line (default: skip and list each one).")});
        p.addOption({QStringLiteral("json"), QStringLiteral("Print the results as one JSON document.")});
        p.addOption({QStringLiteral("out"),
                     QStringLiteral("Write ROC points (CSV), ROC pictures (SVG) and the ARFF folds here."),
                     QStringLiteral("DIR")});
    };
    c.run = run;
    return c;
}

} // namespace ts::app
