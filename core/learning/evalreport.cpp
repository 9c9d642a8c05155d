#include "core/learning/evalreport.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QSaveFile>
#include <QTextStream>
#include <set>

namespace ts::learn::evalreport {

namespace {

QString quoted(QString s)
{
    s.replace(QLatin1Char('\\'), QStringLiteral("\\\\")).replace(QLatin1Char('\''), QStringLiteral("\\'"));
    return QStringLiteral("'%1'").arg(s);
}

QString xmlEscaped(QString s)
{
    return s.replace(QLatin1Char('&'), QStringLiteral("&amp;"))
        .replace(QLatin1Char('<'), QStringLiteral("&lt;"));
}

} // namespace

Status writeText(const QString& path, const QString& text)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Text))
        return fail(
            QStringLiteral("Cannot write %1: %2.").arg(QDir::toNativeSeparators(path), f.errorString()));
    f.write(text.toUtf8());
    if (!f.commit())
        return fail(
            QStringLiteral("Cannot write %1: %2.").arg(QDir::toNativeSeparators(path), f.errorString()));
    return {};
}

Status writeArff(const Dataset& data, const std::vector<int>& rows, const QString& path,
                 const QString& relation)
{
    QString text;
    QTextStream out(&text);
    out << "@relation " << quoted(relation) << "\n\n";
    for (const Attribute& a : data.attributes()) {
        out << "@attribute " << quoted(a.name) << ' ';
        if (a.isDiscrete()) {
            QStringList vals;
            for (const QString& v : a.values)
                vals << quoted(v);
            out << '{' << vals.join(',') << "}\n";
        } else {
            out << "numeric\n";
        }
    }
    QStringList classes;
    for (const QString& c : data.classes())
        classes << quoted(c);
    out << "@attribute class {" << classes.join(',') << "}\n\n@data\n";
    for (int i : rows) {
        for (int a = 0; a < data.attributeCount(); ++a) {
            const float v = data.value(i, a);
            const Attribute& attr = data.attributes()[static_cast<size_t>(a)];
            if (isMissing(v))
                out << '?';
            else if (attr.isDiscrete())
                out << quoted(attr.values.value(static_cast<int>(v)));
            else
                out << v;
            out << ',';
        }
        out << quoted(data.classes()[data.cls(i)]) << '\n';
    }
    out.flush();
    return writeText(path, text);
}

Status exportFolds(const SliceSet& slices, const QString& folder, const QString& relation, int maxFolds)
{
    if (!QDir().mkpath(folder))
        return fail(QStringLiteral("Cannot create the folder %1.").arg(QDir::toNativeSeparators(folder)));
    std::set<int> days(slices.day.begin(), slices.day.end());
    std::vector<int> train, test;
    int fold = 0;
    for (int day : days) {
        if (maxFolds > 0 && fold >= maxFolds)
            break;
        foldRows(slices, day, train, test);
        const QString stem =
            QDir(folder).filePath(QStringLiteral("fold-%1").arg(fold + 1, 2, 10, QLatin1Char('0')));
        if (Status s = writeArff(slices.data, train, stem + QStringLiteral("-train.arff"), relation); !s)
            return s;
        if (Status s = writeArff(slices.data, test, stem + QStringLiteral("-test.arff"), relation); !s)
            return s;
        ++fold;
    }
    return {};
}

QString rocCsv(const EvalResult& r)
{
    QString text = QStringLiteral("class,threshold,tpr,fpr\n");
    for (size_t c = 0; c < r.roc.size(); ++c)
        for (const RocPoint& p : r.roc[c])
            text += QStringLiteral("\"%1\",%2,%3,%4\n")
                        .arg(r.classes[static_cast<int>(c)])
                        .arg(p.threshold, 0, 'f', 2)
                        .arg(p.tpr, 0, 'f', 4)
                        .arg(p.fpr, 0, 'f', 4);
    return text;
}

