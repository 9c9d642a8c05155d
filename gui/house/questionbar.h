#pragma once
// QuestionBar: the question on the robot's screen, with one button per answer, under the house. The
// person's choice goes to the robot (Robot::answer), which sets the answer's sensor. Hidden while the
// robot asks nothing. Buttons are reachable with Tab and with Alt+1, Alt+2 ...

#include <QList>
#include <QString>
#include <QWidget>

class QLabel;
class QPushButton;
class QHBoxLayout;

namespace ts::gui {

class Session;

class QuestionBar : public QWidget
{
    Q_OBJECT
public:
    explicit QuestionBar(Session& session, QWidget* parent = nullptr);

    /// Shows the robot's question now (called as the house moves on).
    void refresh();

signals:
    void message(const QString& text);

private:
    Session& m_session;
    QLabel* m_question;
    QHBoxLayout* m_buttons;
    QList<QPushButton*> m_answers;
    QString m_shown; ///< the question and answers the buttons are for
};

} // namespace ts::gui
