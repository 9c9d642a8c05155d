#include "gui/main/settingsdialog.h"

#include "gui/session/session.h"
#include "gui/style/style.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace ts::gui {

namespace {

QString periodText(Millis keep)
{
    if (keep == 0)
        return SettingsDialog::tr("forever");
    if (keep == 365 * kDay)
        return SettingsDialog::tr("1 year");
    return SettingsDialog::tr("%n days", nullptr, int(keep / kDay));
}

} // namespace

SettingsDialog::SettingsDialog(Session& session, QWidget* parent) : QDialog(parent), m_session(session)
{
    setObjectName(QStringLiteral("settingsDialog"));
    setWindowTitle(tr("Settings"));
    auto* l = new QVBoxLayout(this);
    m_keep = new QComboBox(this);
    m_keep->setObjectName(QStringLiteral("keepLog"));
    for (Millis keep : LogRetention::choices())
        m_keep->addItem(periodText(keep), qlonglong(keep));
    m_keep->setCurrentIndex(m_keep->findData(qlonglong(session.retention().period())));
    m_keep->setToolTip(tr("Older changes of the sensors are thinned out to save room"));
    auto* form = new QFormLayout;
    form->addRow(tr("&Keep the detailed sensor log for:"), m_keep);
    l->addLayout(form);
    l->addWidget(
        style::note(tr("What you taught me, what you showed me and what I learnt are always kept."), this));
    m_problem = new QLabel(this);
    m_problem->setObjectName(QStringLiteral("problem"));
    m_problem->setTextFormat(Qt::PlainText);
    m_problem->setWordWrap(true);
    m_problem->hide();
    l->addWidget(m_problem);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->setObjectName(QStringLiteral("buttons"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    l->addWidget(buttons);
    m_keep->setFocus();
}

qint64 SettingsDialog::chosenPeriod() const
{
    return m_keep->currentData().toLongLong();
}

void SettingsDialog::accept()
{
    if (Status s = m_session.retention().setPeriod(chosenPeriod()); !s) {
        style::showProblem(m_problem, tr("The choice could not be saved: %1").arg(s.error()));
        return;
    }
    QDialog::accept();
}

} // namespace ts::gui
