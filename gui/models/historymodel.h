#pragma once
// HistoryModel: "What I did": the robot's action history, newest first, as when / what / why
// (the reason is the conditions that held). Reads the recent days from ActionHistory and follows
// its recorded() signal.

#include "behaviour/history.h"

#include <QAbstractTableModel>

namespace ts::gui {

class HistoryModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column { When, What, Why, ColumnCount };
    static constexpr int kMaxRows = 2000;

    HistoryModel(ActionHistory& history, QObject* parent = nullptr);

    /// Reloads the entries in [from, to).
    void load(Millis from, Millis to);
    void append(const HistoryEntry& entry);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    const HistoryEntry& entryAt(int row) const { return m_rows[row]; }
    static QString whatText(const HistoryEntry& e);

private:
    ActionHistory& m_history;
    QList<HistoryEntry> m_rows; // newest first
};

} // namespace ts::gui
