#include "core/house/houseinstaller.h"
#include "core/learning/activitymodel.h"
#include "core/learning/recogniser.h"
#include "core/learning/recorder.h"
#include "support/testdb.h"

#include <gtest/gtest.h>
#include <thread>

using namespace ts;
using namespace ts::learn;

namespace {

constexpr int kCooker = 44;
constexpr int kTv = 49;
constexpr int kKettle = 51;
constexpr int kMicrowave = 54;

int count(Database& db, const char* table)
{
    auto q = db.run(QStringLiteral("SELECT COUNT(*) FROM %1").arg(QLatin1String(table)));
    return q && q->next() ? q->value(0).toInt() : -1;
}

struct ShowMeTest : testing::Test
{
    test::HouseFixture h;
    ActivityStore activities{*h.db, *h.store};
    Recorder recorder{activities};

    void set(int id, double v) { ASSERT_TRUE(h.store->set(id, v).ok()); }
    /// Ticks once a second for `seconds`, as the app does.
    void run(int seconds)
    {
        for (int s = 0; s < seconds; ++s) {
            recorder.onTick(h.clock.now());
            h.clock.advance(kSecond);
        }
    }
    /// Shows an activity: the appliances as given, for a while.
    void show(const QString& label, const QList<std::pair<int, double>>& state, int seconds = 20)
    {
        for (auto [id, v] : state)
            set(id, v);
        ASSERT_TRUE(recorder.start(label).ok());
        run(seconds);
        ASSERT_TRUE(recorder.finishLevel().ok());
    }
    void showNothing(const QList<std::pair<int, double>>& state, int seconds = 20)
    {
        for (auto [id, v] : state)
            set(id, v);
        ASSERT_TRUE(recorder.startNegative().ok());
        run(seconds);
        ASSERT_TRUE(recorder.finishLevel().ok());
    }
};

} // namespace

TEST_F(ShowMeTest, AnActivityGetsItsSensorAtOnce)
{
    auto a = activities.create(QStringLiteral("Preparing food"));
    ASSERT_TRUE(a.ok()) << a.error().toStdString();
    const SensorState* s = h.store->find(a->sensorId);
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->kind, SensorKind::Activity);
    EXPECT_GE(s->id, sensorid::kFirstActivity);
    EXPECT_LE(s->id, sensorid::kLastActivity);
    EXPECT_EQ(s->name, QStringLiteral("Preparing food"));
}

TEST_F(ShowMeTest, ANameInUseIsRefusedAndChangesNothing)
{
    ASSERT_TRUE(activities.create(QStringLiteral("Preparing food")).ok());
    const int sensors = static_cast<int>(h.store->all().size());
    auto again = activities.create(QStringLiteral("preparing FOOD"));
    EXPECT_FALSE(again.ok());
    EXPECT_TRUE(again.error().contains(QStringLiteral("already an activity"))) << again.error().toStdString();
    EXPECT_EQ(activities.all().size(), 1);
    EXPECT_EQ(static_cast<int>(h.store->all().size()), sensors);
}

TEST_F(ShowMeTest, AFourthLevelIsRefusedAndChangesNothing)
{
    ASSERT_TRUE(recorder.start(QStringLiteral("Housework")).ok());
    ASSERT_TRUE(recorder.nest(QStringLiteral("Cooking")).ok());
    ASSERT_TRUE(recorder.nest(QStringLiteral("Making a hot drink")).ok());
    const int before = static_cast<int>(activities.all().size());
    Status s = recorder.nest(QStringLiteral("Boiling water"));
    EXPECT_FALSE(s.ok());
    EXPECT_TRUE(s.error().contains(QStringLiteral("three levels"))) << s.error().toStdString();
    EXPECT_EQ(activities.all().size(), before);
    EXPECT_EQ(recorder.labels().size(), 3);
}

