#pragma once
// The stop signals a program gets from outside: SIGTERM (a service manager stopping `teachshow run`, a
// desktop logging out or shutting down while the window is open) and SIGINT (Ctrl+C in a terminal). Caught,
// they end the program the way its own way out does, so the house time is saved and the database's lock file
// removed; uncaught, the process died on the spot and the next start had to take the lock over as stale.
//
// catchStopSignals() installs the handlers (call it before the database is opened); stopRequested() says
// whether one came (`run` polls it between steps, and a signal cuts its sleep short); quitOnStopSignal()
// makes a signal quit the application's event loops (the window), through a pipe the handler writes one
// byte to, since a signal handler may call nothing else.

class QCoreApplication;

namespace ts::app {

/// `cutSleep`: a signal ends a blocking call at once (EINTR), as `run`'s sleep between steps needs; the
/// window passes false, so no library's read or write in progress is cut short by it.
void catchStopSignals(bool cutSleep = true);
bool stopRequested();
void quitOnStopSignal(QCoreApplication& app);

} // namespace ts::app
