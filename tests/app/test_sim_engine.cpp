// The engine drives the Box2D simulation: every behaviour case of tests/data/behaviours (DESIGN.md
// section 7 1-10, Irene, the oven) run on the physical robot house, with the expectations the engine's
// own tests check on the scripted house. Physical travel takes real (simulated) time, so a spoken
// reminder may come later than on the scripted house, never earlier and never more often.
#include "core/runtime/houseruntime.h"
#include "core/scenario/script.h"
#include "sim/simworld.h"
#include "support/testdb.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

using namespace ts;

namespace {

const QString kCases = QStringLiteral(TEACHSHOW_TEST_DATA "/behaviours");

QByteArray readFile(const QString& path)
{
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
    return f.readAll();
}

Millis durationOf(const QString& text)
{
    const QChar unit = text.back();
    const qint64 n = text.chopped(1).toLongLong();
    switch (unit.toLatin1()) {
    case 's':
        return n * kSecond;
    case 'm':
        return n * kMinute;
    case 'h':
        return n * kHour;
    case 'd':
        return n * kDay;
    default:
        return 0;
    }
}

struct SimCaseTest : testing::TestWithParam<QString>
{
};

} // namespace

TEST_P(SimCaseTest, BehavesOnTheBox2DHouseAsOnTheScriptedOne)
{
    const QString dir = kCases + QLatin1Char('/') + GetParam();
    const QJsonObject expected =
        QJsonDocument::fromJson(readFile(dir + QStringLiteral("/expected.json"))).object();
    const Millis start = test::at(expected.value(QStringLiteral("start")).toString().toUtf8().constData());
    const Millis span = durationOf(expected.value(QStringLiteral("span")).toString());
    ASSERT_GT(span, 0);

    test::HouseFixture f(start);
    sim::SimWorld world(f.house, *f.store, f.clock);
    HouseRuntime runtime(*f.db, *f.store, f.clock, world);
    ASSERT_TRUE(runtime.open().ok());
    auto imported = runtime.behaviours().importJson(readFile(dir + QStringLiteral("/behaviours.json")),
                                                    QStringLiteral("behaviours.json"));
    ASSERT_TRUE(imported.ok()) << imported.error().toStdString();
    auto script =
        script::parse(readFile(dir + QStringLiteral("/script.json")), QStringLiteral("script.json"), f.house);
    ASSERT_TRUE(script.ok()) << script.error().toStdString();

    QList<HistoryEntry> entries;
    QObject::connect(&runtime.scheduler(), &Scheduler::recorded,
                     [&](const HistoryEntry& e) { entries.append(e); });
    runtime.setEvents(script->expand(start, start + span));
    runtime.runUntil(start + span);
    EXPECT_TRUE(runtime.problems().isEmpty()) << runtime.problems().join(QLatin1Char('\n')).toStdString();

    // No action failed: every place the behaviours use can be reached by the physical robot.
    for (const HistoryEntry& e : entries)
        EXPECT_NE(e.event, HistoryEntry::Event::Failed)
            << e.behaviourName.toStdString() << ": " << e.detail.toStdString() << " / "
            << e.reason.toStdString();

    const Millis late =
        std::max<Millis>(durationOf(expected.value(QStringLiteral("tolerance")).toString()), 0) +
        2 * kMinute; // driving across the house, turning, the tray
    for (const QJsonValue& say : expected.value(QStringLiteral("says")).toArray()) {
        const QString text = say.toObject().value(QStringLiteral("text")).toString();
        QList<Millis> said;
        for (const HistoryEntry& e : entries)
            if (e.event == HistoryEntry::Event::Action && e.detail.startsWith(QStringLiteral("say")) &&
                e.detail.contains(text))
                said.append(e.at);
        const QJsonArray times = say.toObject().value(QStringLiteral("at")).toArray();
        EXPECT_EQ(said.size(), times.size())
            << "\"" << text.toStdString() << "\" was said " << said.size() << " times";
        for (qsizetype i = 0; i < std::min(said.size(), times.size()); ++i) {
            const Millis want = test::at(times[i].toString().toUtf8().constData());
            EXPECT_GE(said[i], want - kMinute) << text.toStdString() << " #" << i;
            EXPECT_LE(said[i], want + late)
                << text.toStdString() << " #" << i << " at " << housetime::format(said[i]).toStdString();
        }
    }
    for (const QJsonValue& st : expected.value(QStringLiteral("starts")).toArray()) {
        const QString name = st.toObject().value(QStringLiteral("behaviour")).toString();
        int started = 0;
        for (const HistoryEntry& e : entries)
            if (e.event == HistoryEntry::Event::Started && e.behaviourName == name)
                ++started;
        EXPECT_EQ(started, st.toObject().value(QStringLiteral("at")).toArray().size()) << name.toStdString();
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, SimCaseTest,
                         testing::ValuesIn(QDir(kCases).entryList(QDir::Dirs | QDir::NoDotAndDotDot)),
                         [](const testing::TestParamInfo<QString>& info) {
                             QString n = info.param;
                             return n.replace(QLatin1Char('-'), QLatin1Char('_')).toStdString();
                         });
