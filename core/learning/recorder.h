#pragma once
// Recorder: "Show me" recordings (paper III-C2). The person names what they are doing, starts, may
// start a nested sub-activity (up to three levels), and finishes each level. While recording, the
// input sensor vector (the house's sensors and where the person is; not the robot's own sensors, not
// semantic or activity sensors) is stored once per second of house time and at every change, with
// every label active at that moment. "Record what I am NOT doing" stores unlabelled samples: the
// negative examples every activity is told apart from.
//
// Driven by the app: call onTick(now) every tick and onSensorChanged(id) from SensorStore's signal.
// Refusals (a fourth level, a name in use elsewhere, finishing an empty recording) change nothing.

#include "core/learning/activitystore.h"

#include <QHash>

namespace ts::learn {

struct Recording
{
    int id = 0;
    QString name;
    bool negative = false;
    Millis startedAt = 0;
    Millis endedAt = 0; ///< 0 while recording
    int samples = 0;
};

class Recorder
{
public:
    explicit Recorder(ActivityStore& activities);

    /// Starts recording `label` (created as a new top-level activity when it does not exist yet).
    Result<int> start(const QString& label);
    /// Starts a negative recording: what the person is NOT doing.
    Result<int> startNegative();
    /// Starts a sub-activity inside the innermost label being recorded.
    Status nest(const QString& label);
    /// Ends the innermost level; ending the last one ends the recording. A recording with no samples
    /// is refused and undone (with any activity it created).
    Status finishLevel();
    /// Ends every level at once.
    Status finishAll();

    bool isRecording() const { return m_recording != 0; }
    int currentRecording() const { return m_recording; }
    /// Activity ids being recorded, outermost first (empty for a negative recording).
    const QList<int>& labels() const { return m_labels; }
    int samplesTaken() const { return m_samples; }

    void onTick(Millis now);
    void onSensorChanged(int sensorId);

    QList<Recording> recordings() const;
    Status rename(int recordingId, const QString& name);
    Status remove(int recordingId);

    /// Is this sensor part of the vector Show Me learns from?
    static bool isInput(const SensorState& s);
    /// The current input vector as stored in the samples table (JSON: sensor id -> value).
    static QByteArray encodeVector(const SensorStore& store);
    static QHash<int, double> decodeVector(const QByteArray& blob);

private:
    Status sample(Millis at);
    Result<int> begin(const QString& name, bool negative);
    void undoEmpty();

    ActivityStore& m_activities;
    int m_recording = 0;
    QList<int> m_labels;
    QList<int> m_created; ///< activities this recording created (undone if it stays empty)
    int m_samples = 0;
    Millis m_lastSample = -1;
};

} // namespace ts::learn
