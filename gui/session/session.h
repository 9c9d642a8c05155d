#pragma once
// Session: the running house behind the window, a thin driver of core's HouseRuntime over the
// simulated house (SimWorld). It holds what the window works on (the database, the sensor store, the
// clock, the house) and adds what only a window needs: real time from a QTimer at a chosen speed,
// pause and jumps, "Test it", the pictures the history keeps and the robot's last words.
//
// Time: the runtime moves the stepped clock in the world's fixed steps and ticks every 500 ms of house
// time, exactly as `teachshow simulate` and `teachshow run` do. A QTimer moves it on in real time at the
// chosen speed (1x ... 600x); tests call runFor() instead, so a week runs in seconds and the same
// teaching gives the same run. A house that ran before resumes from the house time it was left at.
//
// A real home (--mqtt, docs/mqtt.md): the drawn house then simulates neither the person nor the things
// (they show the house's own sensors) and the runtime's sensor source is the one SessionOptions::realHome
// makes from it; the clock follows real time and the speed controls are refused.

#include "core/clock/clock.h"
#include "core/house/housemodel.h"
#include "core/runtime/houseruntime.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"
#include "sim/simworld.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <memory>

namespace ts::gui {

/// What a real home gives the runtime: its sensor source (with the robot) and where carers' messages go.
struct RealHomeParts
{
    World* source = nullptr;
    DeliveryChannel* carers = nullptr; ///< none: the runtime's options say
};

/// How the window's house runs: the simulated house (the defaults) or a real home.
struct SessionOptions
{
    /// A real home's parts, made from the drawn house once it exists (its robot acts when the robot is
    /// simulated). A plain reason when they cannot be made. Null: the simulated house.
    std::function<Result<RealHomeParts>(sim::SimWorld& drawn)> realHome;
    /// The drawn house; for a real home simulatePerson and simulateDevices are switched off by open().
    sim::SimOptions sim;
    HouseRuntimeOptions runtime = defaultRuntimeOptions();
};

class Session : public QObject
{
    Q_OBJECT
public:
    /// `clock` must be a stepped clock (the session moves it); `store` must use it.
    Session(Database& db, SensorStore& store, Clock& clock, const HouseModel& house,
            SessionOptions options = {}, QObject* parent = nullptr);
    ~Session() override;

    /// Builds the engine and the simulation; a plain reason when it cannot.
    Status open();

    Database& database() { return m_db; }
    SensorStore& sensors() { return m_store; }
    Clock& clock() { return m_clock; }
    const HouseModel& house() const { return m_house; }
    HouseRuntime& runtime() { return *m_runtime; }
    HouseIndex& houseIndex() { return m_runtime->houseIndex(); }
    BehaviourService& behaviours() { return m_runtime->behaviours(); }
    ActionHistory& history() { return m_runtime->history(); }
    Scheduler& scheduler() { return m_runtime->scheduler(); }
    /// The messages to carers that "tell a carer" put there.
    Outbox& outbox() { return m_runtime->outbox(); }
    sim::SimWorld& world() { return *m_world; }
    /// How long the detailed sensor log is kept; applied by open() and once a day of house time.
    LogRetention& retention() { return m_runtime->retention(); }

    // Time controls.
    void start(); ///< runs in real time at speed()
    void stop();
    void setSpeed(double factor);
    double speed() const { return m_speed; }
    void setPaused(bool paused);
    bool isPaused() const { return m_paused; }
    /// Moves on to the next time `timeOfDay` is on the clock (today or tomorrow); the house
    /// keeps its state, so "for more than" conditions see the time that passed.
    void jumpToTimeOfDay(Millis timeOfDay);
    /// Moves the clock to house time t (forward only; false when t is not later than now).
    bool jumpTo(Millis t);

    /// Runs the house for d of house time in fixed steps, as fast as possible (tests, jumps).
    void runFor(Millis d);
    /// Runs until `done` or until `limit` of house time passed; returns whether `done` became true.
    bool runUntil(const std::function<bool()>& done, Millis limit);

    /// "Test it": does the steps of user behaviour `id` now, whatever its conditions say.
    Status testNow(int userBehaviourId);
    /// "Do it now": does a skill taught "only when I tell you" now (its own guards still apply).
    Status doSkillNow(const QString& skill);
    bool isTesting() const { return m_runtime && m_runtime->isTryingOut(); }

    /// A small PNG of the house now (what the history keeps beside its entries).
    QByteArray picture() const;

    /// The last words the robot said (and when), for the window's speech line.
    QString lastSaid() const { return m_lastSaid; }

    /// Whether this is a real home (its sensors from a broker, the person not simulated).
    bool isRealHome() const { return bool(m_options.realHome); }
    /// News for the person (the real home's connection): shown in the window's status line.
    void tell(const QString& text) { emit notice(text); }

signals:
    /// After every batch of steps (several per real-time tick at high speed).
    void advanced();
    void speedChanged(double factor, bool paused);
    void said(const QString& words);
    /// Every scheduler tick (500 ms of house time), just before the behaviours are evaluated, so
    /// what listens (Show Me's recorder and recogniser) has set its sensors by then.
    void ticked(ts::Millis now);
    void notice(const QString& text);

private:
    void onTimer();

    Database& m_db;
    SensorStore& m_store;
    Clock& m_clock;
    const HouseModel& m_house;
    SessionOptions m_options;
    std::unique_ptr<sim::SimWorld> m_world;
    std::unique_ptr<HouseRuntime> m_runtime;

    QTimer m_timer;
    QElapsedTimer m_real;
    double m_speed = 1.0;
    bool m_paused = false;
    double m_owed = 0; // house ms owed to the real-time driver
    QString m_lastSaid;
    int m_faultListener = 0;
};

} // namespace ts::gui
