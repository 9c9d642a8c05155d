#include "gui/models/behaviourlistmodel.h"

namespace ts::gui {

BehaviourListModel::BehaviourListModel(BehaviourService& service, QObject* parent)
    : QAbstractTableModel(parent), m_service(service)
{
    refresh();
    connect(&m_service, &BehaviourService::changed, this, &BehaviourListModel::refresh);
}

void BehaviourListModel::refresh()
{
    beginResetModel();
    m_rows.clear();
    m_texts.clear();
    if (auto list = m_service.userBehaviours())
        m_rows = *list;
    for (const UserBehaviour& ub : m_rows)
        m_texts << (ub.unreadable.isEmpty()
                        ? m_service.render(ub.spec).join(QLatin1Char(' '))
                        : tr("I cannot use this behaviour any more: %1").arg(ub.unreadable));
    endResetModel();
}

int BehaviourListModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

int BehaviourListModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

int BehaviourListModel::idAt(int row) const
{
    return row >= 0 && row < m_rows.size() ? m_rows[row].id : 0;
}

QString BehaviourListModel::nameAt(int row) const
{
    return row >= 0 && row < m_rows.size() ? m_rows[row].name : QString();
}

int BehaviourListModel::rowOf(int id) const
{
    for (int i = 0; i < m_rows.size(); ++i)
        if (m_rows[i].id == id)
            return i;
    return -1;
}

QVariant BehaviourListModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= m_rows.size())
        return {};
    const UserBehaviour& ub = m_rows[index.row()];
    switch (index.column()) {
    case On:
        if (role == Qt::CheckStateRole)
            return ub.enabled ? Qt::Checked : Qt::Unchecked;
        if (role == Qt::ToolTipRole)
            return ub.enabled ? tr("On: I do this. Click to switch it off.")
                              : tr("Off: I do not do this now. "
                                   "Click to switch it on.");
        if (role == Qt::AccessibleTextRole)
            return ub.enabled ? tr("on") : tr("off");
        return {};
    case Name:
        if (role == Qt::DisplayRole || role == Qt::ToolTipRole)
            return ub.name;
        return {};
    case Does:
        if (role == Qt::DisplayRole || role == Qt::ToolTipRole)
            return m_texts.value(index.row());
        return {};
    default:
        return {};
    }
}

bool BehaviourListModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (!index.isValid() || index.column() != On || role != Qt::CheckStateRole ||
        index.row() >= m_rows.size())
        return false;
    const bool on = value.toInt() == Qt::Checked;
    const int id = m_rows[index.row()].id;
    if (Status s = m_service.setEnabled(id, on); !s) {
        m_problem = s.error();
        return false;
    }
    m_problem.clear();
    // The service's changed() refreshes the rows; make sure this one reads right even if it does not.
    const int row = rowOf(id);
    if (row >= 0 && m_rows[row].enabled != on) {
        m_rows[row].enabled = on;
        emit dataChanged(this->index(row, On), this->index(row, On), {Qt::CheckStateRole});
    }
    return true;
}

Qt::ItemFlags BehaviourListModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (index.column() == On)
        f |= Qt::ItemIsUserCheckable;
    return f;
}

QVariant BehaviourListModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case On:
        return tr("On");
    case Name:
        return tr("Name");
    case Does:
        return tr("What I do");
    default:
        return {};
    }
}

} // namespace ts::gui
