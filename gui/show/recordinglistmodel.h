#pragma once
// RecordingListModel: the recordings Show Me has stored, one row each, for the panel's list:
// "Preparing food: Saturday 10:02, 4 minutes (240 moments)". Refreshed when ShowMe says they changed.

#include "core/learning/recorder.h"

#include <QAbstractListModel>

namespace ts::gui {

class ShowMe;

class RecordingListModel : public QAbstractListModel
{
    Q_OBJECT
public:
    enum Role { IdRole = Qt::UserRole + 1, NegativeRole, NameRole };

    explicit RecordingListModel(ShowMe& showMe, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

    void refresh();
    const learn::Recording* at(int row) const;
    int rowOf(int recordingId) const;

private:
    ShowMe& m_showMe;
    QList<learn::Recording> m_rows;
};

} // namespace ts::gui
