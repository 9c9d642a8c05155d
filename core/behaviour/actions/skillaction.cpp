// "skill": run a named skill (the original's `sequence,0,lowerTray`); the executor runs its actions.
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/actions/kinds.h"
#include "core/behaviour/condition.h"

namespace ts {

namespace {

class SkillAction : public Action
{
public:
    SkillAction(QString name, bool wait) : Action(wait), m_name(std::move(name)) {}
    QString kind() const override { return QStringLiteral("skill"); }
    QString text(const HouseIndex&) const override { return skillDisplayName(m_name); }
    QJsonObject toJson(const HouseIndex*) const override
    {
        QJsonObject o = baseJson();
        o.insert(QStringLiteral("skill"), m_name);
        return o;
    }
    ActionStart begin(ActionContext&) const override { return ActionStart::runSkill(m_name); }
    QString skillName() const override { return m_name; }

private:
    QString m_name;
};

} // namespace

ActionPtr makeSkill(const QString& name, bool wait)
{
    return std::make_shared<SkillAction>(name, wait);
}

void registerSkillAction(ActionFactory& f)
{
    f.registerKind(
        QStringLiteral("skill"),
        [](const QJsonObject& o, bool wait, const HouseIndex&, const QString& path) -> Result<ActionPtr> {
            const QString name = o.value(QStringLiteral("skill")).toString().trimmed();
            if (name.isEmpty())
                return fail(QStringLiteral("%1.skill: the skill's name is missing").arg(path));
            return makeSkill(name, wait);
        });
}

} // namespace ts
