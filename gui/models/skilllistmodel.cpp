#include "models/skilllistmodel.h"

#include "behaviour/behaviourservice.h"

namespace ts::gui {

SkillListModel::SkillListModel(BehaviourService& service, QObject* parent) : QAbstractListModel(parent), m_service(service)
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

int SkillListModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : kBasics + int(m_skills.size());
}

SkillListModel::Kind SkillListModel::kindAt(int row) const
{
    return row < kBasics ? Kind(row) : Kind::Skill;
}

QString SkillListModel::skillAt(int row) const
{
    return row >= kBasics ? m_skills.value(row - kBasics) : QString();
}

int SkillListModel::rowOf(Kind kind, const QString& name) const
{
    if (kind != Kind::Skill)
        return int(kind);
    const int i = int(m_skills.indexOf(name));
    return i < 0 ? -1 : kBasics + i;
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
        case Kind::GoToPlace: return tr("Go to a place");
        case Kind::ComeToMe: return tr("Come to where you are");
        case Kind::Say: return tr("Say something");
        case Kind::Tray: return tr("Raise or lower my tray");
        case Kind::Wait: return tr("Wait a while");
        case Kind::Skill: return tr("What I learnt: “%1”").arg(skillDisplayName(skillAt(index.row())));
        }
    }
    if (role == Qt::ToolTipRole) {
        switch (kind) {
        case Kind::GoToPlace: return tr("I drive to a place in the house that you choose.");
        case Kind::ComeToMe: return tr("I come to wherever you are at the time.");
        case Kind::Say: return tr("I say the words you type, out loud and in a speech bubble.");
        case Kind::Tray: return tr("I raise my tray (to carry something) or lower it.");
        case Kind::Wait: return tr("I wait for a while before the next step.");
        case Kind::Skill: return tr("Something I learnt before, used as one step of this.");
        }
    }
    return {};
}

} // namespace ts::gui
