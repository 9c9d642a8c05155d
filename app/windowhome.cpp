#include "app/windowhome.h"

namespace ts::app {

gui::SessionOptions WindowHome::sessionOptions(SensorStore& store)
{
    gui::SessionOptions o;
    o.sim.simulateRobot = m_choice.robot == mqtt::MqttHome::RobotKind::Simulated;
    o.runtime.resume = false; // a real home's time is the wall clock's
    o.realHome = [this, &store](sim::SimWorld& drawn) -> Result<gui::RealHomeParts> {
        auto step = [&drawn](Millis dt) { drawn.step(dt); };
        if (m_choice.robot == mqtt::MqttHome::RobotKind::Simulated) {
            m_home = std::make_unique<mqtt::MqttHome>(m_choice.settings, store, drawn.house(), drawn.robot(),
                                                      step);
        } else {
            m_home = std::make_unique<mqtt::MqttHome>(m_choice.settings, store, drawn.house(),
                                                      mqtt::MqttHome::RobotKind::Mqtt);
            m_home->world().setUpdate(step); // the drawing still moves (its things follow their sensors)
        }
        return gui::RealHomeParts{&m_home->world(), &m_home->carers()};
    };
    return o;
}

Status WindowHome::start(gui::Session& session)
{
    if (!m_home)
        return fail(QStringLiteral("the real house was not opened"));
    QObject::connect(&m_home->bridge(), &mqtt::MqttBridge::logLine, &session,
                     [&session](const QString& line) {
                         qInfo("%s", qPrintable(line));
                         session.tell(line);
                     });
    return m_home->start();
}

} // namespace ts::app
