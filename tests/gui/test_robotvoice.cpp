#include "gui/speech/robotvoice.h"
#include "support/testdb.h"

#include <QSignalSpy>
#include <gtest/gtest.h>

using namespace ts;

TEST(RobotVoice, WithoutAVoiceTheWordsStillCountAndThePersonIsToldOnce)
{
    test::HouseFixture f;
    gui::RobotVoice voice(*f.store, QStringLiteral("none"));
    QSignalSpy told(&voice, &gui::RobotVoice::unavailable);
    EXPECT_FALSE(voice.isAvailable());
    ASSERT_TRUE(
        f.store->set(sensorid::kRobotSpeaking, 1, QStringLiteral("It's time for your medicine")).ok());
    f.clock.advance(5 * kSecond);
    ASSERT_TRUE(f.store->set(sensorid::kRobotSpeaking, 0).ok());
    ASSERT_TRUE(f.store->set(sensorid::kRobotSpeaking, 1, QStringLiteral("Il est l'heure, Grand-mère")).ok());
    EXPECT_EQ(voice.lastSpoken(), QStringLiteral("Il est l'heure, Grand-mère")); // as typed
    ASSERT_EQ(told.count(), 1);
    EXPECT_TRUE(told.first().first().toString().contains(QStringLiteral("speech bubble")));
}

TEST(RobotVoice, MutedVoiceSaysNothing)
{
    test::HouseFixture f;
    gui::RobotVoice voice(*f.store); // the real engine if this machine has one
    QSignalSpy spoken(&voice, &gui::RobotVoice::spoken);
    voice.setMuted(true);
    ASSERT_TRUE(f.store->set(sensorid::kRobotSpeaking, 1, QStringLiteral("Hello")).ok());
    EXPECT_EQ(spoken.count(), 0);
    EXPECT_EQ(voice.lastSpoken(), QStringLiteral("Hello"));
    EXPECT_TRUE(voice.isMuted());
}

TEST(RobotVoice, OtherSensorsAndSilenceAreNotSpoken)
{
    test::HouseFixture f;
    gui::RobotVoice voice(*f.store, QStringLiteral("none"));
    ASSERT_TRUE(f.store->set(51, 1).ok());
    ASSERT_TRUE(f.store->set(sensorid::kRobotSpeaking, 1, QStringLiteral("   ")).ok());
    EXPECT_TRUE(voice.lastSpoken().isEmpty());
}
