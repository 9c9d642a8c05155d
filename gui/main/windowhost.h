#pragma once
// WindowHost: keeps the program's window, and rebuilds it when the language changes. The session (the
// house, the robot, the clock, the behaviours) and Show Me (a recording in progress, the models) live
// outside the window, so a rebuilt window carries on where the old one was: the same panel in front,
// the same size and place, speech muted or not, the technical view open or not. Teach Me is a window of
// the main window, so the language can only be changed while Teach Me is closed (the menu says so).

#include <QObject>
#include <QPointer>
#include <QString>

namespace ts::gui {

class Language;
class MainWindow;
class Session;
class ShowMe;

class WindowHost : public QObject
{
    Q_OBJECT
public:
    WindowHost(Session& session, ShowMe& showMe, Language& language, const QString& voice = {},
               QObject* parent = nullptr);
    ~WindowHost() override;

    /// Builds (the first time) and shows the window.
    void show();
    MainWindow* window() const { return m_window; }

signals:
    /// A new window replaced the old one (after a change of language).
    void rebuilt(ts::gui::MainWindow* window);

private:
    void build();
    void rebuild();

    Session& m_session;
    ShowMe& m_showMe;
    Language& m_language;
    QString m_voice;
    QPointer<MainWindow> m_window;
};

} // namespace ts::gui
