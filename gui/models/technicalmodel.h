#pragma once
// TechnicalModel: the paper's "technical interface": every behaviour the engine runs (the generated
// ones, resets and skills included) with its priority, interruptible and once-per-occasion flags,
// which an installer may change here, its preconditions as SQL and its actions. Edits go through
// BehaviourService.

#include "core/behaviour/behaviourservice.h"

#include <QAbstractTableModel>

namespace ts::gui {

class TechnicalModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column {
        Name,
        Priority,
        Interruptible,
        OncePerOccasion,
        Enabled,
        Preconditions,
        Actions,
        ColumnCount
    };

    TechnicalModel(BehaviourService& service, const HouseIndex& house, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    void refresh();
    int behaviourIdAt(int row) const;
    QString lastProblem() const { return m_problem; }

private:
    BehaviourService& m_service;
    const HouseIndex& m_house;
    QList<Behaviour> m_rows;
    QString m_problem;
};

} // namespace ts::gui
