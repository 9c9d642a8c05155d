// BehaviourService: skills (the paper's scaffolding). A skill is a behaviour with is_skill set; the
// built-in ones are made from the house's robot places. Saving refuses a cycle of skills.
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/behaviourstore.h"
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/houseindex.h"
#include "core/store/database.h"
#include "core/util/plaintext.h"
#include "core/util/words.h"

#include <QHash>
#include <QJsonDocument>
#include <QSet>
#include <algorithm>

namespace ts {

namespace {

// The built-in skills' names are stored (skills are found by name); they are shown translated
// (skillDisplayName).
const QString kComeToMe = QStringLiteral(QT_TRANSLATE_NOOP("ts::Skills", "come to me"));
const QString kLowerIfEmpty =
    QStringLiteral(QT_TRANSLATE_NOOP("ts::Skills", "lower the tray if it is empty"));

// A built-in "go to" skill's stored name: made from the house file's names, never the labels, and never
// translated, so it is the same whatever the language (skills are found by name; action text() shows
// the labels). A translated name made a second set of skills at each start in another language.
bool isRoomPlace(const QString& name)
{
    return name.startsWith(QStringLiteral("In the "), Qt::CaseInsensitive);
}

/// The place's name as a "go to" skill's name holds it ("Kitchen" for "In the Kitchen").
QString placeWord(const HouseIndex& house, int placeId)
{
    const QString name = house.locationName(placeId);
    return isRoomPlace(name) ? name.mid(7) : name;
}

QString goToSkillName(const HouseIndex& house, int placeId)
{
    const QString word = placeWord(house, placeId);
    return isRoomPlace(house.locationName(placeId)) ? QStringLiteral("go into the %1").arg(word)
                                                    : QStringLiteral("go to the %1").arg(word);
}

/// The names any behaviour's steps call, and the text of every taught behaviour (a skill named there
/// is in use even if the behaviour made from it cannot be read now).
struct SkillUse
{
    QSet<QString> called; ///< skillKey()s
    QStringList specs;
};

SkillUse skillUse(Database& db, const QList<Behaviour>& all)
{
    SkillUse u;
    for (const Behaviour& b : all)
        for (const ActionPtr& a : b.actions)
            if (!a->skillName().isEmpty())
                u.called.insert(skillKey(a->skillName()));
    auto q = db.run(QStringLiteral("SELECT spec FROM user_behaviours"));
    while (q && q->next())
        u.specs << q->value(0).toString();
    return u;
}

QString chainText(const QStringList& chain)
{
    QString text = quoted(chain.at(0));
    for (int i = 1; i < chain.size(); ++i)
        text += (i == 1 ? words::Behaviours::tr(" runs ") : words::Behaviours::tr(", which runs ")) +
                quoted(chain.at(i));
    return text;
}

} // namespace

QString skillGraphProblem(const QHash<QString, QStringList>& calls, const QStringList& starts)
{
    // One depth-first walk over the whole graph, each skill visited once (linear in skills and
    // calls): a skill met again while it is on the path is a cycle; the longest chain below each
    // skill is remembered, so a chain deeper than the executor runs is refused here, when it is saved.
    enum Mark { Unseen, OnPath, Done };
    QHash<QString, Mark> mark;
    QHash<QString, int> depth;     // skills in the longest chain starting at this one, itself included
    QHash<QString, QString> shown; // lower-case name -> as written
    struct Frame
    {
        QString name;
        int next = 0;
    };
    for (const QString& start : starts) {
        if (mark.value(skillKey(start)) == Done)
            continue;
        QList<Frame> path{{skillKey(start), 0}};
        shown.insert(skillKey(start), start);
        mark[skillKey(start)] = OnPath;
        while (!path.isEmpty()) {
            Frame& f = path.last();
            const QStringList& next = calls.value(f.name);
            if (f.next < next.size()) {
                const QString called = next.at(f.next++);
                const QString key = skillKey(called);
                if (!shown.contains(key))
                    shown.insert(key, called);
                const Mark m = mark.value(key);
                if (m == OnPath) {
                    QStringList chain;
                    bool in = false;
                    for (const Frame& p : path) {
                        in = in || p.name == key;
                        if (in)
                            chain << shown.value(p.name);
                    }
                    chain << called;
                    return words::Behaviours::tr("the skill would run itself for ever: %1")
                        .arg(chainText(chain));
                }
                if (m == Unseen) {
                    mark[key] = OnPath;
                    path.append({key, 0});
                }
                continue;
            }
            int d = 1;
            for (const QString& called : next)
                d = std::max(d, depth.value(skillKey(called)) + 1);
            depth.insert(f.name, d);
            mark[f.name] = Done;
            if (d > kMaxSkillChain) {
                QStringList chain{shown.value(f.name)};
                QString at = f.name;
                while (chain.size() < 4) {
                    QString deepest;
                    for (const QString& called : calls.value(at))
                        if (depth.value(skillKey(called)) + 1 == depth.value(at))
                            deepest = called;
                    if (deepest.isEmpty())
                        break;
                    chain << deepest;
                    at = skillKey(deepest);
                }
                return words::Behaviours::tr(
                           "skills may run other skills at most %1 deep, but %2 … goes %3 deep")
                    .arg(kMaxSkillChain)
                    .arg(chainText(chain))
                    .arg(d);
            }
            path.removeLast();
        }
    }
    return {};
}

QSet<QString> BehaviourService::builtInSkillNames() const
{
    QSet<QString> names{kComeToMe, kLowerIfEmpty};
    for (const Location& p : m_house.places())
        if (p.robot)
            names.insert(goToSkillName(m_house, p.id));
    return names;
}

bool BehaviourService::skillExists(const QString& name) const
{
    // Compared here rather than by SQLite's NOCASE, which folds only ASCII letters.
    auto q = m_db.run(QStringLiteral("SELECT name FROM behaviours WHERE is_skill = 1"));
    while (q && q->next())
        if (skillKey(q->value(0).toString()) == skillKey(name))
            return true;
    return false;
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
    auto ids = saveSkills({{name, actions, {}}});
    if (!ids)
        return fail(ids.error());
    return ids->first();
}

Result<QList<int>> BehaviourService::saveSkills(const QList<NamedSkill>& list)
{
    // Everything is read once and checked once, so a file of thousands of skills that run each
    // other is saved in time linear in its size.
    auto at = [](const NamedSkill& s, const QString& why) {
        return fail(s.where.isEmpty() ? why : s.where + QStringLiteral(": ") + why);
    };
    auto existing = skills();
    if (!existing)
        return fail(existing.error());
    QHash<QString, int> saved; // lower-case name -> id
    QHash<QString, QStringList> calls;
    for (const Behaviour& s : *existing) {
        saved.insert(skillKey(s.name), s.id);
        for (const ActionPtr& a : s.actions)
            if (!a->skillName().isEmpty())
                calls[skillKey(s.name)] << a->skillName();
    }
    QHash<QString, int> inList;
    QStringList names;
    for (int i = 0; i < list.size(); ++i) {
        const QString n = list.at(i).name.trimmed();
        if (n.isEmpty())
            return at(list.at(i), words::Behaviours::tr("the skill needs a name"));
        if (const QString why = plaintext::nameProblem(n, words::Behaviours::tr("the skill's name"));
            !why.isEmpty())
            return at(list.at(i), why);
        if (list.at(i).actions.isEmpty())
            return at(list.at(i), words::Behaviours::tr("there is no step in the skill %1").arg(quoted(n)));
        if (inList.contains(skillKey(n)))
            return at(list.at(i), words::Behaviours::tr("there are two skills called %1").arg(quoted(n)));
        inList.insert(skillKey(n), i);
        names << n;
        calls.remove(skillKey(n)); // a skill saved again runs its new steps
    }
    for (int i = 0; i < list.size(); ++i) {
        for (const ActionPtr& a : list.at(i).actions) {
            const QString called = a->skillName();
            if (called.isEmpty())
                continue;
            if (!inList.contains(skillKey(called)) && !saved.contains(skillKey(called)))
                return at(list.at(i),
                          words::Behaviours::tr("there is no skill called %1").arg(quoted(called)));
            calls[skillKey(names.at(i))] << called;
        }
    }
    if (const QString why = skillGraphProblem(calls, names); !why.isEmpty())
        return fail(why);
    BehaviourStore store(m_db, m_house);
    Transaction tx(m_db);
    if (!tx.started())
        return fail(tx.error());
    QList<int> ids;
    for (int i = 0; i < list.size(); ++i) {
        const QString& n = names.at(i);
        if (const int old = store.idByName(n)) {
            if (!saved.contains(skillKey(n)) || saved.value(skillKey(n)) != old)
                return at(list.at(i),
                          words::Behaviours::tr("there is already a behaviour called %1").arg(quoted(n)));
            if (Status r = store.remove(old); !r)
                return fail(r.error());
        }
        Behaviour b;
        b.name = n;
        b.isSkill = true;
        b.actions = list.at(i).actions;
        b.description = QStringLiteral("A skill: %1.").arg(n);
        auto id = store.insert(b);
        if (!id)
            return at(list.at(i), id.error());
        ids << *id;
    }
    if (Status c = tx.commit(); !c)
        return fail(c.error());
    emit changed();
    return ids;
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
                return fail(
                    words::Behaviours::tr("the skill %1 is used by %2").arg(quoted(name), quoted(b.name)));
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
    auto empty = ConditionFactory::instance().create(conditionjson::tray(QStringLiteral("empty")), m_house,
                                                     QStringLiteral("built-in"));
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
        go.name = goToSkillName(m_house, p.id);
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
    if (Status s = removeTranslatedCopies(store); !s)
        return s;
    if (Status c = tx.commit(); !c)
        return c;
    emit changed();
    return {};
}

Status BehaviourService::removeTranslatedCopies(BehaviourStore& store)
{
    // Earlier versions named the built-in "go to" skills in the language of the day, so each start in
    // another language added a set ("zu Kitchen Entrance fahren" beside "go to the Kitchen Entrance").
    // Such a copy goes only when it is certainly one: a skill nobody taught, of exactly one step that
    // goes to a robot place, named with that place's name, and called by nothing (a behaviour taught
    // with it keeps it).
    auto all = store.loadAll();
    if (!all)
        return fail(all.error());
    const SkillUse use = skillUse(m_db, *all);
    QHash<QString, int> builtInFor; // the move_to step's JSON -> its place
    for (const Location& p : m_house.places())
        if (p.robot)
            builtInFor.insert(QString::fromUtf8(QJsonDocument(makeMoveTo(p.id)->toJson()).toJson()), p.id);
    for (const Behaviour& b : *all) {
        if (!b.isSkill || b.userBehaviourId || b.actions.size() != 1)
            continue;
        const auto place =
            builtInFor.find(QString::fromUtf8(QJsonDocument(b.actions.first()->toJson()).toJson()));
        if (place == builtInFor.end())
            continue;
        const QString own = goToSkillName(m_house, *place);
        const QString placeName = placeWord(m_house, *place);
        if (skillKey(b.name) == skillKey(own) || !b.name.contains(placeName) || !store.idByName(own) ||
            use.called.contains(skillKey(b.name)) ||
            std::any_of(use.specs.begin(), use.specs.end(),
                        [&](const QString& spec) { return spec.contains(b.name); }))
            continue;
        if (Status s = store.remove(b.id); !s)
            return s;
    }
    return {};
}

} // namespace ts
