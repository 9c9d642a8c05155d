#pragma once
// BehaviourListModel: "Things I've been taught": the person's behaviours (one row per group the
// templates made), switched on and off with the check box, with what each does in plain words.
// Follows BehaviourService::changed(); switching goes through the service.

#include "core/behaviour/behaviourservice.h"

#include <QAbstractTableModel>

namespace ts::gui {

class BehaviourListModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column { On, Name, Does, ColumnCount };

    explicit BehaviourListModel(BehaviourService& service, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    int idAt(int row) const;
    int rowOf(int id) const;
    QString nameAt(int row) const;
    void refresh();
    /// The last reason a switch was refused (empty when it worked).
    QString lastProblem() const { return m_problem; }

private:
    BehaviourService& m_service;
    QList<UserBehaviour> m_rows;
    QStringList m_texts;
    QString m_problem;
};

} // namespace ts::gui
