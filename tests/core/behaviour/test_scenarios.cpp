// The behaviours of DESIGN.md section 7 (all but the three needing learnt activities), each built
// through a template and run through simulated days: tests/data/behaviours/<case>/ holds
// behaviours.json, script.json and expected.json (when the robot must say or do what, and by
// implication never otherwise: the number of occurrences must match exactly).
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/condition.h"
#include "scenariohelper.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

namespace ts {
namespace {

QString dataDir()
{
    return QStringLiteral(TEACHSHOW_TEST_DATA "/behaviours");
}

QStringList caseNames()
{
    return QDir(dataDir()).entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name);
}

QByteArray readFile(const QString& path)
{
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
    return f.readAll();
}

// Occurrences must match the expected times one by one: each at or after its time, within the tolerance.
void expectTimes(const QList<HistoryEntry>& got, const QJsonArray& want, Millis tolerance,
                 const QString& what)
{
    QStringList gotText;
    for (const HistoryEntry& e : got)
        gotText << housetime::format(e.at);
    ASSERT_EQ(got.size(), want.size())
        << what.toStdString() << " happened at: " << gotText.join(", ").toStdString();
    for (int i = 0; i < want.size(); ++i) {
        const Millis t = test::at(want.at(i).toString().toUtf8().constData());
        EXPECT_GE(got.at(i).at, t) << what.toStdString() << " #" << i << " at "
                                   << gotText.at(i).toStdString();
        EXPECT_LE(got.at(i).at, t + tolerance)
            << what.toStdString() << " #" << i << " at " << gotText.at(i).toStdString();
    }
}

struct ScenarioTest : testing::TestWithParam<QString>
{
};

TEST_P(ScenarioTest, RobotActsExactlyWhenExpected)
{
    const QString dir = dataDir() + QLatin1Char('/') + GetParam();
    const QJsonObject expected =
        QJsonDocument::fromJson(readFile(dir + QStringLiteral("/expected.json"))).object();
    const Millis start = test::at(expected.value(QStringLiteral("start")).toString().toUtf8().constData());
    auto span = parseDuration(expected.value(QStringLiteral("span")), QStringLiteral("span"));
    ASSERT_TRUE(span.ok()) << span.error().toStdString();
    auto tolerance = parseDuration(expected.value(QStringLiteral("tolerance")), QStringLiteral("tolerance"));
    ASSERT_TRUE(tolerance.ok());

    test::ScenarioRun run(start);
    run.importBehaviours(readFile(dir + QStringLiteral("/behaviours.json")),
                         dir + QStringLiteral("/behaviours.json"));
    run.run(dir + QStringLiteral("/script.json"), *span);
    EXPECT_TRUE(run.problems.isEmpty()) << run.problems.join("; ").toStdString();
    EXPECT_TRUE(run.entries(HistoryEntry::Event::Failed).isEmpty())
        << run.entries(HistoryEntry::Event::Failed).value(0).reason.toStdString();

    for (const QJsonValue& v : expected.value(QStringLiteral("says")).toArray()) {
        const QString text = v.toObject().value(QStringLiteral("text")).toString();
        expectTimes(run.entries(HistoryEntry::Event::Action, QStringLiteral("say “")).size() ? [&] {
            QList<HistoryEntry> says;
            for (const HistoryEntry& e : run.entries(HistoryEntry::Event::Action, QStringLiteral("say “")))
                if (e.detail.contains(text, Qt::CaseInsensitive))
                    says << e;
            return says;
        }() : QList<HistoryEntry>(),
                    v.toObject().value(QStringLiteral("at")).toArray(), *tolerance, QStringLiteral("saying ") + text);
    }
    for (const QJsonValue& v : expected.value(QStringLiteral("moves")).toArray()) {
        const QString place = v.toObject().value(QStringLiteral("place")).toString();
        QString detail = QStringLiteral("go to where I am");
        if (place != QLatin1String("person")) {
            auto id = run.index->locationRef(place, QStringLiteral("place"), {});
            ASSERT_TRUE(id.ok()) << id.error().toStdString();
            detail = makeMoveTo(*id)->text(*run.index);
        }
        QList<HistoryEntry> moves;
        for (const HistoryEntry& e : run.entries(HistoryEntry::Event::Action))
            if (e.detail == detail)
                moves << e;
        expectTimes(moves, v.toObject().value(QStringLiteral("at")).toArray(), *tolerance, detail);
    }
    for (const QJsonValue& v : expected.value(QStringLiteral("starts")).toArray()) {
        const QString name = v.toObject().value(QStringLiteral("behaviour")).toString();
        expectTimes(run.entries(HistoryEntry::Event::Started, {}, name),
                    v.toObject().value(QStringLiteral("at")).toArray(), *tolerance,
                    QStringLiteral("start of ") + name);
    }
}

INSTANTIATE_TEST_SUITE_P(
    DesignBehaviours, ScenarioTest, testing::ValuesIn(caseNames()),
    [](const testing::TestParamInfo<QString>& info) {
        return QString(info.param).replace(QLatin1Char('-'), QLatin1Char('_')).toStdString();
    });

} // namespace
} // namespace ts
