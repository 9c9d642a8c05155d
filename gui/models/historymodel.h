#pragma once
// HistoryModel: "What I did": the robot's action history, newest first, as when / what / why. It
// reads a span (usually one day) from ActionHistory, follows its recorded() signal, and filters by
// the behaviour the person taught. The robot's helper steps (a template's reset and notice
// behaviours, its notes to itself) are left out unless asked for, and reasons never name the
// templates' memory sensors ("Door: armed"): they say what the person taught.

#include "core/behaviour/history.h"

#include <QAbstractTableModel>
#include <QHash>

namespace ts {
class BehaviourService;
}

namespace ts::gui {

class HistoryModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column { When, What, Why, ColumnCount };
    static constexpr int kMaxRows = 2000;

    /// `service` (may be null) names the behaviours the person taught.
    explicit HistoryModel(ActionHistory& history, BehaviourService* service = nullptr,
                          QObject* parent = nullptr);

    /// Reloads the entries in [from, to).
    void load(Millis from, Millis to);
    /// Reloads one day (house time), from its midnight.
    void showDay(Millis anyTimeThatDay);
    Millis from() const { return m_from; }
    /// Only the entries of this user behaviour (0: all).
    void setBehaviourFilter(int userBehaviourId);
    int behaviourFilter() const { return m_filter; }
    void setShowHelpers(bool on);
    bool showsHelpers() const { return m_showHelpers; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    const HistoryEntry& entryAt(int row) const { return m_rows[row].entry; }
    /// The behaviour as the person taught it ("Someone at the door"), or the entry's own name.
    QString taughtName(int row) const { return m_rows[row].taught; }
    QString whatText(int row) const;
    QString whyText(int row) const;
    /// The reason in full sentences, for the panel beside the list.
    QString fullReason(int row) const;

    /// A reason without the templates' memory sensors: "the TV is On; “Door: armed” is Yes" -> "the TV is
    /// On".
    static QString plainReason(const QString& reason);

private:
    /// What a run of the group is to the person: what they taught, the repeat of a reminder, or their
    /// answer to a reminder ("OK, I've done it", "Not now").
    enum class Part { Taught, Repeat, Answered, NotNow };
    struct Row
    {
        HistoryEntry entry;
        QString taught;
        Part part = Part::Taught;
        bool helper = false;
        QString because; ///< the conditions that held when this run started, in plain words
    };
    Row makeRow(const HistoryEntry& e);
    bool accepts(const Row& r) const;
    void refreshNames();
    void rebuild();
    void append(const HistoryEntry& entry);

    ActionHistory& m_history;
    BehaviourService* m_service;
    QHash<int, QString> m_names;          // user behaviour id -> name
    QHash<QString, QString> m_runReasons; // behaviour name -> why its current run started
    QHash<int, QString> m_noticed;        // user behaviour id -> what a "whenever" group noticed last
    QList<Row> m_all;                     // the span, oldest first
    QList<Row> m_rows;                    // shown, newest first
    Millis m_from = 0, m_to = 0;
    int m_filter = 0;
    bool m_showHelpers = false;
};

} // namespace ts::gui
