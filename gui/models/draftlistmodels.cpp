#include "gui/models/draftlistmodels.h"

#include "gui/teach/draftedit.h"

namespace ts::gui {

StepListModel::StepListModel(const DraftEdit& edit, const HouseIndex& house, QObject* parent)
    : QAbstractListModel(parent), m_edit(edit), m_house(house), m_rows(int(edit.draft().steps.size()))
{
    connect(&edit, &DraftEdit::changed, this, [this] {
        beginResetModel();
        m_rows = int(m_edit.draft().steps.size());
        endResetModel();
    });
}

int StepListModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : m_rows;
}

QVariant StepListModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= m_edit.draft().steps.size())
        return {};
    if (role == Qt::DisplayRole || role == Qt::ToolTipRole || role == Qt::AccessibleTextRole)
        return tr("%1. %2").arg(index.row() + 1).arg(stepText(m_edit.draft().steps[index.row()], m_house));
    return {};
}

ConditionListModel::ConditionListModel(const DraftEdit& edit, const HouseIndex& house, QObject* parent)
    : QAbstractListModel(parent), m_edit(edit), m_house(house), m_rows(int(edit.draft().conditions.size()))
{
    connect(&edit, &DraftEdit::changed, this, [this] {
        beginResetModel();
        m_rows = int(m_edit.draft().conditions.size());
        endResetModel();
    });
}

int ConditionListModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : m_rows;
}

QVariant ConditionListModel::data(const QModelIndex& index, int role) const
{
    const auto& conditions = m_edit.draft().conditions;
    if (!index.isValid() || index.row() >= conditions.size())
        return {};
    if (role == Qt::DisplayRole || role == Qt::ToolTipRole || role == Qt::AccessibleTextRole) {
        const DraftCondition& c = conditions[index.row()];
        const QString text = conditionText(c, m_house);
        if (index.row() == 0)
            return text;
        return c.orWithPrevious ? tr("or %1").arg(text) : tr("and %1").arg(text);
    }
    return {};
}

} // namespace ts::gui
