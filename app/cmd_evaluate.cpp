// `teachshow evaluate`: the Show Me learner on a public sensor/activity log, by the field's standard
// protocol (60 s slices, leave one day out, raw / change point / last fired), with the files a person
// needs to compare it with Weka's J48 (scripts/j48.sh) on exactly the same folds.
#include "commands.h"

#include "learning/evalreport.h"
#include "learning/evaluator.h"
#include "learning/eventlog.h"

#include <QDir>
#include <QTextStream>

namespace ts::app {

namespace {

using namespace ts::learn;

QString pct(double v) { return QString::number(100 * v, 'f', 1); }

int run(QCommandLineParser& parser)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    const QString dataPath = parser.value(QStringLiteral("data"));
    auto log = logimport::load(dataPath);
    if (!log) {
        err << log.error() << Qt::endl;
        return 1;
    }
    QList<Representation> reps;
    const QString repText = parser.value(QStringLiteral("representation"));
    if (repText == QStringLiteral("all")) {
        reps = {Representation::Raw, Representation::ChangePoint, Representation::LastFired};
    } else {
        for (const QString& r : repText.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            const auto rep = representationFromName(r.trimmed());
            if (!rep) {
                err << QStringLiteral("\"%1\" is not a representation; use raw, change, last or all.").arg(r) << Qt::endl;
                return 1;
            }
            reps << *rep;
        }
    }
    SliceOptions so;
    for (const QString& f : parser.value(QStringLiteral("features")).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const QString n = f.trimmed().toLower();
        if (n == QStringLiteral("time") || n == QStringLiteral("all"))
            so.timeOfDay = true;
        if (n == QStringLiteral("since") || n == QStringLiteral("all"))
            so.sinceFired = true;
        if (n == QStringLiteral("previous") || n == QStringLiteral("all"))
            so.previousActivity = true;
        if (!QStringList{"time", "since", "previous", "all", "none"}.contains(n)) {
            err << QStringLiteral("\"%1\" is not a feature; use time, since, previous, all or none.").arg(f) << Qt::endl;
            return 1;
        }
    }
    bool okNumber = false;
    EvalOptions eo;
    eo.boost.trials = parser.value(QStringLiteral("trials")).toInt(&okNumber);
    if (!okNumber || eo.boost.trials < 1 || eo.boost.trials > 100) {
        err << QStringLiteral("--trials takes a number from 1 to 100.") << Qt::endl;
        return 1;
    }
    eo.maxFolds = parser.value(QStringLiteral("folds")).toInt(&okNumber);
    if (!okNumber || eo.maxFolds < 0) {
        err << QStringLiteral("--folds takes a number (0: every day).") << Qt::endl;
        return 1;
    }
    const QString form = parser.value(QStringLiteral("form"));
    if (form != QStringLiteral("trees") && form != QStringLiteral("rules")) {
        err << QStringLiteral("--form is trees or rules.") << Qt::endl;
        return 1;
    }
    eo.boost.trees = form == QStringLiteral("trees");
    const QString outDir = parser.value(QStringLiteral("out"));
    if (!outDir.isEmpty() && !QDir().mkpath(outDir)) {
        err << QStringLiteral("Cannot create the folder %1.").arg(outDir) << Qt::endl;
        return 1;
    }

