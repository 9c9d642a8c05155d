#pragma once
// RobotVoice: speaks aloud what the robot says, when the computer can (Qt TextToSpeech, e.g. the
// daemon-free flite engine). It listens to the robot's speaking sensor (sensorid::kRobotSpeaking):
// when it turns on, the sensor's text is spoken exactly as the person typed it. Without a voice
// (no engine, no sound device) the words still show in the house's speech bubble; `unavailable` is
// emitted once with a plain sentence, and nothing else changes. Muting stops speech at once.

#include "core/store/sensorstore.h"

#include <QObject>
#include <QString>
#include <memory>

class QTextToSpeech;

namespace ts::gui {

class RobotVoice : public QObject
{
    Q_OBJECT
public:
    /// `engine`: empty for the system's default engine; "none" for no voice at all.
    explicit RobotVoice(const SensorStore& store, const QString& engine = {}, QObject* parent = nullptr);
    ~RobotVoice() override;

    void setMuted(bool muted);
    bool isMuted() const { return m_muted; }
    /// False once it is known that nothing can be spoken on this computer.
    bool isAvailable() const { return m_available; }
    /// The last text handed to the voice (for tests and the history).
    const QString& lastSpoken() const { return m_lastSpoken; }

    /// Speaks now (used by the sensor listener; public for "say it again" buttons).
    void say(const QString& text);

signals:
    void unavailable(const QString& reason);
    void spoken(const QString& text);

private:
    void markUnavailable(const QString& why);

    const SensorStore& m_store;
    std::unique_ptr<QTextToSpeech> m_tts;
    bool m_muted = false;
    bool m_available = true;
    bool m_told = false;
    QString m_lastSpoken;
};

} // namespace ts::gui
