#include "support/testbroker.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QStandardPaths>
#include <QThread>
#include <arpa/inet.h>
#include <functional>
#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <unistd.h>

namespace ts::test {

namespace {

bool canConnect(int port)
{
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0)
        return false;
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(quint16(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    ::close(fd);
    return ok;
}

QString findProgram(const QString& name)
{
    QString path = QStandardPaths::findExecutable(name);
    if (path.isEmpty())
        path = QStandardPaths::findExecutable(
            name, {QStringLiteral("/usr/sbin"), QStringLiteral("/usr/local/sbin")});
    return path;
}

bool writeFile(const QString& path, const QByteArray& text)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(text) == text.size();
}

} // namespace

int freePort()
{
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = 0;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    int port = 0;
    if (fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0)
        port = ntohs(a.sin_port);
    if (fd >= 0)
        ::close(fd);
    return port;
}

bool waitUntil(const std::function<bool()>& done, int ms)
{
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > ms)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(5);
    }
    return true;
}

TestBroker::TestBroker(BrokerOptions options) : m_options(options), m_port(freePort()) {}

TestBroker::~TestBroker()
{
    stop();
}

QString TestBroker::address() const
{
    return QStringLiteral("%1://127.0.0.1:%2")
        .arg(m_options.tls ? QStringLiteral("mqtts") : QStringLiteral("mqtt"))
        .arg(m_port);
}

QString TestBroker::caFile() const
{
    return m_dir.filePath(QStringLiteral("ca.crt"));
}

QString TestBroker::passwordFile() const
{
    return m_dir.filePath(QStringLiteral("client-password"));
}

