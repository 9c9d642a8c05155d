#include "models/historymodel.h"

#include <QColor>
#include <QCoreApplication>

namespace ts::gui {

HistoryModel::HistoryModel(ActionHistory& history, QObject* parent) : QAbstractTableModel(parent), m_history(history)
{
    connect(&m_history, &ActionHistory::recorded, this, &HistoryModel::append);
}

void HistoryModel::load(Millis from, Millis to)
{
    beginResetModel();
    m_rows.clear();
    if (auto list = m_history.between(from, to)) {
        for (auto it = list->crbegin(); it != list->crend() && m_rows.size() < kMaxRows; ++it)
            m_rows.append(*it);
    }
    endResetModel();
}

void HistoryModel::append(const HistoryEntry& entry)
{
    beginInsertRows({}, 0, 0);
    m_rows.prepend(entry);
    endInsertRows();
    if (m_rows.size() > kMaxRows) {
        beginRemoveRows({}, int(m_rows.size()) - 1, int(m_rows.size()) - 1);
        m_rows.removeLast();
        endRemoveRows();
    }
}

int HistoryModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

int HistoryModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QString HistoryModel::whatText(const HistoryEntry& e)
{
    auto tr = [](const char* s) { return QCoreApplication::translate("ts::gui::HistoryModel", s); };
    switch (e.event) {
    case HistoryEntry::Event::Started: return tr("Started “%1”").arg(e.behaviourName);
    case HistoryEntry::Event::Stopped: return tr("Stopped “%1”").arg(e.behaviourName);
    case HistoryEntry::Event::Preempted: return tr("Broke off “%1” for something more important").arg(e.behaviourName);
    case HistoryEntry::Event::Completed: return tr("Finished “%1”").arg(e.behaviourName);
    case HistoryEntry::Event::Action: return e.detail.isEmpty() ? e.behaviourName : e.detail;
    case HistoryEntry::Event::Failed: return tr("Could not finish “%1”: %2").arg(e.behaviourName, e.detail);
    }
    return e.detail;
}

QVariant HistoryModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= m_rows.size())
        return {};
    const HistoryEntry& e = m_rows[index.row()];
    if (role == Qt::DisplayRole || role == Qt::ToolTipRole) {
        switch (index.column()) {
        case When: return housetime::format(e.at);
        case What: return whatText(e);
        case Why: return e.reason;
        default: return {};
        }
    }
    if (role == Qt::ForegroundRole && e.event == HistoryEntry::Event::Failed)
        return QColor(0xa0, 0, 0);
    return {};
}

QVariant HistoryModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case When: return tr("When");
    case What: return tr("What I did");
    case Why: return tr("Why");
    default: return {};
    }
}

} // namespace ts::gui
