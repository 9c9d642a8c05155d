#include "mqtt/mqttclient.h"

#include "core/util/faults.h"
#include "core/util/words.h"

#include <QFileInfo>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <mosquitto.h>
#include <vector>

namespace ts::mqtt {

namespace {

struct Library
{
    Library() { mosquitto_lib_init(); }
    ~Library() { mosquitto_lib_cleanup(); }
};

void ensureLibrary()
{
    static Library library;
}

QString connackWords(int rc)
{
    switch (rc) {
    case 1:
        return QStringLiteral("the broker does not speak this MQTT version");
    case 2:
        return QStringLiteral("the broker refused the client id");
    case 3:
        return QStringLiteral("the broker is unavailable");
    case 4:
        return QStringLiteral(
            "the broker refused the user name or password (check --mqtt-user and the password file)");
    case 5:
        return QStringLiteral(
            "the broker refused the connection: not authorised (check --mqtt-user and the password file)");
    default:
        return QStringLiteral("the broker refused the connection (reason %1)").arg(rc);
    }
}

QString errorWords(int rc, int savedErrno)
{
    switch (rc) {
    case MOSQ_ERR_ERRNO:
        return QStringLiteral("cannot reach the broker: %1")
            .arg(QString::fromLocal8Bit(std::strerror(savedErrno)));
    case MOSQ_ERR_TLS:
        return QStringLiteral(
            "the TLS handshake with the broker failed (is the CA file the one that signed the "
            "broker's certificate, and is the address the certificate's name?)");
    case MOSQ_ERR_EAI:
        return QStringLiteral("the broker's host name could not be found");
    case MOSQ_ERR_NO_CONN:
    case MOSQ_ERR_CONN_LOST:
        return QStringLiteral("the connection to the broker was lost");
    default:
        return QString::fromUtf8(mosquitto_strerror(rc));
    }
}

} // namespace

qint64 arrivalClockNs()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

MqttClient::MqttClient(MqttSettings settings, QObject* parent)
    : QObject(parent), m_settings(std::move(settings))
{
    ensureLibrary();
    const QByteArray id = m_settings.effectiveClientId().toUtf8();
    m_mosq = mosquitto_new(id.constData(), false, this); // persistent session
    if (!m_mosq)
        return;
    mosquitto_threaded_set(m_mosq, true);
    mosquitto_connect_with_flags_callback_set(m_mosq, &MqttClient::onConnect);
    mosquitto_disconnect_callback_set(m_mosq, &MqttClient::onDisconnect);
    mosquitto_message_callback_set(m_mosq, &MqttClient::onMessage);
    mosquitto_publish_callback_set(m_mosq, &MqttClient::onPublish);
    mosquitto_max_inflight_messages_set(m_mosq, 100);
}

MqttClient::~MqttClient()
{
    stop();
    if (m_mosq)
        mosquitto_destroy(m_mosq);
}

void MqttClient::setWill(const QString& topic, const QByteArray& payload)
{
    m_willTopic = topic;
    m_willPayload = payload;
}

void MqttClient::setBirth(const QString& topic, const QByteArray& payload)
{
    m_birthTopic = topic;
    m_birthPayload = payload;
}

void MqttClient::setSubscriptions(const QStringList& topics)
{
    m_subscriptions = topics;
}

Status MqttClient::start()
{
    if (!m_mosq)
        return fail(QStringLiteral("the MQTT client could not be made (out of memory?)"));
    if (m_thread.joinable())
        return {};
    if (!m_settings.caFile.isEmpty() || m_settings.tls) {
        if (!m_settings.caFile.isEmpty() && !QFileInfo(m_settings.caFile).isFile())
            return fail(QStringLiteral("--mqtt-cafile: there is no file %1").arg(m_settings.caFile));
        const QByteArray ca = m_settings.caFile.toLocal8Bit();
        const int rc =
            mosquitto_tls_set(m_mosq, ca.isEmpty() ? nullptr : ca.constData(),
                              ca.isEmpty() ? "/etc/ssl/certs" : nullptr, nullptr, nullptr, nullptr);
        if (rc != MOSQ_ERR_SUCCESS)
            return fail(
                QStringLiteral("--mqtt-cafile: %1 cannot be used for TLS: %2")
                    .arg(QFileInfo(m_settings.caFile).fileName(), QString::fromUtf8(mosquitto_strerror(rc))));
        m_settings.tls = true;
    }
    if (!m_settings.passwordFile.isEmpty() && m_settings.user.isEmpty())
        return fail(QStringLiteral("--mqtt-password-file needs --mqtt-user: whose password is it?"));
    if (!m_settings.user.isEmpty()) {
        QByteArray password;
        if (!m_settings.passwordFile.isEmpty()) {
            auto read = readPasswordFile(m_settings.passwordFile);
            if (!read)
                return fail(read.error());
            password = *read;
        }
        const QByteArray user = m_settings.user.toUtf8();
        const int rc = mosquitto_username_pw_set(m_mosq, user.constData(),
                                                 password.isEmpty() ? nullptr : password.constData());
        password.fill('\0'); // the library keeps its own copy; ours goes now
        if (rc != MOSQ_ERR_SUCCESS)
            return fail(QStringLiteral("--mqtt-user: %1").arg(QString::fromUtf8(mosquitto_strerror(rc))));
    }
    if (!m_willTopic.isEmpty()) {
        const QByteArray topic = m_willTopic.toUtf8();
        if (mosquitto_will_set(m_mosq, topic.constData(), int(m_willPayload.size()),
                               m_willPayload.constData(), 1, true) != MOSQ_ERR_SUCCESS)
            return fail(QStringLiteral("the last will on %1 cannot be set").arg(m_willTopic));
    }
    m_stop = false;
    m_thread = std::thread([this] { run(); });
    return {};
}

void MqttClient::stop(Millis flushFor)
{
    if (!m_thread.joinable())
        return;
    if (state() == State::Connected) {
        if (!m_willTopic.isEmpty())
            faults::check(words::Store::tr("telling the home's broker that the house is going offline"),
                          publish(m_willTopic, m_willPayload, 1, true));
        flush(flushFor);
    }
    m_stop = true;
    m_wake.notify_all();
    m_thread.join();
    setState(State::Stopped, {});
}

bool MqttClient::flush(Millis ms)
{
    std::unique_lock lock(m_ackMutex);
    return m_acked.wait_for(lock, std::chrono::milliseconds(ms), [this] { return m_pending.empty(); });
}

int MqttClient::unacknowledged() const
{
    std::lock_guard lock(m_ackMutex);
    return int(m_pending.size());
}

Status MqttClient::publish(const QString& topic, const QByteArray& payload, int qos, bool retain)
{
    if (!m_mosq)
        return fail(QStringLiteral("there is no MQTT client"));
    return send(topic, payload, qos, retain);
}

Status MqttClient::send(const QString& topic, const QByteArray& payload, int qos, bool retain)
{
    const QByteArray t = topic.toUtf8();
    int mid = 0;
    const int rc =
        mosquitto_publish(m_mosq, &mid, t.constData(), int(payload.size()), payload.constData(), qos, retain);
    if (rc == MOSQ_ERR_SUCCESS) {
        if (qos > 0) {
            std::lock_guard lock(m_ackMutex);
            // The acknowledgement may have come before we got here.
            if (m_early.erase(mid) == 0)
                m_pending.insert(mid);
        }
        return {};
    }
    if (rc == MOSQ_ERR_NO_CONN)
        return fail(QStringLiteral("not connected to the broker, so nothing was sent on %1").arg(topic));
    return fail(QStringLiteral("the message on %1 could not be sent: %2")
                    .arg(topic, QString::fromUtf8(mosquitto_strerror(rc))));
}

QList<MqttMessage> MqttClient::takeMessages()
{
    std::lock_guard lock(m_mutex);
    QList<MqttMessage> out;
    out.swap(m_queue);
    return out;
}

qsizetype MqttClient::pendingMessages() const
{
    std::lock_guard lock(m_mutex);
    return m_queue.size();
}

QString MqttClient::lastProblem() const
{
    std::lock_guard lock(m_mutex);
    return m_problem;
}

void MqttClient::setState(State s, const QString& problem)
{
    {
        std::lock_guard lock(m_mutex);
        m_problem = problem;
    }
    m_state = s;
    emit stateChanged(s, problem);
}

bool MqttClient::waitBeforeRetry(Millis delay)
{
    std::unique_lock lock(m_mutex);
    m_wake.wait_for(lock, std::chrono::milliseconds(delay), [this] { return m_stop.load(); });
    return !m_stop;
}

void MqttClient::run()
{
    const QByteArray host = m_settings.host.toUtf8();
    Millis delay = m_settings.reconnectMin;
    bool first = true;
    while (!m_stop) {
        setState(State::Connecting, {});
        m_accepted = false;
        QString problem;
        int rc =
            first ? mosquitto_connect(m_mosq, host.constData(), m_settings.port, m_settings.keepAliveSeconds)
                  : mosquitto_reconnect(m_mosq);
        first = false;
        if (rc != MOSQ_ERR_SUCCESS) {
            problem = errorWords(rc, errno);
        } else {
            while (!m_stop && (rc = mosquitto_loop(m_mosq, 100, 1)) == MOSQ_ERR_SUCCESS) {
            }
            if (m_stop) {
                mosquitto_disconnect(m_mosq);
                for (int i = 0; i < 20 && mosquitto_loop(m_mosq, 50, 1) == MOSQ_ERR_SUCCESS; ++i) {
                }
                break;
            }
            problem = lastProblem();
            if (problem.isEmpty() || m_accepted)
                problem = errorWords(rc, errno);
        }
        if (m_accepted)
            delay = m_settings.reconnectMin; // it worked for a while: start the back-off again
        setState(State::WaitingToRetry,
                 QStringLiteral("%1; trying again in %2").arg(problem, housetime::formatDuration(delay)));
        if (!waitBeforeRetry(delay))
            break;
        delay = std::min(delay * 2, m_settings.reconnectMax);
    }
}

void MqttClient::onConnect(mosquitto* mosq, void* self, int rc, int flags)
{
    auto* c = static_cast<MqttClient*>(self);
    if (rc != 0) {
        std::lock_guard lock(c->m_mutex);
        c->m_problem = connackWords(rc);
        return;
    }
    c->m_accepted = true;
    ++c->m_connects;
    std::vector<QByteArray> topics;
    for (const QString& t : c->m_subscriptions)
        topics.push_back(t.toUtf8());
    std::vector<char*> pointers;
    for (QByteArray& t : topics)
        pointers.push_back(t.data());
    if (!pointers.empty())
        mosquitto_subscribe_multiple(mosq, nullptr, int(pointers.size()), pointers.data(), 1, 0, nullptr);
    if (!c->m_birthTopic.isEmpty())
        faults::check(words::Store::tr("telling the home's broker that the house is online"),
                      c->send(c->m_birthTopic, c->m_birthPayload, 1, true));
    c->setState(State::Connected, {});
    emit c->connected((flags & 1) != 0);
}

void MqttClient::onDisconnect(mosquitto*, void* self, int rc)
{
    auto* c = static_cast<MqttClient*>(self);
    if (rc != 0 && c->m_accepted) {
        std::lock_guard lock(c->m_mutex);
        c->m_problem = QStringLiteral("the connection to the broker was lost");
    }
}

void MqttClient::onMessage(mosquitto*, void* self, const mosquitto_message* message)
{
    auto* c = static_cast<MqttClient*>(self);
    MqttMessage m;
    m.arrivedNs = arrivalClockNs();
    m.topic = QString::fromUtf8(message->topic);
    m.payload = QByteArray(static_cast<const char*>(message->payload), message->payloadlen);
    m.retained = message->retain;
    bool wasEmpty = false;
    {
        std::lock_guard lock(c->m_mutex);
        wasEmpty = c->m_queue.isEmpty();
        c->m_queue.append(std::move(m));
    }
    if (wasEmpty)
        emit c->messagesArrived();
}

void MqttClient::onPublish(mosquitto*, void* self, int mid)
{
    auto* c = static_cast<MqttClient*>(self);
    std::lock_guard lock(c->m_ackMutex);
    if (c->m_pending.erase(mid) == 0) {
        if (c->m_early.size() > 1000) // QoS 0 messages are told too; they are never waited for
            c->m_early.clear();
        c->m_early.insert(mid);
    }
    c->m_acked.notify_all();
}

} // namespace ts::mqtt
