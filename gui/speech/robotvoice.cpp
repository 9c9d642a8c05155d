#include "gui/speech/robotvoice.h"

#include <QTextToSpeech>

namespace ts::gui {

RobotVoice::RobotVoice(const SensorStore& store, const QString& engine, QObject* parent)
    : QObject(parent), m_store(store)
{
    if (engine == QLatin1String("none") || QTextToSpeech::availableEngines().isEmpty()) {
        m_available = false;
    } else {
        m_tts =
            engine.isEmpty() ? std::make_unique<QTextToSpeech>() : std::make_unique<QTextToSpeech>(engine);
        connect(m_tts.get(), &QTextToSpeech::stateChanged, this, [this](QTextToSpeech::State state) {
            if (state == QTextToSpeech::Error)
                markUnavailable(m_tts->errorString());
        });
        if (m_tts->state() == QTextToSpeech::Error)
            m_available = false;
    }
    connect(&m_store, &SensorStore::sensorChanged, this, [this](int id, double value) {
        if (id != sensorid::kRobotSpeaking || value == 0)
            return;
        if (const SensorState* s = m_store.find(id))
            say(s->text);
    });
}

RobotVoice::~RobotVoice() = default;

void RobotVoice::setMuted(bool muted)
{
    m_muted = muted;
    if (muted && m_tts)
        m_tts->stop();
}

void RobotVoice::say(const QString& text)
{
    if (text.trimmed().isEmpty())
        return;
    m_lastSpoken = text;
    if (m_muted)
        return;
    if (!m_available || !m_tts) {
        markUnavailable({});
        return;
    }
    m_tts->say(text);
    emit spoken(text);
}

void RobotVoice::markUnavailable(const QString& why)
{
    m_available = false;
    if (m_told)
        return;
    m_told = true;
    Q_UNUSED(why) // the engine's own words are technical; the person gets one plain sentence
    emit unavailable(
        tr("The robot's voice cannot be heard on this computer, so its words are shown in a speech "
           "bubble in the house instead."));
}

} // namespace ts::gui
