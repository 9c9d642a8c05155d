// BehaviourService: skills (the paper's scaffolding). A skill is a behaviour with is_skill set; the
// built-in ones are made from the house's robot places. Saving refuses a cycle of skills.
#include "behaviour/actionfactory.h"
#include "behaviour/behaviourservice.h"
#include "behaviour/behaviourstore.h"
#include "behaviour/conditionfactory.h"
#include "behaviour/houseindex.h"
#include "store/database.h"
#include "util/plaintext.h"
#include "util/words.h"

#include <QHash>

namespace ts {

namespace {

// The built-in skills' names are stored (skills are found by name); they are shown translated
// (skillDisplayName).
const QString kComeToMe = QStringLiteral(QT_TRANSLATE_NOOP("ts::Skills", "come to me"));
const QString kLowerIfEmpty = QStringLiteral(QT_TRANSLATE_NOOP("ts::Skills", "lower the tray if it is empty"));

// The chain of skills from `from` back to `target`, or empty when there is none.
QStringList cycle(const QHash<QString, QStringList>& calls, const QString& from, const QString& target,
                  QStringList path, QSet<QString>& seen)
{
    path << from;
    for (const QString& next : calls.value(from.toLower())) {
        if (next.compare(target, Qt::CaseInsensitive) == 0)
            return path << next;
        if (seen.contains(next.toLower()))
            continue;
        seen.insert(next.toLower());
        if (QStringList found = cycle(calls, next, target, path, seen); !found.isEmpty())
            return found;
    }
    return {};
}

} // namespace

QSet<QString> BehaviourService::builtInSkillNames() const
{
    QSet<QString> names{kComeToMe, kLowerIfEmpty};
    for (const Location& p : m_house.places())
        if (p.robot)
            names.insert(makeMoveTo(p.id)->text(m_house));
    return names;
}

bool BehaviourService::skillExists(const QString& name) const
{
    auto q = m_db.run(
        QStringLiteral("SELECT 1 FROM behaviours WHERE is_skill = 1 AND name = ? COLLATE NOCASE"), {name});
    return q && q->next();
}

QString skillDisplayName(const QString& name)
{
    return QCoreApplication::translate("ts::Skills", name.toUtf8().constData());
}

Result<QList<Behaviour>> BehaviourService::skills() const
{
    auto all = behaviours();
    if (!all)
        return all;
    QList<Behaviour> out;
    for (const Behaviour& b : *all)
        if (b.isSkill)
            out << b;
    return out;
}

Result<int> BehaviourService::saveSkill(const QString& name, const QList<ActionPtr>& actions)
{
    const QString n = name.trimmed();
    if (n.isEmpty())
        return fail(words::Behaviours::tr("the skill needs a name"));
    if (const QString why = plaintext::nameProblem(n, words::Behaviours::tr("the skill's name")); !why.isEmpty())
        return fail(why);
    if (actions.isEmpty())
        return fail(words::Behaviours::tr("there is no step in the skill %1").arg(quoted(n)));
    auto existing = skills();
    if (!existing)
        return fail(existing.error());
    QHash<QString, QStringList> calls;
    for (const Behaviour& s : *existing)
        for (const ActionPtr& a : s.actions)
            if (!a->skillName().isEmpty())
                calls[s.name.toLower()] << a->skillName();
    calls.remove(n.toLower());
    for (const ActionPtr& a : actions) {
        if (a->skillName().isEmpty())
            continue;
        if (a->skillName().compare(n, Qt::CaseInsensitive) != 0 && !skillExists(a->skillName()))
            return fail(words::Behaviours::tr("there is no skill called %1").arg(quoted(a->skillName())));
        calls[n.toLower()] << a->skillName();
    }
    QSet<QString> seen;
    if (const QStringList chain = cycle(calls, n, n, {}, seen); !chain.isEmpty()) {
        QString text = quoted(chain.at(0));
        for (int i = 1; i < chain.size(); ++i)
            text +=
                (i == 1 ? words::Behaviours::tr(" runs ") : words::Behaviours::tr(", which runs ")) + quoted(chain.at(i));
        return fail(words::Behaviours::tr("the skill would run itself for ever: %1").arg(text));
    }
    BehaviourStore store(m_db, m_house);
    Transaction tx(m_db);
    if (const int old = store.idByName(n)) {
        bool isSkill = false;
        for (const Behaviour& s : *existing)
            isSkill = isSkill || s.id == old;
        if (!isSkill)
            return fail(words::Behaviours::tr("there is already a behaviour called %1").arg(quoted(n)));
        if (Status r = store.remove(old); !r)
            return fail(r.error());
    }
    Behaviour b;
    b.name = n;
    b.isSkill = true;
    b.actions = actions;
    b.description = QStringLiteral("A skill: %1.").arg(n);
    auto id = store.insert(b);
    if (!id)
        return id;
    if (Status c = tx.commit(); !c)
        return fail(c.error());
    emit changed();
    return id;
}

Status BehaviourService::removeSkill(const QString& name)
{
    auto all = behaviours();
    if (!all)
        return fail(all.error());
    int id = 0;
    for (const Behaviour& b : *all) {
        if (b.isSkill && b.name.compare(name, Qt::CaseInsensitive) == 0)
            id = b.id;
        for (const ActionPtr& a : b.actions)
            if (a->skillName().compare(name, Qt::CaseInsensitive) == 0 &&
                b.name.compare(name, Qt::CaseInsensitive) != 0)
                return fail(words::Behaviours::tr("the skill %1 is used by %2").arg(quoted(name), quoted(b.name)));
    }
    if (!id)
        return fail(words::Behaviours::tr("there is no skill called %1").arg(quoted(name)));
    if (Status s = BehaviourStore(m_db, m_house).remove(id); !s)
        return s;
    emit changed();
    return {};
}

Status BehaviourService::ensureBuiltInSkills()
{
    if (m_db.isReadOnly()) // shown as they are: a read-only database got its skills when it was written
        return {};
    BehaviourStore store(m_db, m_house);
    Transaction tx(m_db);
    if (!tx.started())
        return fail(tx.error());
    QList<Behaviour> wanted;
    Behaviour lower;
    lower.name = kLowerIfEmpty;
    lower.isSkill = true;
    lower.description = words::Behaviours::tr("Lowers the tray when nothing is on it.");
    auto empty = ConditionFactory::instance().create({{QStringLiteral("kind"), QStringLiteral("tray")},
                                                      {QStringLiteral("state"), QStringLiteral("empty")}},
                                                     m_house, QStringLiteral("built-in"));
    lower.preconditions << *empty;
    lower.actions << makeTray(false);
    Behaviour come;
    come.name = kComeToMe;
    come.isSkill = true;
    come.description = words::Behaviours::tr("Goes to the person and lowers the tray if it is empty.");
    come.actions << makeGoToPerson() << makeSkill(kLowerIfEmpty);
    wanted << lower << come;
    for (const Location& p : m_house.places()) {
        if (!p.robot)
            continue;
        Behaviour go;
        go.actions << makeMoveTo(p.id);
        go.name = go.actions.first()->text(m_house);
        go.isSkill = true;
        go.description = words::Behaviours::tr("Goes to the place %1.").arg(quoted(p.name));
        wanted << go;
    }
    for (const Behaviour& b : wanted) {
        if (store.idByName(b.name))
            continue;
        if (auto r = store.insert(b); !r)
            return fail(r.error());
    }
    if (Status c = tx.commit(); !c)
        return c;
    emit changed();
    return {};
}

} // namespace ts
