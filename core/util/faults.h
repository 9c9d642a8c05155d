#pragma once
// Faults: failures of writes nobody waits for. A tick's history line, a sensor set by the robot's driver
// or an appliance, the memory reloaded after a rollback: their callers cannot hand a Status to anyone, so
// instead of `(void)`-dropping it they report it here. The first report of a given place and message is
// logged (category "ts.faults") and passed to every listener (the window's status line, the headless
// commands' stderr); repeats of the same message are only counted, so a full disk is said once, not
// every 500 ms. Thread-safe.

#include "core/util/result.h"

#include <QString>
#include <QStringList>
#include <functional>

namespace ts::faults {

/// Reports that `what` failed with `message` ("writing the history: disk is full").
void report(const QString& what, const QString& message);

/// Reports `result`'s failure, if it failed; returns whether it succeeded.
template <typename T> bool check(const QString& what, const Result<T>& result)
{
    if (!result.ok())
        report(what, result.error());
    return result.ok();
}

/// The sentences reported so far (each once), oldest first.
QStringList reported();
/// How many reports arrived, repeats included.
int count();

/// Called with each new sentence (not with repeats), from the reporting thread.
using Listener = std::function<void(const QString& sentence)>;
/// Returns a handle for removeListener.
int addListener(Listener listener);
void removeListener(int handle);

/// Forgets what was reported (tests; a new session).
void reset();

} // namespace ts::faults