    QStringList extras;
    if (so.timeOfDay)
        extras << QStringLiteral("time of day");
    if (so.sinceFired)
        extras << QStringLiteral("minutes since each sensor");
    if (so.previousActivity)
        extras << QStringLiteral("previous activity");
    for (Representation rep : reps) {
        so.representation = rep;
        const SliceSet slices = makeSlices(*log, so);
        out << QStringLiteral("%1: %2 sensors, %3 activities, %4 slices of %5 s, %6 days\n")
                   .arg(log->source, QString::number(log->sensors.size()), QString::number(log->activities.size()),
                        QString::number(slices.data.size()), QString::number(so.width / kSecond),
                        QString::number(slices.dayName.size()));
        out << QStringLiteral("Representation %1%2, boosted %3 (up to %4 trials), leave one day out\n")
                   .arg(representationName(rep),
                        extras.isEmpty() ? QString() : QStringLiteral(" + ") + extras.join(QStringLiteral(", ")), form)
                   .arg(eo.boost.trials);
        out.flush();
        auto r = leaveOneDayOut(slices, eo);
        if (!r) {
            err << r.error() << Qt::endl;
            return 1;
        }
        out << QStringLiteral("  time-slice accuracy %1 %   class accuracy %2 %   majority class %3 %\n")
                   .arg(pct(r->sliceAccuracy), pct(r->classAccuracy), pct(r->majority));
        out << QStringLiteral("  %1 folds, training %2 s in all (%3 trials per model on average)\n")
                   .arg(r->folds)
                   .arg(r->trainSeconds, 0, 'f', 2)
                   .arg(r->meanTrials, 0, 'f', 1);
        out << QStringLiteral("  %1 %2 %3 %4 %5\n")
                   .arg(QStringLiteral("activity"), -22)
                   .arg(QStringLiteral("slices"), 7)
                   .arg(QStringLiteral("precision"), 10)
                   .arg(QStringLiteral("recall"), 7)
                   .arg(QStringLiteral("F1"), 6);
        for (const ClassFigures& f : r->perClass)
            out << QStringLiteral("  %1 %2 %3 %4 %5\n")
                       .arg(f.name.left(22), -22)
                       .arg(f.support, 7)
                       .arg(pct(f.precision), 10)
                       .arg(pct(f.recall), 7)
                       .arg(pct(f.f1), 6);
        if (!outDir.isEmpty()) {
            const QString name = representationName(rep);
            const QDir dir(outDir);
            Status s = evalreport::writeText(dir.filePath(QStringLiteral("roc-%1.csv").arg(name)), evalreport::rocCsv(*r));
            if (s)
                s = evalreport::writeText(dir.filePath(QStringLiteral("roc-%1.svg").arg(name)),
                                          evalreport::rocSvg(*r, QStringLiteral("%1, %2: ROC per activity").arg(log->source, name)));
            if (s)
                s = evalreport::exportFolds(slices, dir.filePath(QStringLiteral("arff/%1").arg(name)),
                                            QStringLiteral("%1-%2").arg(log->source, name), eo.maxFolds);
            if (!s) {
                err << s.error() << Qt::endl;
                return 1;
            }
            out << QStringLiteral("  wrote %1/roc-%2.csv, roc-%2.svg and arff/%2/fold-*.arff\n").arg(outDir, name);
        }
        out << '\n';
        out.flush();
    }
    return 0;
}

} // namespace

Command evaluateCommand()
{
    Command c;
    c.name = QStringLiteral("evaluate");
    c.summary = QStringLiteral("Judge the Show Me learner on a public sensor/activity log (leave one day out).");
    c.needs = Command::Needs::Core;
    c.addOptions = [](QCommandLineParser& p) {
        p.addOption({QStringLiteral("data"),
                     QStringLiteral("The data set: a Kasteren or UCI ADL folder, or a CASAS event file."),
                     QStringLiteral("DIR"), QStringLiteral("../shared/data/kasteren-2008")});
        p.addOption({QStringLiteral("representation"), QStringLiteral("raw, change, last, or all (default)."),
                     QStringLiteral("LIST"), QStringLiteral("all")});
        p.addOption({QStringLiteral("features"),
                     QStringLiteral("Extra attributes: time, since, previous (comma-separated), all or none."),
                     QStringLiteral("LIST"), QStringLiteral("none")});
        p.addOption({QStringLiteral("trials"), QStringLiteral("Boosting trials (default 10)."), QStringLiteral("N"),
                     QStringLiteral("10")});
        p.addOption({QStringLiteral("form"),
                     QStringLiteral("Boost trees (default, C5.0's usual form) or rules (what Show Me keeps)."),
                     QStringLiteral("FORM"), QStringLiteral("trees")});
        p.addOption({QStringLiteral("folds"), QStringLiteral("Test only the first N days (default 0: all)."),
                     QStringLiteral("N"), QStringLiteral("0")});
        p.addOption({QStringLiteral("out"),
                     QStringLiteral("Write ROC points (CSV), ROC pictures (SVG) and the ARFF folds here."),
                     QStringLiteral("DIR")});
    };
    c.run = run;
    return c;
}

} // namespace ts::app
