#pragma once
// ActionHistory: the robot's episodic memory (the action_history table): every start, stop,
// pre-emption, completion, action and failure, with the reason (the conditions that held), and for
// starts, actions and failures a small picture of the house at that moment (history_pictures).
//
// Core draws nothing: whoever can draw the house (the window's session) sets a picture provider.
// Pictures are bounded: at most maxPictures() are kept (the newest); thinPictures() removes older ones.

#include "core/util/result.h"
#include "core/util/timeutil.h"

#include <QByteArray>
#include <QList>
#include <QObject>
#include <QString>
#include <functional>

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
    qint64 id = 0;  ///< the row's id once recorded (0 before)
    bool hasPicture = false;
};

QString historyEventName(HistoryEntry::Event e);

class ActionHistory : public QObject
{
    Q_OBJECT
public:
    /// Makes a PNG of the house now; an empty array when there is nothing to show.
    using PictureProvider = std::function<QByteArray()>;
    static constexpr int kDefaultMaxPictures = 1000;

    explicit ActionHistory(Database& db, QObject* parent = nullptr);

    /// Records the entry (and a picture, for starts, actions and failures, when there is a provider).
    Status record(const HistoryEntry& entry);
    /// Entries in [from, to), oldest first.
    Result<QList<HistoryEntry>> between(Millis from, Millis to) const;

    void setPictureProvider(PictureProvider provider) { m_provider = std::move(provider); }
    static bool wantsPicture(HistoryEntry::Event e);
    /// The picture of entry `historyId` (PNG), empty when none was taken.
    Result<QByteArray> picture(qint64 historyId) const;
    /// Removes the pictures of entries before `before` (the entries stay); returns how many.
    Result<qint64> thinPictures(Millis before);
    int maxPictures() const { return m_maxPictures; }
    /// At most n pictures are kept, the newest (n >= 1).
    void setMaxPictures(int n);
    qint64 pictureCount() const;

signals:
    void recorded(const ts::HistoryEntry& entry);

private:
    void keepPicture(HistoryEntry& e);
    Status capPictures();

    Database& m_db;
    PictureProvider m_provider;
    int m_maxPictures = kDefaultMaxPictures;
    int m_sinceCap = 0;
    Millis m_lastPictureAt = -1; // several entries at one moment share one drawing
    QByteArray m_lastPicture;
};

} // namespace ts
