#pragma once
// ShowMe: the Show Me machinery behind the panel, wired to the running session. It owns the recorder
// and the trainer; the activities and the live recogniser are the house runtime's (core/runtime), which
// sets the activity sensors every tick before the behaviours are evaluated, so "when I am Preparing
// food" works at once, in the window as in `teachshow simulate`. Every tick the recorder samples
// (while recording), just before the recogniser; every sensor change is sampled too.
//
// Learning runs core's synchronous trainer on the window's thread, handing the event loop a turn at
// every progress report, so the window stays alive and "Stop learning" works. The house is paused
// meanwhile (nothing else writes to the database during a run), and resumes as it was.

#include "core/learning/activitymodel.h"
#include "core/learning/recogniser.h"
#include "core/learning/recorder.h"
#include "core/learning/selfcheck.h"

#include <QObject>
#include <atomic>
#include <memory>
#include <optional>

namespace ts::gui {

class Session;

class ShowMe : public QObject
{
    Q_OBJECT
public:
    explicit ShowMe(Session& session, QObject* parent = nullptr);
    ~ShowMe() override;

    Session& session() { return m_session; }
    learn::ActivityStore& activities() { return m_activities; }
    learn::Recorder& recorder() { return *m_recorder; }
    learn::Recogniser& recogniser() { return m_recogniser; }

    /// Activities with at least one recorded moment (the ones there is something to learn for).
    QList<learn::Activity> recordedActivities() const;
    /// Learns every recorded activity and uses the models at once, then checks them leaving one
    /// recording out (learn::selfCheck). The message says what was learnt, or why nothing could be
    /// (nothing recorded, nothing to tell it apart from, cancelled).
    Status learnAll();
    /// How well each learnt activity was recognised in the last check, in plain words of the current
    /// language (one line each); empty before the first learning of this session or when the check
    /// was stopped.
    QStringList selfCheckWords() const;
    const std::optional<learn::SelfCheckResult>& selfCheck() const { return m_check; }
    bool isLearning() const { return m_learning; }
    /// Asks a running learnAll() to stop (it then fails with a plain message and keeps older models).
    void cancelLearning() { m_cancel.store(true); }

    /// Forgets an activity, its sub-activities, their recorded labels and what was learnt.
    Status forget(int activityId);
    /// When was each activity of the current recording started (outermost first).
    const QList<Millis>& levelStarts() const { return m_levelStarts; }

    // The recorder's actions, with the start time of each level kept for the panel.
    Result<int> start(const QString& label);
    Result<int> startNegative();
    Status nest(const QString& label);
    Status finishLevel();

signals:
    /// Recordings or activities were added, renamed or removed.
    void recordingsChanged();
    /// A recording level started or ended.
    void recordingStateChanged();
    /// Learning progress, 0..1, with what is being learnt now.
    void learningProgress(double done, const QString& activity);
    void learningFinished(bool ok, const QString& message);
    /// The recogniser has classified the live house (every tick).
    void recognised();

private:
    Session& m_session;
    learn::ActivityStore& m_activities;
    std::unique_ptr<learn::Recorder> m_recorder;
    learn::Recogniser& m_recogniser;
    QList<Millis> m_levelStarts;
    std::optional<learn::SelfCheckResult> m_check;
    bool m_learning = false;
    std::atomic<bool> m_cancel{false};
};

} // namespace ts::gui