TEST_F(ShowMeTest, SamplesEverySecondAndAtEachChangeWithEveryLabel)
{
    ASSERT_TRUE(recorder.start(QStringLiteral("Preparing food")).ok());
    recorder.onTick(h.clock.now()); // first sample
    h.clock.advance(400);
    recorder.onTick(h.clock.now()); // too soon: nothing
    set(kMicrowave, 1);
    recorder.onSensorChanged(kMicrowave); // a change: sampled at once
    ASSERT_TRUE(recorder.nest(QStringLiteral("Making a hot drink")).ok());
    h.clock.advance(kSecond);
    recorder.onTick(h.clock.now()); // a second later
    ASSERT_TRUE(recorder.finishLevel().ok());
    ASSERT_TRUE(recorder.finishLevel().ok());
    EXPECT_EQ(count(*h.db, "samples"), 3);
    // Two samples with the parent only, one with parent and child.
    EXPECT_EQ(count(*h.db, "sample_labels"), 4);
    const auto list = recorder.recordings();
    ASSERT_EQ(list.size(), 1);
    EXPECT_EQ(list.front().samples, 3);
    EXPECT_GT(list.front().endedAt, 0);
    auto v = h.db->run(QStringLiteral("SELECT vector FROM samples ORDER BY id DESC LIMIT 1"));
    ASSERT_TRUE(v && v->next());
    const auto vec = Recorder::decodeVector(v->value(0).toByteArray());
    EXPECT_EQ(vec.value(kMicrowave), 1.0);
    EXPECT_FALSE(vec.contains(sensorid::kRobotPlace)); // the robot's own sensors are not inputs
}

TEST_F(ShowMeTest, AnEmptyRecordingIsRefusedAndUndone)
{
    const int sensors = static_cast<int>(h.store->all().size());
    ASSERT_TRUE(recorder.start(QStringLiteral("Preparing food")).ok());
    Status s = recorder.finishLevel();
    EXPECT_FALSE(s.ok());
    EXPECT_TRUE(s.error().contains(QStringLiteral("Nothing was recorded"))) << s.error().toStdString();
    EXPECT_FALSE(recorder.isRecording());
    EXPECT_TRUE(recorder.recordings().isEmpty());
    EXPECT_TRUE(activities.all().isEmpty());
    EXPECT_EQ(static_cast<int>(h.store->all().size()), sensors);
}

TEST_F(ShowMeTest, ARecordingOfOneClassOnlyIsRefused)
{
    show(QStringLiteral("Preparing food"), {{kMicrowave, 1}});
    ActivityTrainer trainer(activities);
    auto m = trainer.train(activities.findByName(QStringLiteral("Preparing food"))->id);
    EXPECT_FALSE(m.ok());
    EXPECT_TRUE(m.error().contains(QStringLiteral("NOT doing"))) << m.error().toStdString();
    EXPECT_EQ(count(*h.db, "models"), 0);
}

TEST_F(ShowMeTest, RecordingsCanBeRenamedAndDeleted)
{
    show(QStringLiteral("Preparing food"), {{kMicrowave, 1}});
    showNothing({{kMicrowave, 0}, {kTv, 1}});
    auto list = recorder.recordings();
    ASSERT_EQ(list.size(), 2);
    EXPECT_TRUE(list[1].negative);
    ASSERT_TRUE(recorder.rename(list[0].id, QStringLiteral("Lunch")).ok());
    EXPECT_EQ(recorder.recordings()[0].name, QStringLiteral("Lunch"));
    EXPECT_FALSE(recorder.rename(list[0].id, QStringLiteral("  ")).ok());
    ASSERT_TRUE(recorder.remove(list[1].id).ok());
    EXPECT_EQ(recorder.recordings().size(), 1);
    EXPECT_EQ(count(*h.db, "samples"), list[0].samples);
}

