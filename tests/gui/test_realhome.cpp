// The window on a real home (`teachshow --mqtt ...`): a broker of the test's own, the session made as
// the window makes it (app/windowhome), the house drawing showing what the broker says, the taught
// behaviour acting through the drawn robot or the real one, and the window refusing what only a
// simulation can do (switching a thing, walking the person, going faster).
#include "../mqtt/mqtttestpeer.h"
#include "app/windowhome.h"
#include "gui/main/mainwindow.h"
#include "guifixture.h"
#include "mqtt/mqttclient.h"
#include "support/testbroker.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QStatusBar>
#include <QThread>
#include <gtest/gtest.h>

namespace ts::test {
namespace {

const char* kBehaviours = R"({"format": "teachshow-behaviours", "version": 1,
  "user_behaviours": [{"template": "whenever", "name": "Microwave on",
    "trigger": {"kind": "sensor", "sensor": "Microwave", "value": "On"},
    "actions": [{"do": "move_to", "place": "Kitchen Entrance"}, {"do": "say", "text": "Your meal is cooking"}]}]})";

using mqtt::test::settingsFor; // the MQTT tests' own: the broker's address and a client id

struct RealHomeWindow : testing::Test
{
    void open(mqtt::MqttHome::RobotKind robot)
    {
        ASSERT_TRUE(broker.start()) << broker.why().toStdString();
        app::MqttChoice choice;
        choice.settings = settingsFor(broker, QStringLiteral("window"));
        choice.robot = robot;
        home = std::make_unique<app::WindowHome>(choice);
        session = std::make_unique<gui::Session>(*house.db, *house.store, house.clock, house.house,
                                                 home->sessionOptions(*house.store));
        Status s = session->open();
        ASSERT_TRUE(s.ok()) << s.error().toStdString();
        auto n = session->behaviours().importJson(kBehaviours, QStringLiteral("microwave.json"));
        ASSERT_TRUE(n.ok()) << n.error().toStdString();
        window = std::make_unique<gui::MainWindow>(*session, QStringLiteral("none"));
        window->show();
        s = home->start(*session);
        ASSERT_TRUE(s.ok()) << s.error().toStdString();
        device = std::make_unique<mqtt::MqttClient>(settingsFor(broker, QStringLiteral("device")));
        device->setSubscriptions({QStringLiteral("teachshow/robot/command")});
        ASSERT_TRUE(device->start().ok());
        ASSERT_TRUE(runUntil([&] {
            return home->home()->client().state() == mqtt::MqttClient::State::Connected &&
                   device->state() == mqtt::MqttClient::State::Connected;
        }));
    }
    /// Runs the house in steps of 100 ms of house time, letting the broker's news in, until `done`.
    bool runUntil(const std::function<bool()>& done, int rounds = 600)
    {
        for (int i = 0; i < rounds; ++i) {
            QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
            session->runFor(100);
            if (done())
                return true;
            QThread::msleep(5);
        }
        return false;
    }
    void publish(const QString& topic, const QByteArray& payload)
    {
        Status s = device->publish(topic, payload, 1, false);
        ASSERT_TRUE(s.ok()) << s.error().toStdString();
    }
    /// The last robot command the device received (empty when none yet).
    QJsonObject lastCommand()
    {
        for (const mqtt::MqttMessage& m : device->takeMessages())
            commands.append(QJsonDocument::fromJson(m.payload).object());
        return commands.isEmpty() ? QJsonObject{} : commands.last();
    }

    TestBroker broker;
    HouseFixture house{at("2026-12-14 10:00")};
    std::unique_ptr<app::WindowHome> home;
    std::unique_ptr<gui::Session> session;
    std::unique_ptr<gui::MainWindow> window;
    std::unique_ptr<mqtt::MqttClient> device;
    QList<QJsonObject> commands;
};

TEST_F(RealHomeWindow, TheDrawingShowsTheBrokersStatesAndTheDrawnRobotDoesTheTaughtBehaviour)
{
    open(mqtt::MqttHome::RobotKind::Simulated);
    const int microwave = sensorId(house.house, QStringLiteral("Microwave"));
    EXPECT_TRUE(session->isRealHome());
    EXPECT_TRUE(window->windowTitle().contains(QStringLiteral("real house")));
    EXPECT_FALSE(session->world().options().simulatePerson);

    publish(QStringLiteral("teachshow/house/Microwave/set"), "On");
    ASSERT_TRUE(runUntil([&] { return house.store->value(microwave).value_or(0) == 1; }));
    // The drawn microwave shows it on (the drawing follows the house, it does not simulate it).
    ASSERT_TRUE(runUntil([&] { return session->world().appliances().device(microwave)->value == 1; }));

    // The taught behaviour runs: the drawn robot drives to the kitchen, and its command is published.
    ASSERT_TRUE(runUntil(
        [&] { return lastCommand().value(QStringLiteral("do")).toString() == QLatin1String("move_to"); }));
    EXPECT_EQ(commands.last().value(QStringLiteral("place")).toString(), QStringLiteral("Kitchen Entrance"));
    const int kitchen = placeId(house.house, QStringLiteral("Kitchen Entrance"));
    ASSERT_TRUE(
        runUntil([&] { return house.store->value(sensorid::kRobotPlace).value_or(0) == kitchen; }, 3000));

    // The real house switches it off; the drawing follows, and nothing here switched it back on.
    publish(QStringLiteral("teachshow/house/Microwave/set"), "Off");
    ASSERT_TRUE(runUntil([&] { return session->world().appliances().device(microwave)->value == 0; }));
    EXPECT_EQ(house.store->value(microwave).value_or(-1), 0.0);
}

