#include "gui/models/skilllistmodel.h"

#include "core/behaviour/behaviourservice.h"

namespace ts::gui {

SkillListModel::SkillListModel(BehaviourService& service, QObject* parent)
    : QAbstractListModel(parent), m_service(service),
      m_basics({Kind::GoToPlace, Kind::ComeToMe, Kind::Say, Kind::Tray, Kind::Wait})
{
    refresh();
    connect(&m_service, &BehaviourService::changed, this, &SkillListModel::refresh);
}

void SkillListModel::refresh()
{
    QStringList skills;
    if (auto list = m_service.skills()) {
        for (const Behaviour& b : *list) {
            // "go to <place>" skills are what "Go to a place" offers; list the others.
            if (b.name.startsWith(QLatin1String("go "), Qt::CaseInsensitive) ||
                b.name.compare(QLatin1String("come to me"), Qt::CaseInsensitive) == 0)
                continue;
            skills << b.name;
        }
    }
    if (skills == m_skills)
        return;
    beginResetModel();
    m_skills = skills;
    endResetModel();
}

void SkillListModel::setFetching(const QList<Kind>& kinds)
{
    QList<Kind> basics{Kind::GoToPlace, Kind::ComeToMe, Kind::Say, Kind::Tray, Kind::Wait};
    for (Kind k : {Kind::Bring, Kind::Take, Kind::Serve})
        if (kinds.contains(k))
            basics << k;
    if (basics == m_basics)
        return;
    beginResetModel();
    m_basics = basics;
    endResetModel();
}

int SkillListModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : int(m_basics.size() + m_skills.size());
}

SkillListModel::Kind SkillListModel::kindAt(int row) const
{
    return row >= 0 && row < m_basics.size() ? m_basics.at(row) : Kind::Skill;
}

QString SkillListModel::skillAt(int row) const
{
    return row >= m_basics.size() ? m_skills.value(row - m_basics.size()) : QString();
}

int SkillListModel::rowOf(Kind kind, const QString& name) const
{
    if (kind != Kind::Skill)
        return int(m_basics.indexOf(kind));
    const int i = int(m_skills.indexOf(name));
    return i < 0 ? -1 : int(m_basics.size()) + i;
}

QVariant SkillListModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const Kind kind = kindAt(index.row());
    if (role == KindRole)
        return int(kind);
    if (role == SkillNameRole)
        return skillAt(index.row());
    if (role == Qt::DisplayRole || role == Qt::AccessibleTextRole) {
        switch (kind) {
        case Kind::GoToPlace:
            return tr("Go to a place");
        case Kind::ComeToMe:
            return tr("Come to where you are");
        case Kind::Say:
            return tr("Say something");
        case Kind::Tray:
            return tr("Raise or lower my tray");
        case Kind::Wait:
            return tr("Wait a while");
        case Kind::Bring:
            return tr("Bring me something");
        case Kind::Take:
            return tr("Take something to a place");
        case Kind::Serve:
            return tr("Carry something to the table");
        case Kind::Skill:
            return tr("What I learnt: “%1”").arg(skillDisplayName(skillAt(index.row())));
        }
    }
    if (role == Qt::ToolTipRole) {
        switch (kind) {
        case Kind::GoToPlace:
            return tr("I drive to a place in the house that you choose.");
        case Kind::ComeToMe:
            return tr("I come to wherever you are at the time.");
        case Kind::Say:
            return tr("I say the words you type, out loud and in a speech bubble.");
        case Kind::Tray:
            return tr("I raise my tray (to carry something) or lower it.");
        case Kind::Wait:
            return tr("I wait for a while before the next step.");
        case Kind::Bring:
            return tr("I fetch a thing you choose and hand it to you, wherever it is then.");
        case Kind::Take:
            return tr("I take a thing you choose to a place you choose and put it down there.");
        case Kind::Serve:
            return tr("I carry a thing you choose, such as the meal, to a table on my tray.");
        case Kind::Skill:
            return tr("Something I learnt before, used as one step of this.");
        }
    }
    return {};
}

} // namespace ts::gui