TEST_F(ShowMeTest, LearntRulesReadInPlainWords)
{
    show(QStringLiteral("Preparing food"), {{kMicrowave, 1}, {kTv, 0}}, 30);
    showNothing({{kMicrowave, 0}, {kTv, 1}}, 30);
    showNothing({{kMicrowave, 0}, {kTv, 0}}, 30);
    ActivityTrainer trainer(activities);
    auto m = trainer.train(activities.findByName(QStringLiteral("Preparing food"))->id);
    ASSERT_TRUE(m.ok()) << m.error().toStdString();
    const QString rules = m->model.rulesText().join('\n');
    EXPECT_TRUE(rules.contains(QStringLiteral("IF Microwave = On THEN Preparing food [")))
        << rules.toStdString();
    EXPECT_LE(m->model.ruleCount(), 6); // a demonstration gives a handful of rules, not thousands
    EXPECT_EQ(m->positives, 30);
    EXPECT_EQ(m->negatives, 60);
}

TEST_F(ShowMeTest, NestedLabelsGiveParentAndChild)
{
    // Cooking: the cooker on; inside it, making a hot drink: the kettle on as well.
    set(kCooker, 1);
    ASSERT_TRUE(recorder.start(QStringLiteral("Preparing food")).ok());
    run(30);
    set(kKettle, 1);
    recorder.onSensorChanged(kKettle);
    ASSERT_TRUE(recorder.nest(QStringLiteral("Making a hot drink")).ok());
    run(30);
    ASSERT_TRUE(recorder.finishLevel().ok());
    set(kKettle, 0);
    run(30);
    ASSERT_TRUE(recorder.finishLevel().ok());
    showNothing({{kCooker, 0}, {kKettle, 0}, {kTv, 1}}, 40);
    showNothing({{kTv, 0}}, 40);

    const auto food = activities.findByName(QStringLiteral("Preparing food"));
    const auto drink = activities.findByName(QStringLiteral("Making a hot drink"));
    ASSERT_TRUE(food && drink);
    EXPECT_EQ(drink->parentId, food->id);
    ActivityTrainer trainer(activities);
    Recogniser recogniser(activities);
    for (int id : {food->id, drink->id}) {
        auto m = trainer.train(id);
        ASSERT_TRUE(m.ok()) << m.error().toStdString();
        recogniser.setModel(std::move(m).value());
    }

    set(kCooker, 1);
    set(kKettle, 1);
    ASSERT_TRUE(recogniser.onTick(h.clock.now()).ok());
    EXPECT_GT(recogniser.confidence(drink->id), 0.5);
    EXPECT_EQ(h.store->value(drink->sensorId), 1.0);
    EXPECT_EQ(h.store->value(food->sensorId), 1.0);
    EXPECT_FALSE(recogniser.why(drink->id).isEmpty());

    set(kKettle, 0);
    ASSERT_TRUE(recogniser.onTick(h.clock.now()).ok());
    EXPECT_EQ(h.store->value(drink->sensorId), 0.0);
    EXPECT_EQ(h.store->value(food->sensorId), 1.0);

    set(kCooker, 0);
    set(kTv, 1);
    h.clock.advance(kSecond);
    ASSERT_TRUE(recogniser.onTick(h.clock.now()).ok());
    EXPECT_LT(recogniser.confidence(food->id), 0.5);
    EXPECT_EQ(h.store->value(food->sensorId), 0.0);
    EXPECT_EQ(recogniser.history(food->id, kMinute).size(), 3u);
}

