#pragma once
// MqttBridge: a real home's sensors in, the house's states out (docs/mqtt.md). Messages on the house
// file's mapped topics and on <prefix>/house/<sensor>/set become sensor changes, stored with the time
// they arrived; every change of any sensor (house, robot, semantic, learnt activity) is published
// retained on <prefix>/state/<id>; semantic sensors and activities are announced to Home Assistant.
//
// Guarantees: a payload that cannot be read or a sensor that does not exist is told once per topic in
// plain words (logLine), counted and ignored, never stopping the house; a house sensor silent for
// staleAfter is marked stale (its last value is kept, the scheduler goes on with it) until it is heard
// again. The bridge works on the caller's thread: pump() takes what the client queued.

#include "core/house/housemodel.h"
#include "mqtt/mqttclient.h"

#include <QHash>
#include <QObject>
#include <QSet>
#include <functional>

namespace ts {
class SensorStore;
}

namespace ts::mqtt {

struct BridgeCounts
{
    qint64 received = 0;  ///< messages taken from the client
    qint64 readings = 0;  ///< sensor readings handed to the store (a change or the same value again)
    qint64 malformed = 0; ///< payloads that could not be read
    qint64 unknown = 0;   ///< messages for a sensor that does not exist
};

class MqttBridge : public QObject
{
    Q_OBJECT
public:
    /// Sets the client's subscriptions, will and birth: make the bridge before client.start().
    MqttBridge(MqttClient& client, SensorStore& store, const HouseModel& house, QObject* parent = nullptr);

    /// Every mapped topic, <prefix>/house/+/set and <prefix>/robot/status.
    QStringList subscriptions() const;
    /// Stores everything that arrived (one transaction), routes the robot's answers, marks silent
    /// sensors stale. Returns how many messages it took.
    int pump();

    /// Called with each message on <prefix>/robot/status, in order with the sensor changes.
    void setRobotStatusHandler(std::function<void(const MqttMessage&)> handler)
    {
        m_robotStatus = std::move(handler);
    }
    /// Called after each stored batch with every message's delay from arrival to stored (nanoseconds).
    void setDelayObserver(std::function<void(qint64)> observer) { m_delay = std::move(observer); }

    bool isStale(int sensorId) const { return m_stale.contains(sensorId); }
    QList<int> staleSensors() const;
    const BridgeCounts& counts() const { return m_counts; }
    MqttClient& client() { return m_client; }

signals:
    /// One line for the log, in plain words ("MQTT: connected to mqtt://127.0.0.1:1883").
    void logLine(const QString& line);
    void staleChanged(int sensorId, bool stale);

private:
    void onConnected(bool sessionPresent);
    void onClientState(MqttClient::State state, const QString& problem);
    void onSensorChanged(int id, double value, Millis at);
    void publishDiscovery();
    void publishState(int id, bool force);
    void heard(int id, Millis at);
    void checkStale(Millis now);
    void tellOnce(const QString& key, const QString& line);

    MqttClient& m_client;
    SensorStore& m_store;
    const HouseModel& m_house;
    QString m_prefix;
    QHash<QString, QList<int>> m_mapped; ///< topic -> the house sensors read from it
    QHash<int, Millis> m_lastHeard;      ///< house sensors: when they last said anything
    QSet<int> m_stale;
    QSet<int> m_announced; ///< sensors Home Assistant was told about
    QSet<QString> m_told;
    BridgeCounts m_counts;
    std::function<void(const MqttMessage&)> m_robotStatus;
    std::function<void(qint64)> m_delay;
};

} // namespace ts::mqtt
