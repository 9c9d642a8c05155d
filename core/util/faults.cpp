#include "core/util/faults.h"

#include <QLoggingCategory>
#include <QMap>
#include <QMutex>
#include <QMutexLocker>
#include <QSet>

namespace ts::faults {

namespace {

Q_LOGGING_CATEGORY(lcFaults, "ts.faults")

struct State
{
    QMutex mutex;
    QSet<QString> seen;
    QStringList sentences;
    int count = 0;
    int nextHandle = 1;
    QMap<int, Listener> listeners;
};

State& state()
{
    static State s;
    return s;
}

} // namespace

void report(const QString& what, const QString& message)
{
    const QString sentence = what.isEmpty() ? message : QStringLiteral("%1: %2").arg(what, message);
    QList<Listener> toCall;
    {
        State& s = state();
        QMutexLocker lock(&s.mutex);
        ++s.count;
        if (s.seen.contains(sentence))
            return;
        s.seen.insert(sentence);
        s.sentences << sentence;
        toCall = s.listeners.values();
    }
    qCWarning(lcFaults).noquote() << sentence;
    for (const Listener& l : toCall)
        l(sentence);
}

QStringList reported()
{
    State& s = state();
    QMutexLocker lock(&s.mutex);
    return s.sentences;
}

int count()
{
    State& s = state();
    QMutexLocker lock(&s.mutex);
    return s.count;
}

int addListener(Listener listener)
{
    State& s = state();
    QMutexLocker lock(&s.mutex);
    const int handle = s.nextHandle++;
    s.listeners.insert(handle, std::move(listener));
    return handle;
}

void removeListener(int handle)
{
    State& s = state();
    QMutexLocker lock(&s.mutex);
    s.listeners.remove(handle);
}

void reset()
{
    State& s = state();
    QMutexLocker lock(&s.mutex);
    s.seen.clear();
    s.sentences.clear();
    s.count = 0;
}

} // namespace ts::faults