QString rocSvg(const EvalResult& r, const QString& title)
{
    static const QStringList colours = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                        "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
    const int size = 400, left = 60, top = 40;
    QString svg;
    QTextStream out(&svg);
    out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << left + size + 220 << "' height='"
        << top + size + 60 << "' font-family='sans-serif' font-size='12'>\n";
    out << "<rect width='100%' height='100%' fill='white'/>\n";
    out << "<text x='" << left << "' y='24' font-size='15'>" << xmlEscaped(title) << "</text>\n";
    out << "<rect x='" << left << "' y='" << top << "' width='" << size << "' height='" << size
        << "' fill='none' stroke='black'/>\n";
    out << "<line x1='" << left << "' y1='" << top + size << "' x2='" << left + size << "' y2='" << top
        << "' stroke='#bbb' stroke-dasharray='4'/>\n";
    for (int g = 0; g <= 10; g += 2) {
        const double f = g / 10.0;
        out << "<text x='" << left + f * size - 8 << "' y='" << top + size + 16 << "'>" << f << "</text>\n";
        out << "<text x='" << left - 28 << "' y='" << top + size - f * size + 4 << "'>" << f << "</text>\n";
    }
    out << "<text x='" << left + size / 2 - 60 << "' y='" << top + size + 36
        << "'>false positive rate</text>\n";
    out << "<text x='14' y='" << top + size / 2 + 40 << "' transform='rotate(-90 14 " << top + size / 2 + 40
        << ")'>true positive rate</text>\n";
    for (size_t c = 0; c < r.roc.size(); ++c) {
        const QString colour = colours[static_cast<int>(c) % colours.size()];
        QStringList pts;
        pts << QStringLiteral("%1,%2").arg(left).arg(top + size);
        for (const RocPoint& p : r.roc[c])
            pts << QStringLiteral("%1,%2")
                       .arg(left + p.fpr * size, 0, 'f', 1)
                       .arg(top + size - p.tpr * size, 0, 'f', 1);
        pts << QStringLiteral("%1,%2").arg(left + size).arg(top);
        out << "<polyline fill='none' stroke='" << colour << "' stroke-width='1.5' points='" << pts.join(' ')
            << "'/>\n";
        const int y = top + 14 + static_cast<int>(c) * 18;
        out << "<rect x='" << left + size + 16 << "' y='" << y - 9 << "' width='12' height='12' fill='"
            << colour << "'/>\n";
        out << "<text x='" << left + size + 34 << "' y='" << y + 1 << "'>"
            << xmlEscaped(r.classes[static_cast<int>(c)]) << "</text>\n";
    }
    out << "</svg>\n";
    out.flush();
    return svg;
}

QJsonObject logJson(const EventLog& log)
{
    QJsonArray skipped;
    for (const SkippedLine& l : log.skipped)
        skipped.append(QJsonObject{{QStringLiteral("file"), l.file},
                                   {QStringLiteral("line"), l.line},
                                   {QStringLiteral("what"), l.what}});
    return QJsonObject{{QStringLiteral("name"), log.source},
                       {QStringLiteral("house"), log.house},
                       {QStringLiteral("format"), log.format},
                       {QStringLiteral("sensors"), QJsonArray::fromStringList(log.sensors)},
                       {QStringLiteral("activities"), QJsonArray::fromStringList(log.activities)},
                       {QStringLiteral("readings"), static_cast<qint64>(log.readings.size())},
                       {QStringLiteral("labels"), static_cast<qint64>(log.labels.size())},
                       {QStringLiteral("skipped"), skipped},
                       {QStringLiteral("warnings"), QJsonArray::fromStringList(log.warnings)}};
}

QJsonObject resultJson(const EvalResult& r, const QString& representation)
{
    QJsonArray classes;
    for (size_t c = 0; c < r.perClass.size(); ++c) {
        const ClassFigures& f = r.perClass[c];
        QJsonObject o{{QStringLiteral("name"), f.name},
                      {QStringLiteral("slices"), f.support},
                      {QStringLiteral("precision"), f.precision},
                      {QStringLiteral("recall"), f.recall},
                      {QStringLiteral("f1"), f.f1}};
        if (c > 0 && c < r.maxRules.size() && r.maxRules[c] > 0) {
            o.insert(QStringLiteral("meanRules"), r.meanRules[c]);
            o.insert(QStringLiteral("maxRules"), r.maxRules[c]);
        }
        classes.append(o);
    }
    return QJsonObject{{QStringLiteral("representation"), representation},
                       {QStringLiteral("sliceAccuracy"), r.sliceAccuracy},
                       {QStringLiteral("classAccuracy"), r.classAccuracy},
                       {QStringLiteral("majority"), r.majority},
                       {QStringLiteral("folds"), r.folds},
                       {QStringLiteral("trainSeconds"), r.trainSeconds},
                       {QStringLiteral("wallSeconds"), r.wallSeconds},
                       {QStringLiteral("threads"), r.threads},
                       {QStringLiteral("meanTrials"), r.meanTrials},
                       {QStringLiteral("classes"), classes}};
}

} // namespace ts::learn::evalreport
