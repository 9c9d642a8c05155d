#include "gui/models/technicalmodel.h"

#include "core/behaviour/houseindex.h"
#include "gui/style/style.h"

namespace ts::gui {

TechnicalModel::TechnicalModel(BehaviourService& service, const HouseIndex& house, QObject* parent)
    : QAbstractTableModel(parent), m_service(service), m_house(house)
{
    refresh();
    connect(&m_service, &BehaviourService::changed, this, &TechnicalModel::refresh);
}

void TechnicalModel::refresh()
{
    beginResetModel();
    m_rows.clear();
    if (auto list = m_service.behaviours())
        m_rows = *list;
    // What the person taught first, then what a technical user wrote, then the skills.
    auto rank = [](const Behaviour& b) { return b.isSkill ? 2 : b.userBehaviourId ? 0 : 1; };
    std::stable_sort(m_rows.begin(), m_rows.end(),
                     [&](const Behaviour& a, const Behaviour& b) { return rank(a) < rank(b); });
    endResetModel();
}

int TechnicalModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

int TechnicalModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

int TechnicalModel::behaviourIdAt(int row) const
{
    return row >= 0 && row < m_rows.size() ? m_rows[row].id : 0;
}

QVariant TechnicalModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= m_rows.size())
        return {};
    const Behaviour& b = m_rows[index.row()];
    const int c = index.column();
    if (role == Qt::CheckStateRole) {
        if (c == Interruptible)
            return b.interruptible ? Qt::Checked : Qt::Unchecked;
        if (c == OncePerOccasion && !b.isSkill)
            return b.oncePerOccasion ? Qt::Checked : Qt::Unchecked;
        if (c == Enabled)
            return b.enabled ? Qt::Checked : Qt::Unchecked;
        return {};
    }
    if (role != Qt::DisplayRole && role != Qt::EditRole && role != Qt::ToolTipRole)
        return {};
    if (c == OncePerOccasion && role == Qt::ToolTipRole)
        return tr(
            "Ticked: after it has run, it waits until its conditions have stopped holding before it runs "
            "again. The same message to a carer is sent at most once in 10 minutes in any case.");
    // The description says where a behaviour came from, and why an imported one is switched off.
    if (role == Qt::ToolTipRole && (c == Name || c == Enabled) && !b.description.isEmpty())
        return b.description;
    switch (c) {
    case Name:
        return b.isSkill ? tr("%1 (skill)").arg(b.name) : b.name;
    case Priority:
        return b.priority;
    case Preconditions: {
        QStringList sql;
        for (const ConditionPtr& p : b.preconditions)
            sql << p->sql().display();
        if (role == Qt::ToolTipRole)
            return b.conditionsText(m_house);
        return sql.isEmpty() ? tr("(none)") : sql.join(QStringLiteral("\nAND "));
    }
    case Actions: {
        QStringList steps;
        for (const ActionPtr& a : b.actions)
            steps << a->text(m_house);
        return steps.join(QStringLiteral("; "));
    }
    default:
        return {};
    }
}

bool TechnicalModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (!index.isValid() || index.row() >= m_rows.size())
        return false;
    const int id = m_rows[index.row()].id;
    Status s;
    if (index.column() == Priority && role == Qt::EditRole) {
        bool ok = false;
        const int p = value.toInt(&ok);
        if (!ok)
            return false;
        s = m_service.setPriority(id, p);
    } else if (index.column() == Interruptible && role == Qt::CheckStateRole) {
        const bool on = value.toInt() == Qt::Checked;
        s = m_service.setInterruptible(id, on);
    } else if (index.column() == OncePerOccasion && role == Qt::CheckStateRole &&
               !m_rows[index.row()].isSkill) {
        s = m_service.setOncePerOccasion(id, value.toInt() == Qt::Checked);
    } else {
        return false;
    }
    if (!s) {
        m_problem = s.error();
        return false;
    }
    m_problem.clear();
    // The service's changed() normally rebuilds the rows; when it does not, read them again.
    for (const Behaviour& b : std::as_const(m_rows))
        if (b.id == id &&
            ((index.column() == Priority && b.priority != value.toInt()) ||
             (index.column() == Interruptible && b.interruptible != (value.toInt() == Qt::Checked)) ||
             (index.column() == OncePerOccasion && b.oncePerOccasion != (value.toInt() == Qt::Checked))))
            refresh();
    return true;
}

Qt::ItemFlags TechnicalModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (index.column() == Priority)
        f |= Qt::ItemIsEditable;
    if (index.column() == Interruptible)
        f |= Qt::ItemIsUserCheckable;
    if (index.column() == OncePerOccasion && index.row() < m_rows.size() && !m_rows[index.row()].isSkill)
        f |= Qt::ItemIsUserCheckable;
    return f;
}

QVariant TechnicalModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    // The ticks' headings on two lines: those columns hold only a tick, and the table fits a 1366 px screen.
    switch (section) {
    case Name:
        return tr("Behaviour");
    case Priority:
        return tr("Priority");
    case Interruptible:
        return style::onTwoLines(tr("Interruptible"));
    case OncePerOccasion:
        return style::onTwoLines(tr("Once per occasion"));
    case Enabled:
        return tr("On");
    case Preconditions:
        return tr("Preconditions (SQL)");
    case Actions:
        return tr("Actions");
    default:
        return {};
    }
}

} // namespace ts::gui
