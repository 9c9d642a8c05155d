// The self-check after learning (selfcheck.h): leave one recording out on constructed recordings, its
// counts and its plain words; and the places of one piece of furniture (placegroups.h).
#include "core/learning/placegroups.h"
#include "core/learning/recorder.h"
#include "core/learning/selfcheck.h"
#include "support/testdb.h"

#include <gtest/gtest.h>

using namespace ts;
using namespace ts::learn;

namespace {

constexpr int kTv = 49;
constexpr int kKettle = 51;
constexpr int kMicrowave = 54;

struct SelfCheckTest : testing::Test
{
    test::HouseFixture h;
    ActivityStore activities{*h.db, *h.store};
    Recorder recorder{activities};

    void run(int seconds)
    {
        for (int s = 0; s < seconds; ++s) {
            recorder.onTick(h.clock.now());
            h.clock.advance(kSecond);
        }
    }
    /// One recording (of `label`, or what the person is NOT doing when empty) with only these on.
    void record(const QString& label, QList<int> on, int seconds = 20)
    {
        for (int id : {kTv, kKettle, kMicrowave})
            ASSERT_TRUE(h.store->set(id, on.contains(id) ? 1 : 0).ok());
        ASSERT_TRUE((label.isEmpty() ? recorder.startNegative() : recorder.start(label)).ok());
        run(seconds);
        ASSERT_TRUE(recorder.finishLevel().ok());
    }
    int id(const char* name) { return activities.findByName(QString::fromUtf8(name))->id; }
    int stored(const char* name)
    {
        auto q =
            h.db->run(QStringLiteral("SELECT COUNT(*) FROM sample_labels WHERE activity_id = ?"), {id(name)});
        return q && q->next() ? q->value(0).toInt() : -1;
    }
    SelfCheckResult check(const QList<int>& ids)
    {
        auto data = readTrainingData(activities);
        EXPECT_TRUE(data.ok());
        auto r = selfCheck(activities, *data, ids);
        EXPECT_TRUE(r.ok());
        return r.ok() ? *r : SelfCheckResult{};
    }
};

} // namespace

TEST_F(SelfCheckTest, EveryMomentIsAnsweredByModelsThatNeverSawItsRecording)
{
    record(QStringLiteral("Making tea"), {kKettle});
    record({}, {kTv});
    record(QStringLiteral("Making tea"), {kKettle});
    record({}, {kTv, kMicrowave}); // with the TV on too: whichever of the two the models read
    const SelfCheckResult r = check({id("Making tea")});
    EXPECT_EQ(r.folds, 4);
    EXPECT_EQ(r.trainings, 4);
    ASSERT_EQ(r.activities.size(), 1u);
    const ActivityCheck& tea = r.activities[0];
    EXPECT_EQ(tea.recordings, 2);
    EXPECT_EQ(tea.moments, stored("Making tea")); // each moment once
    EXPECT_EQ(tea.recognised, tea.moments);
    EXPECT_EQ(tea.falseAlarms, 0);
    EXPECT_EQ(tea.otherMoments, tea.moments); // the two negative recordings, as long as tea's
    EXPECT_TRUE(describe(tea).contains(QStringLiteral("I recognised it every time on what you showed me")));
}

TEST_F(SelfCheckTest, ADemonstrationThatLooksLikeAnotherActivityIsConfusedWithIt)
{
    // The second "Cooking" was done with the kettle, as both "Making tea"s were.
    record(QStringLiteral("Making tea"), {kKettle});
    record(QStringLiteral("Cooking"), {kMicrowave});
    record({}, {kTv});
    record({}, {});
    record(QStringLiteral("Making tea"), {kKettle});
    record(QStringLiteral("Cooking"), {kKettle});
    const SelfCheckResult r = check({id("Making tea"), id("Cooking")});
    ASSERT_EQ(r.activities.size(), 2u);
    const ActivityCheck& tea = r.activities[0];
    const ActivityCheck& cooking = r.activities[1];
    EXPECT_EQ(tea.recognised, tea.moments);
    EXPECT_EQ(tea.moments, stored("Making tea"));
    // Left out, the microwave was never on in what the models learnt from; the kettle was tea's.
    EXPECT_EQ(cooking.moments, stored("Cooking"));
    EXPECT_EQ(cooking.recognised, 0);
    EXPECT_EQ(cooking.confusedName, QStringLiteral("Making tea"));
    EXPECT_EQ(tea.confusedName, QStringLiteral("Cooking")); // tea was recognised in the kettle "Cooking"
    const QString words = describe(cooking);
    EXPECT_TRUE(words.contains(QStringLiteral("I did not recognise it"))) << words.toStdString();
    EXPECT_TRUE(words.contains(QStringLiteral("I often confuse it with “Making tea”")))
        << words.toStdString();
}

