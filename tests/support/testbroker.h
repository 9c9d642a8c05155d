#pragma once
// TestBroker: a mosquitto broker of the test's own, on 127.0.0.1 at a free port (never any other
// address), with a generated configuration in a temporary folder: optionally TLS (a self-signed CA and
// a server certificate made here with openssl), a password file (made with mosquitto_passwd) and
// persistence (so a restart keeps sessions and queued messages). Stopped and removed at the end.

#include <QProcess>
#include <QString>
#include <QTemporaryDir>
#include <functional>
#include <memory>

namespace ts::test {

struct BrokerOptions
{
    bool tls = false;
    bool passwords = false; ///< only user "carer" with password "kettle-42" may connect
    bool persistence = true;
};

class TestBroker
{
public:
    explicit TestBroker(BrokerOptions options = {});
    ~TestBroker();

    /// Starts mosquitto and waits until it accepts connections; false (with why()) when it cannot.
    bool start();
    /// Stops it (SIGTERM: it saves its sessions) and waits for it to end.
    void stop();
    bool running() const;

    int port() const { return m_port; }
    /// "mqtt://127.0.0.1:PORT" (mqtts:// with TLS).
    QString address() const;
    QString caFile() const;       ///< the CA that signed the server's certificate
    QString otherCaFile();        ///< a CA that did not (made on first use)
    QString passwordFile() const; ///< the client's password file (first line: the password)
    static QString user() { return QStringLiteral("carer"); }
    QString dir() const { return m_dir.path(); }
    QString why() const { return m_why; }
    /// What the broker logged.
    QString log() const;

private:
    bool prepare();
    bool makeCertificates();
    bool run(const QString& program, const QStringList& args);

    BrokerOptions m_options;
    QTemporaryDir m_dir;
    int m_port = 0;
    std::unique_ptr<QProcess> m_process;
    QString m_why;
    bool m_prepared = false;
};

/// A free TCP port on 127.0.0.1.
int freePort();
/// Runs the event loop until `done` holds or `ms` pass; returns whether it held.
bool waitUntil(const std::function<bool()>& done, int ms = 5000);

} // namespace ts::test
