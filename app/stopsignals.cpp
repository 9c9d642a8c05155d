#include "app/stopsignals.h"

#include <QCoreApplication>
#include <QSocketNotifier>
#include <csignal>
#include <fcntl.h>
#include <unistd.h>

namespace ts::app {

namespace {

volatile std::sig_atomic_t g_stop = 0;
volatile std::sig_atomic_t g_wakeFd = -1; ///< the pipe's writing end, once quitOnStopSignal() made it

extern "C" void onStopSignal(int)
{
    g_stop = 1;
    if (g_wakeFd >= 0) {
        const char byte = 1;
        [[maybe_unused]] const ssize_t n = ::write(g_wakeFd, &byte, 1); // async-signal-safe
    }
}

} // namespace

void catchStopSignals(bool cutSleep)
{
    struct sigaction sa = {};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = cutSleep ? 0 : SA_RESTART; // nanosleep ends at a signal either way
    sigaction(SIGTERM, &sa, nullptr);
    sigaction(SIGINT, &sa, nullptr);
}

bool stopRequested()
{
    return g_stop != 0;
}

void quitOnStopSignal(QCoreApplication& app)
{
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC | O_NONBLOCK) != 0)
        return; // the signals still set the flag; the window then ends as it did before
    auto* notifier = new QSocketNotifier(fds[0], QSocketNotifier::Read, &app);
    QObject::connect(notifier, &QSocketNotifier::activated, &app, [fd = fds[0]] {
        char bytes[16];
        while (::read(fd, bytes, sizeof bytes) > 0) {
        }
        QCoreApplication::quit(); // every event loop, a dialog's too: the way out closing the window takes
    });
    g_wakeFd = fds[1];
    if (g_stop) // a signal that came before the pipe was there
        onStopSignal(SIGTERM);
}

} // namespace ts::app