TEST(ShowMeRestartTest, AModelSurvivesARestart)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("house.db"));
    const HouseModel house = test::robotHouse();
    int activityId = 0;
    QStringList rules;
    {
        auto db = Database::open(path);
        ASSERT_TRUE(db.ok()) << db.error().toStdString();
        Clock clock = Clock::stepped(test::at("2026-12-14 08:00"));
        auto storeOpened = ts::test::openStore(**db, clock);
        SensorStore& store = *storeOpened;
        ASSERT_TRUE(houseinstaller::install(**db, store, house).ok());
        ActivityStore activities(**db, store);
        Recorder recorder(activities);
        auto tick = [&](int seconds) {
            for (int s = 0; s < seconds; ++s) {
                recorder.onTick(clock.now());
                clock.advance(kSecond);
            }
        };
        ASSERT_TRUE(store.set(kMicrowave, 1).ok());
        ASSERT_TRUE(recorder.start(QStringLiteral("Preparing food")).ok());
        tick(30);
        ASSERT_TRUE(recorder.finishLevel().ok());
        ASSERT_TRUE(store.set(kMicrowave, 0).ok());
        ASSERT_TRUE(recorder.startNegative().ok());
        tick(30);
        ASSERT_TRUE(recorder.finishLevel().ok());
        activityId = activities.findByName(QStringLiteral("Preparing food"))->id;
        auto m = ActivityTrainer(activities).train(activityId);
        ASSERT_TRUE(m.ok()) << m.error().toStdString();
        rules = m->model.rulesText();
    }
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok());
    Clock clock = Clock::stepped(test::at("2026-12-15 08:00"));
    auto storeOpened = ts::test::openStore(**db, clock);
    SensorStore& store = *storeOpened;
    ASSERT_TRUE(store.reload().ok());
    ActivityStore activities(**db, store);
    Recogniser recogniser(activities);
    ASSERT_TRUE(recogniser.reload().ok());
    ASSERT_EQ(recogniser.modelCount(), 1);
    auto loaded = ActivityTrainer(activities).load(activityId);
    ASSERT_TRUE(loaded.ok());
    EXPECT_EQ(loaded->model.rulesText(), rules);
    ASSERT_TRUE(store.set(kMicrowave, 1).ok());
    ASSERT_TRUE(recogniser.onTick(clock.now()).ok());
    EXPECT_EQ(store.value(activities.find(activityId)->sensorId), 1.0);
}

TEST_F(ShowMeTest, RenamingOrDeletingAnActivityKeepsItsSensorInStep)
{
    auto a = activities.create(QStringLiteral("Cooking"));
    ASSERT_TRUE(a.ok());
    auto child = activities.create(QStringLiteral("Boiling eggs"), a->id);
    ASSERT_TRUE(child.ok());
    EXPECT_EQ(child->depth, 2);
    ASSERT_TRUE(activities.rename(a->id, QStringLiteral("Preparing food")).ok());
    EXPECT_EQ(h.store->find(a->sensorId)->name, QStringLiteral("Preparing food"));
    EXPECT_FALSE(activities.rename(a->id, QStringLiteral("Boiling eggs")).ok());
    EXPECT_FALSE(activities.rename(a->id, QStringLiteral("Kettle")).ok()); // a sensor's name
    ASSERT_TRUE(activities.remove(a->id).ok());
    EXPECT_TRUE(activities.all().isEmpty());
    EXPECT_EQ(h.store->find(a->sensorId), nullptr);
    EXPECT_EQ(h.store->find(child->sensorId), nullptr);
}

TEST_F(ShowMeTest, TrainingRunsOnAWorkerThreadAndCanBeCancelled)
{
    show(QStringLiteral("Preparing food"), {{kMicrowave, 1}}, 30);
    showNothing({{kMicrowave, 0}}, 30);
    ActivityTrainer trainer(activities);
    const int id = activities.findByName(QStringLiteral("Preparing food"))->id;
    auto job = trainer.prepare(id);
    ASSERT_TRUE(job.ok()) << job.error().toStdString();

    std::atomic<bool> cancel{true};
    TrainControl control;
    control.cancel = &cancel;
    auto cancelled = job->run({}, &control);
    EXPECT_FALSE(cancelled.ok());
    EXPECT_EQ(count(*h.db, "models"), 0);

    std::optional<Result<ActivityModel>> result;
    std::thread worker([&] { result = job->run(); });
    worker.join();
    ASSERT_TRUE(result && result->ok());
    ASSERT_TRUE(trainer.save(result->value()).ok());
    EXPECT_TRUE(trainer.load(id).ok());
}
