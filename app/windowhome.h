#pragma once
// WindowHome: the window on a real home (`teachshow --mqtt ...`, docs/mqtt.md). It makes the session's
// sensor source, the MQTT home, from the drawn house when the session opens: with --robot sim the drawn
// Box2D robot acts (its commands still published), with --robot mqtt the real robot acts and the drawing
// follows its place sensor. The bridge's news (connected, lost, reconnected, malformed payloads) goes to
// the window's status line and to the log. The same code runs in the window and in its test.

#include "app/mqttoptions.h"
#include "gui/session/session.h"

#include <memory>

namespace ts::app {

class WindowHome
{
public:
    explicit WindowHome(MqttChoice choice) : m_choice(std::move(choice)) {}

    /// The session's options for this home; the home is made when the session opens.
    gui::SessionOptions sessionOptions(SensorStore& store);
    /// After the session opened: its news goes to `session`'s status line and the log, and the broker is
    /// connected to (in the background). A plain reason when it cannot start at all.
    Status start(gui::Session& session);
    /// The home, once the session opened it (null before).
    mqtt::MqttHome* home() { return m_home.get(); }

private:
    MqttChoice m_choice;
    std::unique_ptr<mqtt::MqttHome> m_home;
};

} // namespace ts::app
