#include "core/robot/robotsignals.h"

#include "core/clock/clock.h"
#include "core/store/sensorstore.h"
#include "core/util/faults.h"
#include "core/util/words.h"

#include <algorithm>

namespace ts {

Status Robot::answer(int)
{
    return fail(words::Simulation::tr("This robot cannot ask questions."));
}

QString gestureName(Gesture g)
{
    switch (g) {
    case Gesture::Home:
        return QStringLiteral("home");
    case Gesture::LookDown:
        return QStringLiteral("look_down");
    case Gesture::LeanBack:
        return QStringLiteral("lean_back");
    case Gesture::Nod:
        return QStringLiteral("nod");
    case Gesture::Shake:
        return QStringLiteral("shake");
    }
    return QStringLiteral("home");
}

std::optional<Gesture> gestureFromName(const QString& name)
{
    for (Gesture g : {Gesture::Home, Gesture::LookDown, Gesture::LeanBack, Gesture::Nod, Gesture::Shake})
        if (gestureName(g) == name)
            return g;
    return std::nullopt;
}

const QStringList& lightColours()
{
    static const QStringList colours{QStringLiteral("white"), QStringLiteral("yellow"),
                                     QStringLiteral("red"),   QStringLiteral("green"),
                                     QStringLiteral("blue"),  QStringLiteral("off")};
    return colours;
}

const QStringList& faceNames()
{
    static const QStringList faces{QStringLiteral("basic"), QStringLiteral("happy"), QStringLiteral("sad"),
                                   QStringLiteral("surprised")};
    return faces;
}

bool RobotSignals::handles(RobotCommand::Kind kind)
{
    return kind == RobotCommand::Kind::Light || kind == RobotCommand::Kind::Gesture ||
           kind == RobotCommand::Kind::Ask || kind == RobotCommand::Kind::Face ||
           kind == RobotCommand::Kind::Offer;
}

void RobotSignals::setSensor(int id, double value)
{
    if (m_sensors && id > 0 && m_sensors->contains(id))
        faults::check(words::Store::tr("saving sensor %1").arg(id), m_sensors->set(id, value));
}

void RobotSignals::start(quint64 id, const RobotCommand& command)
{
    m_status.insert(id, {CommandStatus::State::Running, {}});
    switch (command.kind) {
    case RobotCommand::Kind::Light:
        m_light = command.text;
        finish(id, CommandStatus::State::Succeeded);
        break;
    case RobotCommand::Kind::Gesture:
        if (m_gestureId)
            finish(m_gestureId, CommandStatus::State::Cancelled,
                   words::Simulation::tr("The robot started another movement."));
        m_gestureId = id;
        m_gesture = command.gesture;
        m_gestureStart = m_clock.now();
        break;
    case RobotCommand::Kind::Ask:
        if (m_questionId)
            finish(m_questionId, CommandStatus::State::Cancelled,
                   words::Simulation::tr("The robot asked something else."));
        m_questionId = id;
        m_question = command.question;
        setSensor(m_question.askingSensor, 1);
        break;
    case RobotCommand::Kind::Face:
        m_face = command.text;
        finish(id, CommandStatus::State::Succeeded);
        break;
    case RobotCommand::Kind::Offer: {
        const RobotQuestion::Answer choice = command.question.answers.value(0);
        const auto same = [&](const RobotQuestion::Answer& a) {
            return a.sensor == choice.sensor && a.text == choice.text;
        };
        m_offers.erase(std::remove_if(m_offers.begin(), m_offers.end(), same), m_offers.end());
        if (command.raise)
            m_offers.append(choice);
        finish(id, CommandStatus::State::Succeeded);
        break;
    }
    default:
        finish(id, CommandStatus::State::Failed, words::Simulation::tr("This is not a signal."));
    }
}

CommandStatus RobotSignals::status(quint64 id) const
{
    return m_status.value(id, {CommandStatus::State::Unknown, QStringLiteral("no such command")});
}

void RobotSignals::finish(quint64 id, CommandStatus::State state, const QString& reason)
{
    auto it = m_status.find(id);
    if (it == m_status.end() || it->finished())
        return;
    *it = {state, reason};
    if (id == m_gestureId) {
        m_gestureId = 0;
        m_posture =
            (m_gesture == Gesture::LookDown || m_gesture == Gesture::LeanBack) ? m_gesture : Gesture::Home;
    }
    if (id == m_questionId) {
        m_questionId = 0;
        setSensor(m_question.askingSensor, 0);
        m_question = {};
    }
    // Forget finished commands beyond a few hundred, so a long run does not grow.
    if (m_status.size() > 512)
        for (auto i = m_status.begin(); i != m_status.end();)
            i = i->finished() && i.key() + 256 < id ? m_status.erase(i) : std::next(i);
}

void RobotSignals::cancel(quint64 id)
{
    finish(id, CommandStatus::State::Cancelled);
}

void RobotSignals::cancelAll()
{
    for (quint64 id : {m_gestureId, m_questionId})
        if (id)
            finish(id, CommandStatus::State::Cancelled);
}

void RobotSignals::update()
{
    if (m_gestureId && m_clock.now() - m_gestureStart >= kGestureTime)
        finish(m_gestureId, CommandStatus::State::Succeeded);
}

double RobotSignals::gestureProgress() const
{
    if (!m_gestureId)
        return 0;
    return std::clamp(double(m_clock.now() - m_gestureStart) / double(kGestureTime), 0.0, 1.0);
}

std::optional<RobotQuestion> RobotSignals::question() const
{
    if (m_questionId)
        return m_question;
    if (!m_offers.isEmpty())
        return RobotQuestion{{}, m_offers, 0};
    return std::nullopt;
}

Status RobotSignals::answer(int choice)
{
    if (!m_questionId && !m_offers.isEmpty()) {
        if (choice < 1 || choice > m_offers.size())
            return fail(words::Simulation::tr("There is no answer %1: the robot offers %2.")
                            .arg(choice)
                            .arg(m_offers.size()));
        setSensor(m_offers.at(choice - 1).sensor, 1); // it stays offered until a behaviour takes it away
        return {};
    }
    if (!m_questionId)
        return fail(words::Simulation::tr("The robot is not asking anything."));
    if (choice < 1 || choice > m_question.answers.size())
        return fail(words::Simulation::tr("There is no answer %1: the robot offers %2.")
                        .arg(choice)
                        .arg(m_question.answers.size()));
    // The answer first, then the question goes: behaviours see the choice when "asking" turns 0.
    setSensor(m_question.answers.at(choice - 1).sensor, 1);
    finish(m_questionId, CommandStatus::State::Succeeded);
    return {};
}

} // namespace ts
