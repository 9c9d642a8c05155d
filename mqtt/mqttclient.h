#pragma once
// MqttClient: a small wrapper over libmosquitto, the connection the bridge, the MQTT robot and the
// carers' channel share. One thread of its own keeps the connection: it connects, and when the broker is
// gone it tries again after a back-off (reconnectMin doubling to reconnectMax, reset once connected).
//
// Guarantees: a persistent session (clean session off, the same client id every start) and QoS 1, so
// what the broker kept for us while we were away arrives after a reconnect; every connect subscribes
// again (retained messages are re-read) and publishes the birth message; the last will says the
// opposite when the connection dies. Messages are queued with their arrival time and taken on the
// caller's thread (takeMessages); the password is read from its file when connecting and never kept
// in the settings, logged or shown.

#include "mqtt/mqttsettings.h"

#include <QList>
#include <QObject>
#include <QStringList>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

struct mosquitto;
struct mosquitto_message;

namespace ts::mqtt {

struct MqttMessage
{
    QString topic;
    QByteArray payload;
    bool retained = false;
    qint64 arrivedNs = 0; ///< steady clock (arrivalClockNs) when the message came off the wire
};

/// The steady clock messages are stamped with, in nanoseconds.
qint64 arrivalClockNs();

class MqttClient : public QObject
{
    Q_OBJECT
public:
    enum class State { Stopped, Connecting, Connected, WaitingToRetry };
    Q_ENUM(State)

    explicit MqttClient(MqttSettings settings, QObject* parent = nullptr);
    ~MqttClient() override; ///< says goodbye (the birth's opposite) and disconnects cleanly

    /// What the broker should say when the connection dies, and what is said on every connect (both
    /// retained, QoS 1). Set before start().
    void setWill(const QString& topic, const QByteArray& payload);
    void setBirth(const QString& topic, const QByteArray& payload);
    /// Subscribed at QoS 1 on every connect. Set before start().
    void setSubscriptions(const QStringList& topics);

    /// Checks the settings (CA file, password file) and starts connecting in the background; a plain
    /// reason when it cannot start at all. A broker that cannot be reached is not an error: it is tried
    /// again and told through stateChanged().
    Status start();
    /// Publishes the will's payload on its topic (a clean goodbye), waits up to `flush` for it and
    /// everything sent before to be acknowledged, and disconnects. Called by the destructor.
    void stop(Millis flush = 2 * kSecond);

    /// Queues a message (QoS 1 messages are kept and sent after a reconnect when not connected now).
    Status publish(const QString& topic, const QByteArray& payload, int qos = 1, bool retain = false);
    /// QoS 1 messages sent but not yet acknowledged by the broker (or still waiting for a connection).
    int unacknowledged() const;
    /// Waits up to `ms` until every QoS 1 message was acknowledged; whether they all were.
    bool flush(Millis ms);
    /// The messages that arrived since the last call, oldest first.
    QList<MqttMessage> takeMessages();
    qsizetype pendingMessages() const;

    State state() const { return m_state.load(); }
    /// Why the last connection ended or failed, in plain words (empty while all is well).
    QString lastProblem() const;
    int connects() const { return m_connects.load(); }
    const MqttSettings& settings() const { return m_settings; }

signals:
    /// The queue went from empty to not empty (emitted on the caller's thread, through its event loop).
    void messagesArrived();
    void stateChanged(ts::mqtt::MqttClient::State state, const QString& problem);
    /// A connection was accepted and the subscriptions sent (sessionPresent: the broker kept our session).
    void connected(bool sessionPresent);

private:
    static void onConnect(mosquitto*, void* self, int rc, int flags);
    static void onDisconnect(mosquitto*, void* self, int rc);
    static void onMessage(mosquitto*, void* self, const mosquitto_message* message);
    static void onPublish(mosquitto*, void* self, int mid);
    void run();
    Status send(const QString& topic, const QByteArray& payload, int qos, bool retain);
    void setState(State s, const QString& problem);
    bool waitBeforeRetry(Millis delay);

    MqttSettings m_settings;
    mosquitto* m_mosq = nullptr;
    QString m_willTopic, m_birthTopic;
    QByteArray m_willPayload, m_birthPayload;
    QStringList m_subscriptions;

    std::thread m_thread;
    std::atomic<bool> m_stop{false};
    std::atomic<State> m_state{State::Stopped};
    std::atomic<int> m_connects{0};
    std::atomic<bool> m_accepted{false};
    mutable std::mutex m_ackMutex; // guards the message ids waiting for the broker's acknowledgement
    std::condition_variable m_acked;
    std::set<int> m_pending, m_early;
    mutable std::mutex m_mutex; // guards the queue, the problem and the goodbye's acknowledgement
    std::condition_variable m_wake;
    QList<MqttMessage> m_queue;
    QString m_problem;
};

} // namespace ts::mqtt
