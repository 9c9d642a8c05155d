#pragma once
// ActionHistory: the robot's episodic memory (the action_history table): every start, stop,
// pre-emption, completion, action and failure, with the reason (the conditions that held).

#include "util/result.h"
#include "util/timeutil.h"

#include <QList>
#include <QObject>
#include <QString>

namespace ts {

class Database;

struct HistoryEntry
{
    enum class Event { Started, Stopped, Preempted, Completed, Action, Failed };
    Millis at = 0;
    int behaviourId = 0;
    QString behaviourName;
    int userBehaviourId = 0;
    Event event = Event::Action;
    QString detail; ///< the action's text, or what happened
    QString reason; ///< why: the conditions that held, or why it failed
};

QString historyEventName(HistoryEntry::Event e);

class ActionHistory : public QObject
{
    Q_OBJECT
public:
    explicit ActionHistory(Database& db, QObject* parent = nullptr);

    Status record(const HistoryEntry& entry);
    /// Entries in [from, to), oldest first.
    Result<QList<HistoryEntry>> between(Millis from, Millis to) const;

signals:
    void recorded(const ts::HistoryEntry& entry);

private:
    Database& m_db;
};

} // namespace ts