TEST_F(RealHomeWindow, WhatOnlyASimulationCanDoIsRefusedInPlainWords)
{
    open(mqtt::MqttHome::RobotKind::Simulated);
    const int tv = sensorId(house.house, QStringLiteral("TV"));
    const sim::Device* d = session->world().appliances().device(tv);
    ASSERT_NE(d, nullptr);
    const double before = house.store->value(tv).value_or(0);
    Status s = session->world().click(d->at);
    ASSERT_FALSE(s.ok());
    EXPECT_TRUE(s.error().contains(QStringLiteral("real house"))) << s.error().toStdString();
    runUntil([] { return false; }, 5);
    EXPECT_EQ(house.store->value(tv).value_or(0), before); // nothing was invented

    s = session->world().walkPersonTo(d->at);
    EXPECT_FALSE(s.ok());
    EXPECT_FALSE(session->world().dragPerson(d->at));

    // The window does not offer it: the speeds but real time, pause and "Go to" are greyed out.
    for (const char* name : {"speed10", "speed60", "speed600", "pause", "jump"}) {
        auto* b = window->findChild<QWidget*>(QLatin1String(name));
        ASSERT_NE(b, nullptr) << name;
        EXPECT_FALSE(b->isEnabled()) << name;
        EXPECT_TRUE(b->toolTip().contains(QStringLiteral("real house"))) << name;
        // and it looks it: the style's disabled text is not the enabled text.
        EXPECT_NE(b->palette().color(QPalette::Disabled, QPalette::ButtonText),
                  b->palette().color(QPalette::Active, QPalette::ButtonText));
    }
    QString told;
    QObject::connect(session.get(), &gui::Session::notice, [&](const QString& t) { told = t; });
    session->setSpeed(10);
    EXPECT_EQ(session->speed(), 1.0);
    EXPECT_TRUE(told.contains(QStringLiteral("real time"))) << told.toStdString();
    session->setPaused(true);
    EXPECT_FALSE(session->isPaused());
    const Millis now = house.clock.now();
    EXPECT_FALSE(session->jumpTo(now + kHour));
    EXPECT_EQ(house.clock.now(), now);
}

TEST_F(RealHomeWindow, TheBridgesNewsReachesTheStatusLine)
{
    open(mqtt::MqttHome::RobotKind::Simulated);
    publish(QStringLiteral("teachshow/house/Microwave/set"), "banana");
    ASSERT_TRUE(runUntil([&] {
        return window->statusBar()->currentMessage().contains(QStringLiteral("banana"));
    })) << window->statusBar()->currentMessage().toStdString();
}

TEST_F(RealHomeWindow, WithTheRealRobotTheCommandGoesOutAndTheDrawnRobotFollowsItsPlaceSensor)
{
    open(mqtt::MqttHome::RobotKind::Mqtt);
    const int kitchen = placeId(house.house, QStringLiteral("Kitchen Entrance"));
    const QPointF start = session->world().simRobot().position();
    publish(QStringLiteral("teachshow/house/Microwave/set"), "On");
    ASSERT_TRUE(runUntil(
        [&] { return lastCommand().value(QStringLiteral("do")).toString() == QLatin1String("move_to"); }));
    // The drawn robot does not drive by itself: the real one does.
    runUntil([] { return false; }, 50);
    EXPECT_LT(QLineF(session->world().simRobot().position(), start).length(), 0.01);
    EXPECT_FALSE(session->world().simRobot().moving());
    EXPECT_EQ(house.store->value(sensorid::kRobotMoving).value_or(0), 1.0); // the real one is on its way

    // The real robot reports where it is: the drawing puts it there.
    publish(QStringLiteral("teachshow/house/%1/set").arg(sensorid::kRobotPlace), QByteArray::number(kitchen));
    const HousePlace* k = house.house.place(kitchen);
    ASSERT_NE(k, nullptr);
    ASSERT_TRUE(runUntil(
        [&] { return QLineF(session->world().simRobot().position(), QPointF(k->x, k->y)).length() < 0.05; }));
}

} // namespace
} // namespace ts::test