QString TestBroker::log() const
{
    QFile f(m_dir.filePath(QStringLiteral("mosquitto.log")));
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

bool TestBroker::run(const QString& program, const QStringList& args)
{
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(program, args);
    if (!p.waitForFinished(30000) || p.exitCode() != 0) {
        m_why = QStringLiteral("%1 failed: %2").arg(program, QString::fromUtf8(p.readAll()));
        return false;
    }
    return true;
}

bool TestBroker::makeCertificates()
{
    const QString openssl = findProgram(QStringLiteral("openssl"));
    if (openssl.isEmpty()) {
        m_why = QStringLiteral("openssl is not installed");
        return false;
    }
    const QString d = m_dir.path() + QLatin1Char('/');
    const QStringList ec{QStringLiteral("-newkey"), QStringLiteral("ec"), QStringLiteral("-pkeyopt"),
                         QStringLiteral("ec_paramgen_curve:prime256v1"), QStringLiteral("-nodes")};
    if (!writeFile(d + QStringLiteral("ext.cnf"), "subjectAltName=IP:127.0.0.1,DNS:localhost\n"))
        return false;
    return run(openssl, QStringList{QStringLiteral("req"), QStringLiteral("-x509")} + ec +
                            QStringList{QStringLiteral("-keyout"), d + QStringLiteral("ca.key"),
                                        QStringLiteral("-out"), d + QStringLiteral("ca.crt"),
                                        QStringLiteral("-days"), QStringLiteral("2"), QStringLiteral("-subj"),
                                        QStringLiteral("/CN=Teach Me test CA")}) &&
           run(openssl, QStringList{QStringLiteral("req")} + ec +
                            QStringList{QStringLiteral("-keyout"), d + QStringLiteral("server.key"),
                                        QStringLiteral("-out"), d + QStringLiteral("server.csr"),
                                        QStringLiteral("-subj"), QStringLiteral("/CN=127.0.0.1")}) &&
           run(openssl,
               {QStringLiteral("x509"), QStringLiteral("-req"), QStringLiteral("-in"),
                d + QStringLiteral("server.csr"), QStringLiteral("-CA"), d + QStringLiteral("ca.crt"),
                QStringLiteral("-CAkey"), d + QStringLiteral("ca.key"), QStringLiteral("-CAcreateserial"),
                QStringLiteral("-out"), d + QStringLiteral("server.crt"), QStringLiteral("-days"),
                QStringLiteral("2"), QStringLiteral("-extfile"), d + QStringLiteral("ext.cnf")});
}

QString TestBroker::otherCaFile()
{
    const QString path = m_dir.filePath(QStringLiteral("other-ca.crt"));
    if (!QFile::exists(path))
        run(findProgram(QStringLiteral("openssl")),
            {QStringLiteral("req"), QStringLiteral("-x509"), QStringLiteral("-newkey"), QStringLiteral("ec"),
             QStringLiteral("-pkeyopt"), QStringLiteral("ec_paramgen_curve:prime256v1"),
             QStringLiteral("-nodes"), QStringLiteral("-keyout"),
             m_dir.filePath(QStringLiteral("other-ca.key")), QStringLiteral("-out"), path,
             QStringLiteral("-days"), QStringLiteral("2"), QStringLiteral("-subj"),
             QStringLiteral("/CN=Someone else")});
    return path;
}

bool TestBroker::prepare()
{
    if (m_prepared)
        return true;
    if (!m_dir.isValid() || m_port == 0) {
        m_why = QStringLiteral("no temporary folder or free port");
        return false;
    }
    const QString d = m_dir.path() + QLatin1Char('/');
    QByteArray config;
    config += "listener " + QByteArray::number(m_port) + " 127.0.0.1\n";
    // Started as root, mosquitto would become the "mosquitto" user and lose the temporary folder.
    if (const passwd* pw = ::getpwuid(::geteuid()))
        config += "user " + QByteArray(pw->pw_name) + "\n";
    config += "log_dest file " + (d + QStringLiteral("mosquitto.log")).toUtf8() + "\n";
    config += "log_type all\n";
    config += "max_queued_messages 100000\n";
    if (m_options.persistence)
        config += "persistence true\npersistence_location " + d.toUtf8() + "\nautosave_interval 1\n";
    if (m_options.passwords) {
        // Written in plain text, then hashed in place: the password is never on a command line.
        if (!writeFile(d + QStringLiteral("passwd"), user().toUtf8() + ":kettle-42\n") ||
            !run(findProgram(QStringLiteral("mosquitto_passwd")),
                 {QStringLiteral("-U"), d + QStringLiteral("passwd")}))
            return false;
        config += "allow_anonymous false\npassword_file " + (d + QStringLiteral("passwd")).toUtf8() + "\n";
    } else {
        config += "allow_anonymous true\n";
    }
    if (!writeFile(passwordFile(), "kettle-42\n"))
        return false;
    if (m_options.tls) {
        if (!makeCertificates())
            return false;
        config += "cafile " + (d + QStringLiteral("ca.crt")).toUtf8() + "\ncertfile " +
                  (d + QStringLiteral("server.crt")).toUtf8() + "\nkeyfile " +
                  (d + QStringLiteral("server.key")).toUtf8() + "\n";
    }
    if (!writeFile(d + QStringLiteral("mosquitto.conf"), config))
        return false;
    m_prepared = true;
    return true;
}

bool TestBroker::start()
{
    if (running())
        return true;
    const QString program = findProgram(QStringLiteral("mosquitto"));
    if (program.isEmpty()) {
        m_why = QStringLiteral("mosquitto is not installed (scripts/setup.sh installs it)");
        return false;
    }
    if (!prepare())
        return false;
    m_process = std::make_unique<QProcess>();
    m_process->setProcessChannelMode(QProcess::MergedChannels);
    m_process->start(program, {QStringLiteral("-c"), m_dir.filePath(QStringLiteral("mosquitto.conf"))});
    if (!m_process->waitForStarted(5000)) {
        m_why = QStringLiteral("mosquitto did not start: %1").arg(m_process->errorString());
        return false;
    }
    QElapsedTimer t;
    t.start();
    while (!canConnect(m_port)) {
        if (m_process->state() != QProcess::Running || t.elapsed() > 10000) {
            m_why = QStringLiteral("mosquitto did not listen on 127.0.0.1:%1: %2 %3")
                        .arg(m_port)
                        .arg(QString::fromUtf8(m_process->readAll()), log());
            stop();
            return false;
        }
        QThread::msleep(20);
    }
    return true;
}

void TestBroker::stop()
{
    if (!m_process)
        return;
    if (m_process->state() != QProcess::NotRunning) {
        m_process->terminate();
        if (!m_process->waitForFinished(10000)) {
            m_process->kill();
            m_process->waitForFinished(5000);
        }
    }
    m_process.reset();
}

bool TestBroker::running() const
{
    return m_process && m_process->state() == QProcess::Running;
}

} // namespace ts::test