TEST_F(SelfCheckTest, OneRecordingOnlyNeedsAnotherDemonstrationToTell)
{
    record(QStringLiteral("Making tea"), {kKettle});
    record({}, {kTv});
    const SelfCheckResult r = check({id("Making tea")});
    ASSERT_EQ(r.activities.size(), 1u);
    EXPECT_EQ(r.activities[0].recordings, 1);
    EXPECT_TRUE(r.activities[0].needsAnother());
    EXPECT_TRUE(describe(r.activities[0]).contains(QStringLiteral("Please show it to me once more")));
}

TEST_F(SelfCheckTest, AStoppedCheckFailsPlainly)
{
    record(QStringLiteral("Making tea"), {kKettle});
    record({}, {kTv});
    record(QStringLiteral("Making tea"), {kKettle});
    auto data = readTrainingData(activities);
    ASSERT_TRUE(data.ok());
    std::atomic<bool> stop{true};
    TrainControl control{{}, &stop};
    auto r = selfCheck(activities, *data, {id("Making tea")}, &control);
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(r.error().contains(QStringLiteral("stopped")));
}

TEST(SelfCheckWords, TheShareIsSaidInTenths)
{
    ActivityCheck c;
    c.name = QStringLiteral("Watching TV");
    c.recordings = 3;
    c.moments = 40;
    c.recognised = 36;
    EXPECT_EQ(describe(c),
              QStringLiteral("“Watching TV”: I recognised it 9 times in 10 on what you showed me."));
    c.recognised = 4;
    EXPECT_TRUE(describe(c).contains(QStringLiteral("1 time in 10")));
    c.recognised = 39;
    EXPECT_TRUE(describe(c).contains(QStringLiteral("nearly every time")));
    c.recognised = 30;
    c.otherMoments = 10;
    c.falseAlarms = 3;
    EXPECT_TRUE(describe(c).contains(QStringLiteral("thought it was happening 3 times in 10")));
}

TEST(PlaceGroups, TheSofaIsOnePlaceAndItsSeatsOneSensor)
{
    const std::vector<PlaceGroup> groups = placeGroups(test::robotHouse());
    const auto sofa = std::find_if(groups.begin(), groups.end(),
                                   [](const PlaceGroup& g) { return g.name == QStringLiteral("Sofa"); });
    ASSERT_NE(sofa, groups.end());
    // Both rectangles of the L-shaped sofa: seats 0-2 on its back, 3 and 4 on its side.
    EXPECT_EQ(sofa->places, (QList<int>{50, 51, 52, 53, 54}));
    EXPECT_EQ(sofa->sensors, (QList<int>{15, 16, 17, 18, 19}));
    for (const PlaceGroup& g : groups) { // a place is in one group at most
        for (const PlaceGroup& other : groups) {
            if (&g == &other)
                continue;
            for (int p : g.places)
                EXPECT_FALSE(other.places.contains(p)) << p;
        }
    }
}

TEST(PlaceGroups, JoiningKeepsApartOnlyWhatThePlaceAloneToldApart)
{
    const PlaceGroup sofa{QStringLiteral("Sofa"), {50, 52}, {15, 17}};
    const QList<int> where{sensorid::kPersonPlace};
    const QHash<int, double> seat0{{sensorid::kPersonPlace, 50}, {15, 1}, {17, 0}, {kTv, 1}};
    const QHash<int, double> seat2{{sensorid::kPersonPlace, 52}, {15, 0}, {17, 1}, {kTv, 1}};
    const QHash<int, double> seat2Off{{sensorid::kPersonPlace, 52}, {15, 0}, {17, 1}, {kTv, 0}};
    EXPECT_EQ(joined(sofa, seat2, where),
              (QHash<int, double>{{sensorid::kPersonPlace, 50}, {15, 1}, {kTv, 1}}));
    EXPECT_EQ(joined(sofa, seat0, where), joined(sofa, seat2, where));
    // The activity on seat 2 with the TV on, something else on seat 0 with it off: the TV tells them apart.
    EXPECT_FALSE(keptApart(sofa, {seat2, seat2, seat2Off, seat2Off}, {1, 1, 0, 0}, where));
    std::vector<QHash<int, double>> tvOff{seat2, seat2};
    for (int i = 0; i < 2; ++i)
        tvOff.push_back(joined(sofa, seat2Off, where));
    EXPECT_FALSE(keptApart(sofa, tvOff, {1, 1, 0, 0}, where));
    // The same doings on two seats meaning two things: only the seat tells them apart.
    EXPECT_TRUE(keptApart(sofa, {seat2, seat2, seat0, seat0}, {1, 1, 0, 0}, where));
    // One stray moment is not enough to keep them apart.
    EXPECT_FALSE(keptApart(sofa, {seat2, seat2, seat0}, {1, 1, 0}, where));
}
