#include "gui/models/outboxmodel.h"

#include "core/behaviour/scheduler.h"
#include "core/util/timeutil.h"

#include <QLocale>
#include <algorithm>

namespace ts::gui {

OutboxModel::OutboxModel(Outbox& outbox, Scheduler* scheduler, QObject* parent)
    : QAbstractTableModel(parent), m_outbox(outbox)
{
    if (scheduler)
        connect(scheduler, &Scheduler::recorded, this, [this](const HistoryEntry& e) {
            if (e.event == HistoryEntry::Event::Action)
                reload();
        });
    reload();
}

void OutboxModel::reload()
{
    auto messages = m_outbox.messages();
    beginResetModel();
    m_problem.clear();
    m_rows.clear();
    if (messages) {
        m_rows = *messages;
        std::stable_sort(m_rows.begin(), m_rows.end(),
                         [](const OutboxMessage& a, const OutboxMessage& b) { return a.at > b.at; });
    } else {
        m_problem = tr("The messages could not be read: %1").arg(messages.error());
    }
    endResetModel();
}

int OutboxModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

int OutboxModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QString OutboxModel::sentText(const QString& status)
{
    if (status == QLatin1String("delivered"))
        return tr("Sent");
    if (status == QLatin1String("failed"))
        return tr("Could not be sent");
    return tr("Waiting: no way to send messages is set up");
}

QVariant OutboxModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= m_rows.size())
        return {};
    const OutboxMessage& m = m_rows.at(index.row());
    if (role == Qt::DisplayRole || role == Qt::ToolTipRole) {
        switch (index.column()) {
        case When:
            return QLocale().toString(housetime::toDateTime(m.at), QLocale::ShortFormat);
        case To:
            return m.contact;
        case Message:
            return m.message;
        case Why:
            return m.behaviourName.isEmpty() ? QString() : tr("“%1” asked for it").arg(m.behaviourName);
        case Sent:
            return sentText(m.status);
        }
    }
    if (role == Qt::AccessibleTextRole && index.column() == Message)
        return tr("To %1: %2").arg(m.contact, m.message);
    return {};
}

QVariant OutboxModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case When:
        return tr("When");
    case To:
        return tr("To");
    case Message:
        return tr("Message");
    case Why:
        return tr("Why");
    case Sent:
        return tr("Sent");
    }
    return {};
}

} // namespace ts::gui
