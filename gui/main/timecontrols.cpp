#include "gui/main/timecontrols.h"

#include "gui/session/session.h"
#include "gui/style/style.h"

#include <QButtonGroup>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

namespace ts::gui {

namespace {
constexpr double kSpeeds[] = {1, 10, 60, 600};
}

TimeControls::TimeControls(Session& session, QWidget* parent) : QWidget(parent), m_session(session)
{
    setObjectName(QStringLiteral("timeControls"));
    m_clock = new QLabel(this);
    m_clock->setObjectName(QStringLiteral("clock"));
    QFont big = m_clock->font();
    big.setPointSizeF(big.pointSizeF() * 1.5);
    big.setBold(true);
    m_clock->setFont(big);
    m_clock->setAccessibleName(tr("The time in the house"));

    m_pause = style::bigButton(tr("&Pause"), this);
    m_pause->setObjectName(QStringLiteral("pause"));
    m_pause->setCheckable(true);
    m_pause->setToolTip(tr("Stop the clock in the house (press again to go on)"));
    m_speeds = new QButtonGroup(this);
    // Two rows, so the controls fit beside the house on a 1366 px screen: the clock (whose width changes
    // with the weekday's name; it stretches, so what is right of it stays put) and "Go to" above, the
    // speeds below.
    auto* rows = new QVBoxLayout(this);
    rows->setContentsMargins(0, 0, 0, 0);
    auto* top = new QHBoxLayout;
    auto* row = new QHBoxLayout;
    rows->addLayout(top);
    rows->addLayout(row);
    top->addWidget(m_clock, 1);
    row->addWidget(m_pause);
    for (int i = 0; i < 4; ++i) {
        auto* b = style::bigButton(tr("%1×").arg(kSpeeds[i]), this);
        b->setObjectName(QStringLiteral("speed%1").arg(int(kSpeeds[i])));
        b->setCheckable(true);
        b->setToolTip(i == 0 ? tr("Real time")
                             : tr("Time in the house runs %1 times faster").arg(kSpeeds[i]));
        m_speeds->addButton(b, i);
        row->addWidget(b);
    }
    m_speeds->button(0)->setChecked(true);
    m_jumpTime = new QLineEdit(this);
    m_jumpTime->setObjectName(QStringLiteral("jumpTime"));
    m_jumpTime->setPlaceholderText(tr("e.g. 11:59"));
    m_jumpTime->setMinimumWidth(120);
    m_jumpTime->setMaximumWidth(150);
    m_jumpTime->setToolTip(tr("Type a time of day and press “Go to” to move the clock on to it"));
    m_jump = style::bigButton(tr("&Go to"), this);
    m_jump->setObjectName(QStringLiteral("jump"));
    m_jump->setToolTip(m_jumpTime->toolTip());
    row->addStretch(1);
    top->addWidget(m_jumpTime);
    top->addWidget(m_jump);

    connect(m_pause, &QPushButton::toggled, this, [this](bool on) { m_session.setPaused(on); });
    connect(m_speeds, &QButtonGroup::idClicked, this, [this](int id) { m_session.setSpeed(kSpeeds[id]); });
    connect(m_jump, &QPushButton::clicked, this, &TimeControls::jump);
    connect(m_jumpTime, &QLineEdit::returnPressed, this, &TimeControls::jump);
    connect(&session, &Session::advanced, this, &TimeControls::updateClock);
    connect(&session, &Session::speedChanged, this, &TimeControls::showSpeed);
    if (session.isRealHome()) { // the real house lives in real time: nothing here can change that
        const QString why = tr("This is the real house: its time is the real time");
        QList<QWidget*> fixed{m_pause, m_jumpTime, m_jump};
        for (QAbstractButton* b : m_speeds->buttons())
            if (b != m_speeds->button(0))
                fixed << b;
        for (QWidget* w : fixed) {
            w->setEnabled(false);
            w->setToolTip(why);
        }
    }
    updateClock();
}

void TimeControls::showSpeed()
{
    QSignalBlocker block(m_pause);
    m_pause->setChecked(m_session.isPaused());
    for (int i = 0; i < 4; ++i)
        if (kSpeeds[i] == m_session.speed())
            m_speeds->button(i)->setChecked(true);
    updateClock();
}

void TimeControls::updateClock()
{
    const QDateTime now = m_session.clock().dateTime();
    QString text =
        tr("%1 %2").arg(QLocale().dayName(now.date().dayOfWeek()), now.toString(QStringLiteral("HH:mm:ss")));
    if (m_session.isPaused())
        text += tr("  (paused)");
    m_clock->setText(text);
    m_clock->setToolTip(QLocale().toString(now.date(), QLocale::LongFormat));
}

bool TimeControls::jump()
{
    const QString text = m_jumpTime->text().trimmed();
    auto t = housetime::parseTimeOfDay(text);
    if (!t) {
        emit message(tr("“%1” is not a time on the clock. Type it like 11:59 or 5pm.").arg(text));
        return false;
    }
    m_session.jumpToTimeOfDay(*t);
    emit message(tr("The clock moved on to %1.").arg(housetime::format(m_session.clock().now())));
    return true;
}

} // namespace ts::gui
