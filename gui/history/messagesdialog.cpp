#include "gui/history/messagesdialog.h"

#include "gui/models/outboxmodel.h"
#include "gui/session/session.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

namespace ts::gui {

MessagesDialog::MessagesDialog(Session& session, QWidget* parent) : QDialog(parent)
{
    setObjectName(QStringLiteral("messagesDialog"));
    setWindowTitle(tr("Messages to carers"));
    resize(820, 420);
    m_model = new OutboxModel(session.outbox(), &session.scheduler(), this);

    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("messagesSummary"));
    m_summary->setTextFormat(Qt::PlainText);
    m_summary->setWordWrap(true);
    m_table = new QTableView(this);
    m_table->setObjectName(QStringLiteral("messagesTable"));
    m_table->setModel(m_model);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setWordWrap(true);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->horizontalHeader()->setSectionResizeMode(OutboxModel::Message, QHeaderView::Stretch);
    m_table->setAccessibleName(tr("Messages to carers, newest first"));
    m_summary->setBuddy(m_table);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* l = new QVBoxLayout(this);
    l->addWidget(m_summary);
    l->addWidget(m_table, 1);
    l->addWidget(buttons);
    connect(m_model, &QAbstractItemModel::modelReset, this, &MessagesDialog::updateSummary);
    updateSummary();
    m_table->setFocus();
}

void MessagesDialog::updateSummary()
{
    if (!m_model->problem().isEmpty()) {
        m_summary->setText(m_model->problem());
        return;
    }
    const int n = m_model->rowCount();
    m_summary->setText(n == 0 ? tr("No messages yet. When a behaviour sends a message to a carer, it "
                                   "shows here.")
                              : tr("Messages to carers: %1, newest first.").arg(n));
    m_table->resizeColumnsToContents();
}

} // namespace ts::gui
