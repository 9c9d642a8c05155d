#pragma once
// Session: the running house behind the window. It holds the pieces the window works on (the
// database, the sensor store, the clock, the house) and makes the rest: the house index, the
// behaviour service, the action history, the simulated house (SimWorld) and the scheduler.
//
// Time: the session's clock is a stepped clock that only the session moves, in the world's fixed
// steps, with the scheduler ticking every 500 ms of house time. A QTimer moves it on in real time
// at the chosen speed (1x ... 600x); tests call runFor() instead, so a week runs in seconds and the
// same teaching gives the same run. "Test it" runs a behaviour's steps at once, outside the scheduler.

#include "behaviour/behaviourservice.h"
#include "behaviour/executor.h"
#include "behaviour/history.h"
#include "behaviour/houseindex.h"
#include "behaviour/scheduler.h"
#include "clock/clock.h"
#include "house/housemodel.h"
#include "sim/simworld.h"
#include "store/database.h"
#include "store/logretention.h"
#include "store/sensorstore.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <memory>

namespace ts::gui {

class Session : public QObject
{
    Q_OBJECT
public:
    /// `clock` must be a stepped clock (the session moves it); `store` must use it.
    Session(Database& db, SensorStore& store, Clock& clock, const HouseModel& house, QObject* parent = nullptr);
    ~Session() override;

    /// Builds the engine and the simulation; a plain reason when it cannot.
    Status open();

    Database& database() { return m_db; }
    SensorStore& sensors() { return m_store; }
    Clock& clock() { return m_clock; }
    const HouseModel& house() const { return m_house; }
    HouseIndex& houseIndex() { return *m_index; }
    BehaviourService& behaviours() { return *m_service; }
    ActionHistory& history() { return *m_history; }
    Scheduler& scheduler() { return *m_scheduler; }
    sim::SimWorld& world() { return *m_world; }
    /// How long the detailed sensor log is kept; applied by open() and once a day of house time.
    LogRetention& retention() { return *m_retention; }

    // Time controls.
    void start();              ///< runs in real time at speed()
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
    bool isTesting() const { return m_test != nullptr; }

    /// A small PNG of the house now (what the history keeps beside its entries).
    QByteArray picture() const;

    /// The last words the robot said (and when), for the window's speech line.
    QString lastSaid() const { return m_lastSaid; }

signals:
    /// After every batch of steps (several per real-time tick at high speed).
    void advanced();
    void speedChanged(double factor, bool paused);
    void said(const QString& words);
    /// Every scheduler tick (500 ms of house time), just before the behaviours are evaluated, so
    /// what listens (Show Me's recorder and recogniser) has set its sensors by then.
    void ticked(ts::Millis now);

private:
    void onTimer();
    void stepOnce();
    void reloadBehaviours();

    Database& m_db;
    SensorStore& m_store;
    Clock& m_clock;
    const HouseModel& m_house;
    std::unique_ptr<HouseIndex> m_index;
    std::unique_ptr<BehaviourService> m_service;
    std::unique_ptr<ActionHistory> m_history;
    std::unique_ptr<sim::SimWorld> m_world;
    std::unique_ptr<Scheduler> m_scheduler;
    std::unique_ptr<Executor> m_test;
    std::unique_ptr<LogRetention> m_retention;
    Behaviour m_testBehaviour;

    QTimer m_timer;
    QElapsedTimer m_real;
    double m_speed = 1.0;
    bool m_paused = false;
    double m_owed = 0;          // house ms owed to the real-time driver
    Millis m_sinceTick = 0;     // house ms since the last scheduler tick
    QString m_lastSaid;
};

} // namespace ts::gui
