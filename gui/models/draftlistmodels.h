#pragma once
// The wizard's two lists over the draft: the steps the robot has learnt (WHAT) and the conditions
// (WHEN), numbered and in plain words. They follow DraftEdit::changed(); they never edit the draft.

#include <QAbstractListModel>

namespace ts {
class HouseIndex;
}

namespace ts::gui {

class DraftEdit;

class StepListModel : public QAbstractListModel
{
    Q_OBJECT
public:
    StepListModel(const DraftEdit& edit, const HouseIndex& house, QObject* parent = nullptr);
    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

private:
    const DraftEdit& m_edit;
    const HouseIndex& m_house;
    int m_rows = 0;
};

class ConditionListModel : public QAbstractListModel
{
    Q_OBJECT
public:
    ConditionListModel(const DraftEdit& edit, const HouseIndex& house, QObject* parent = nullptr);
    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

private:
    const DraftEdit& m_edit;
    const HouseIndex& m_house;
    int m_rows = 0;
};

} // namespace ts::gui
