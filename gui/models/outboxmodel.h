#pragma once
// OutboxModel: "Messages to carers", the outbox that "tell a carer" fills, newest first, as when / to /
// message / why / sent. It reloads when the house records an action (a message is one) and on reload().

#include "core/behaviour/outbox.h"

#include <QAbstractTableModel>

namespace ts {
class Scheduler;
}

namespace ts::gui {

class OutboxModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column { When, To, Message, Why, Sent, ColumnCount };

    /// `scheduler` (may be null): reloads after each of its actions.
    explicit OutboxModel(Outbox& outbox, Scheduler* scheduler = nullptr, QObject* parent = nullptr);

    void reload();
    /// Why the outbox could not be read (empty when it could).
    QString problem() const { return m_problem; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    /// The delivery state in plain words.
    static QString sentText(const QString& status);

private:
    Outbox& m_outbox;
    QList<OutboxMessage> m_rows;
    QString m_problem;
};

} // namespace ts::gui
