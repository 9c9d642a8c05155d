#pragma once
// SkillListModel: what the robot can already do, as the WHAT page offers it (the paper's co-learning):
// the basic steps (go to a place, come to you, say something, raise or lower the tray, wait), then the
// fetching and carrying the house's objects and planning domains allow (bring me, take to, carry to the
// table: issue 15), then the skills it has been taught, which can be used as one step of a new behaviour.

#include <QAbstractListModel>
#include <QList>
#include <QStringList>

namespace ts {
class BehaviourService;
}

namespace ts::gui {

class SkillListModel : public QAbstractListModel
{
    Q_OBJECT
public:
    enum class Kind { GoToPlace, ComeToMe, Say, Tray, Wait, Bring, Take, Serve, Skill };
    enum Role { KindRole = Qt::UserRole + 1, SkillNameRole };

    explicit SkillListModel(BehaviourService& service, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

    Kind kindAt(int row) const;
    QString skillAt(int row) const;
    /// The row of a basic kind or of the skill called `name`; -1 when none.
    int rowOf(Kind kind, const QString& name = {}) const;
    /// Re-reads the taught skills.
    void refresh();
    /// Which of Bring, Take and Serve to offer after the basic steps (none by default).
    void setFetching(const QList<Kind>& kinds);

private:
    BehaviourService& m_service;
    QList<Kind> m_basics;
    QStringList m_skills;
};

} // namespace ts::gui
