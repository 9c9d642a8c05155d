#pragma once
// RobotSignals: the parts of a robot that signal to people rather than move it: the light's colour,
// torso gestures and questions on its screen (the original Care-O-bot's `light`, `torso` and `GUI`
// commands). The scripted and the simulated robot both keep one, so the two behave alike.
//
// Guarantees: a light command is done at once; a gesture takes a fixed time (kGestureTime) and a new
// one replaces a running one; a question stays on the screen until the person answers it, another
// question replaces it, or it is cancelled. Answering sets the chosen answer's sensor to 1 and the
// question's "asking" sensor to 0 (it is 1 while the question shows). A face is shown at once. A standing
// choice (the original's tablet "action possibilities") stays on the screen until taken away; choosing it
// sets its sensor to 1; while a question shows, the question is what the person answers. All time comes
// from the Clock.

#include "core/robot/robot.h"

#include <QHash>

namespace ts {

class Clock;
class SensorStore;

class RobotSignals
{
public:
    static constexpr Millis kGestureTime = 2000;

    RobotSignals(SensorStore* sensors, const Clock& clock) : m_sensors(sensors), m_clock(clock) {}

    /// Where answers and the "asking" sensor go (none: they are not reported).
    void setSensors(SensorStore* sensors) { m_sensors = sensors; }
    /// Whether this command kind is one of these parts'.
    static bool handles(RobotCommand::Kind kind);
    /// Starts a light, gesture or question command under the robot's id for it.
    void start(quint64 id, const RobotCommand& command);
    /// Whether the id is one of the commands started here.
    bool knows(quint64 id) const { return m_status.contains(id); }
    CommandStatus status(quint64 id) const;
    void cancel(quint64 id);
    void cancelAll();
    /// Finishes a gesture whose time has come.
    void update();
    /// When update() will next finish something (a gesture's end; kNever: nothing runs by time).
    Millis nextChange() const { return m_gestureId ? m_gestureStart + kGestureTime : kNever; }

    std::optional<RobotQuestion> question() const;
    Status answer(int choice);

    /// The light's colour now ("white" until told otherwise).
    QString light() const { return m_light; }
    /// The face on the screen now ("basic" until told otherwise).
    QString face() const { return m_face; }
    /// The standing choices on the screen, in the order they were offered.
    const QList<RobotQuestion::Answer>& offers() const { return m_offers; }
    /// The gesture in progress (Home when none) and how far it is, 0 to 1.
    Gesture gesture() const { return m_gestureId ? m_gesture : Gesture::Home; }
    double gestureProgress() const;
    /// The posture the last gesture left (LookDown and LeanBack stay; the others end upright).
    Gesture posture() const { return m_posture; }

private:
    void finish(quint64 id, CommandStatus::State state, const QString& reason = {});
    void setSensor(int id, double value);

    SensorStore* m_sensors;
    const Clock& m_clock;
    QHash<quint64, CommandStatus> m_status;
    QString m_light = QStringLiteral("white");
    QString m_face = QStringLiteral("basic");
    QList<RobotQuestion::Answer> m_offers;
    quint64 m_gestureId = 0;
    Gesture m_gesture = Gesture::Home;
    Gesture m_posture = Gesture::Home;
    Millis m_gestureStart = 0;
    quint64 m_questionId = 0;
    RobotQuestion m_question;
};

} // namespace ts
