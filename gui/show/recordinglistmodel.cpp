#include "gui/show/recordinglistmodel.h"

#include "gui/show/showme.h"

#include <QDateTime>
#include <QLocale>
#include <algorithm>

namespace ts::gui {

RecordingListModel::RecordingListModel(ShowMe& showMe, QObject* parent)
    : QAbstractListModel(parent), m_showMe(showMe)
{
    connect(&showMe, &ShowMe::recordingsChanged, this, &RecordingListModel::refresh);
    refresh();
}

void RecordingListModel::refresh()
{
    beginResetModel();
    m_rows = m_showMe.recorder().recordings();
    endResetModel();
}

int RecordingListModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

const learn::Recording* RecordingListModel::at(int row) const
{
    return row >= 0 && row < m_rows.size() ? &m_rows[row] : nullptr;
}

int RecordingListModel::rowOf(int recordingId) const
{
    for (int i = 0; i < m_rows.size(); ++i)
        if (m_rows[i].id == recordingId)
            return i;
    return -1;
}

QVariant RecordingListModel::data(const QModelIndex& index, int role) const
{
    const learn::Recording* r = at(index.row());
    if (!r || index.column() != 0)
        return {};
    switch (role) {
    case Qt::DisplayRole:
    case Qt::AccessibleTextRole: {
        const QDateTime when = housetime::toDateTime(r->startedAt);
        const QString day = QLocale().dayName(when.date().dayOfWeek());
        const QString name = r->negative ? tr("What I am NOT doing") : r->name;
        if (r->endedAt == 0)
            return tr("%1: %2 %3, still recording")
                .arg(name, day, when.time().toString(QStringLiteral("HH:mm")));
        const Millis length = std::max<Millis>(r->endedAt - r->startedAt, kSecond);
        return tr("%1: %2 %3, %4")
            .arg(name, day, when.time().toString(QStringLiteral("HH:mm")), housetime::formatDuration(length));
    }
    case Qt::ToolTipRole:
        return r->negative ? tr("Things you did that are none of the activities: I learn to tell them apart.")
                           : tr("A recording of “%1”. Select it to rename or delete it.").arg(r->name);
    case IdRole:
        return r->id;
    case NegativeRole:
        return r->negative;
    case NameRole:
        return r->name;
    default:
        return {};
    }
}

} // namespace ts::gui
