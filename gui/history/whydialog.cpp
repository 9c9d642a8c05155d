#include "gui/history/whydialog.h"

#include "core/behaviour/explainer.h"
#include "gui/session/session.h"
#include "gui/style/style.h"

#include <QComboBox>
#include <QDateTimeEdit>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace ts::gui {

WhyDialog::WhyDialog(Session& session, QWidget* parent) : QDialog(parent), m_session(session)
{
    setObjectName(QStringLiteral("whyDialog"));
    setWindowTitle(tr("Why didn't it do it?"));
    resize(760, 520);

    m_behaviour = new QComboBox(this);
    m_behaviour->setObjectName(QStringLiteral("whyBehaviour"));
    m_time = new QDateTimeEdit(this);
    m_time->setObjectName(QStringLiteral("whyTime"));
    m_time->setCalendarPopup(true);
    m_time->setDisplayFormat(QStringLiteral("ddd d MMM yyyy  HH:mm:ss"));
    auto* form = new QFormLayout;
    form->addRow(tr("&Behaviour:"), m_behaviour);
    form->addRow(tr("&At:"), m_time);

    auto* listLabel = style::heading(tr("What it waits for, as it was then:"), this);
    m_checks = new QListWidget(this);
    m_checks->setObjectName(QStringLiteral("whyChecks"));
    m_checks->setWordWrap(true);
    m_checks->setAccessibleName(tr("Its conditions, met or not"));
    listLabel->setBuddy(m_checks);
    m_verdict = new QLabel(this);
    m_verdict->setObjectName(QStringLiteral("whyVerdict"));
    m_verdict->setWordWrap(true);
    m_verdict->setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
    QFont f = m_verdict->font();
    f.setBold(true);
    m_verdict->setFont(f);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    buttons->button(QDialogButtonBox::Close)->setText(tr("&Close"));
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* l = new QVBoxLayout(this);
    l->addLayout(form);
    l->addWidget(listLabel);
    l->addWidget(m_checks, 1);
    l->addWidget(m_verdict);
    l->addWidget(buttons);

    connect(m_behaviour, &QComboBox::currentIndexChanged, this, &WhyDialog::explain);
    connect(m_time, &QDateTimeEdit::dateTimeChanged, this, &WhyDialog::explain);
}

void WhyDialog::fillBehaviours()
{
    const int keep = m_behaviour->currentData().toInt();
    m_behaviour->blockSignals(true);
    m_behaviour->clear();
    if (auto list = m_session.behaviours().userBehaviours())
        for (const UserBehaviour& ub : *list)
            m_behaviour->addItem(ub.name, ub.id);
    const int i = m_behaviour->findData(keep);
    m_behaviour->setCurrentIndex(i >= 0 ? i : 0);
    m_behaviour->blockSignals(false);
}

void WhyDialog::ask(int userBehaviourId, Millis at)
{
    fillBehaviours();
    const int i = m_behaviour->findData(userBehaviourId);
    m_behaviour->blockSignals(true);
    m_time->blockSignals(true);
    if (i >= 0)
        m_behaviour->setCurrentIndex(i);
    m_time->setDateTime(housetime::toDateTime(at));
    m_behaviour->blockSignals(false);
    m_time->blockSignals(false);
    explain();
}

void WhyDialog::explain()
{
    m_checks->clear();
    const int id = m_behaviour->currentData().toInt();
    if (id <= 0) {
        m_verdict->setText(tr("I have not been taught anything yet, so there is nothing to explain."));
        return;
    }
    const Explainer explainer(m_session.behaviours(), m_session.sensors(), m_session.houseIndex());
    auto e = explainer.explain(id, housetime::fromDateTime(m_time->dateTime()));
    if (!e) {
        m_verdict->setText(e.error());
        return;
    }
    for (const ConditionCheck& c : e->checks) {
        auto* item = new QListWidgetItem((c.held ? tr("✓ yes: %1") : tr("✗ no: %1")).arg(c.text), m_checks);
        item->setForeground(c.held ? QColor(0x1b, 0x5e, 0x20) : QColor(0xa0, 0, 0));
        item->setData(Qt::UserRole, c.held);
        item->setData(Qt::AccessibleTextRole, (c.held ? tr("met: %1") : tr("not met: %1")).arg(c.text));
    }
    if (e->checks.isEmpty())
        new QListWidgetItem(tr("It waits for nothing: it may run at any time."), m_checks);
    m_verdict->setText(e->verdict);
}

} // namespace ts::gui
