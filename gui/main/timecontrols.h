#pragma once
// TimeControls: the big clock and the buttons that run house time: pause, 1x, 10x, 60x, 600x, and
// "go to" a time of day (the next time the clock shows it). They drive the Session.

#include <QWidget>

class QButtonGroup;
class QLabel;
class QLineEdit;
class QPushButton;

namespace ts::gui {

class Session;

class TimeControls : public QWidget
{
    Q_OBJECT
public:
    explicit TimeControls(Session& session, QWidget* parent = nullptr);

    void updateClock();
    /// Jumps to the time typed in the box; false with a message when it is not a time.
    bool jump();

signals:
    void message(const QString& text);

private:
    void showSpeed();

    Session& m_session;
    QLabel* m_clock;
    QPushButton* m_pause;
    QButtonGroup* m_speeds;
    QLineEdit* m_jumpTime;
    QPushButton* m_jump;
};

} // namespace ts::gui
