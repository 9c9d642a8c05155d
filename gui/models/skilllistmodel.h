#pragma once
// SkillListModel: what the robot can already do, as the WHAT page offers it (the paper's co-learning):
// the basic steps (go to a place, come to you, say something, raise or lower the tray, wait) and then
// the skills it has been taught, which can be used as one step of a new behaviour.

#include <QAbstractListModel>
#include <QStringList>

namespace ts {
class BehaviourService;
}

namespace ts::gui {

class SkillListModel : public QAbstractListModel
{
    Q_OBJECT
public:
    enum class Kind { GoToPlace, ComeToMe, Say, Tray, Wait, Skill };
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

private:
    static constexpr int kBasics = 5;
    BehaviourService& m_service;
    QStringList m_skills;
};

} // namespace ts::gui
