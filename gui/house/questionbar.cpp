#include "gui/house/questionbar.h"

#include "gui/session/session.h"
#include "sim/simworld.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace ts::gui {

QuestionBar::QuestionBar(Session& session, QWidget* parent) : QWidget(parent), m_session(session)
{
    setObjectName(QStringLiteral("questionBar"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_question = new QLabel(this);
    m_question->setObjectName(QStringLiteral("question"));
    m_question->setWordWrap(true);
    m_question->setTextFormat(Qt::PlainText);
    m_buttons = new QHBoxLayout;
    layout->addWidget(m_question);
    layout->addLayout(m_buttons);
    connect(&session, &Session::advanced, this, &QuestionBar::refresh);
    setVisible(false); // until the robot asks something
    refresh();
}

void QuestionBar::refresh()
{
    const std::optional<RobotQuestion> q = m_session.world().simRobot().question();
    QString key;
    if (q) {
        key = q->text;
        for (const RobotQuestion::Answer& a : q->answers)
            key += QLatin1Char('\n') + a.text;
    }
    if (key == m_shown)
        return;
    m_shown = key;
    qDeleteAll(m_answers);
    m_answers.clear();
    setVisible(q.has_value());
    if (!q)
        return;
    // The question and answers are the behaviour's own words: shown as they were written.
    // Without a question: the standing choices on the robot's screen (the original's tablet buttons).
    m_question->setText(q->text.isEmpty() ? tr("The robot's screen offers:")
                                          : tr("The robot asks: %1").arg(q->text));
    for (int i = 0; i < q->answers.size(); ++i) {
        auto* b = new QPushButton(QStringLiteral("&%1  %2").arg(i + 1).arg(q->answers.at(i).text), this);
        b->setObjectName(QStringLiteral("answer%1").arg(i + 1));
        b->setToolTip(tr("Answer the robot: “%1” (Alt+%2)").arg(q->answers.at(i).text).arg(i + 1));
        m_buttons->addWidget(b);
        b->show(); // at once, not when the layout gets round to it: the person may answer straight away
        m_answers << b;
        connect(b, &QPushButton::clicked, this, [this, i] {
            if (Status s = m_session.world().simRobot().answer(i + 1); !s)
                emit message(s.error());
            refresh();
        });
    }
}

} // namespace ts::gui
