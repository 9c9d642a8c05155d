#include "core/behaviour/behaviourstore.h"

#include "core/behaviour/actionfactory.h"
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/houseindex.h"
#include "core/store/database.h"
#include "core/util/words.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QVariant>

namespace ts {

namespace {

QString compact(const QJsonObject& o)
{
    return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact));
}

QJsonObject parseObject(const QString& text)
{
    return QJsonDocument::fromJson(text.toUtf8()).object();
}

} // namespace

BehaviourStore::BehaviourStore(Database& db, const HouseIndex& house) : m_db(db), m_house(house) {}

Result<QList<Behaviour>> BehaviourStore::loadAll(QList<UnavailableBehaviour>* unavailable) const
{
    auto q = m_db.run(
        QStringLiteral("SELECT id, name, user_behaviour_id, priority, interruptible, enabled, is_skill,"
                       " description, once_per_occasion FROM behaviours ORDER BY id"));
    if (!q)
        return fail(q.error());
    QList<Behaviour> out;
    QHash<int, int> index;
    while (q->next()) {
        Behaviour b;
        b.id = q->value(0).toInt();
        b.name = q->value(1).toString();
        b.userBehaviourId = q->value(2).toInt();
        b.priority = q->value(3).toInt();
        b.interruptible = q->value(4).toInt() != 0;
        b.enabled = q->value(5).toInt() != 0;
        b.isSkill = q->value(6).toInt() != 0;
        b.description = q->value(7).toString();
        b.oncePerOccasion = q->value(8).toInt() != 0;
        index.insert(b.id, int(out.size()));
        out.append(b);
    }
    QSet<int> broken;
    QHash<int, QString> reasons;
    auto pre = m_db.run(
        QStringLiteral("SELECT behaviour_id, ord, spec FROM preconditions ORDER BY behaviour_id, ord"));
    if (!pre)
        return fail(pre.error());
    while (pre->next()) {
        const int id = pre->value(0).toInt();
        if (!index.contains(id) || broken.contains(id))
            continue;
        Behaviour& b = out[index.value(id)];
        auto c = ConditionFactory::instance().create(
            parseObject(pre->value(2).toString()), m_house,
            QStringLiteral("preconditions[%1]").arg(pre->value(1).toInt()));
        if (!c) {
            broken.insert(id);
            reasons.insert(id, c.error());
            continue;
        }
        b.preconditions.append(*c);
    }
    auto act =
        m_db.run(QStringLiteral("SELECT behaviour_id, ord, spec FROM actions ORDER BY behaviour_id, ord"));
    if (!act)
        return fail(act.error());
    while (act->next()) {
        const int id = act->value(0).toInt();
        if (!index.contains(id) || broken.contains(id))
            continue;
        Behaviour& b = out[index.value(id)];
        auto a = ActionFactory::instance().create(parseObject(act->value(2).toString()), m_house,
                                                  QStringLiteral("actions[%1]").arg(act->value(1).toInt()));
        if (!a) {
            broken.insert(id);
            reasons.insert(id, a.error());
            continue;
        }
        b.actions.append(*a);
    }
    QList<Behaviour> good;
    for (const Behaviour& b : out) {
        if (!broken.contains(b.id)) {
            good.append(b);
        } else if (unavailable) {
            unavailable->append({b.id, b.name, reasons.value(b.id)});
        }
    }
    return good;
}

Result<Behaviour> BehaviourStore::load(int id) const
{
    QList<UnavailableBehaviour> bad;
    auto all = loadAll(&bad);
    if (!all)
        return fail(all.error());
    for (const Behaviour& b : *all)
        if (b.id == id)
            return b;
    for (const UnavailableBehaviour& u : bad)
        if (u.id == id)
            return fail(
                words::Behaviours::tr("the behaviour %1 cannot be used: %2").arg(quoted(u.name), u.reason));
    return fail(words::Behaviours::tr("there is no behaviour %1").arg(id));
}

Result<int> BehaviourStore::insert(const Behaviour& b)
{
    if (b.name.trimmed().isEmpty())
        return fail(words::Behaviours::tr("a behaviour needs a name"));
    if (idByName(b.name))
        return fail(words::Behaviours::tr("there is already a behaviour called %1").arg(quoted(b.name)));
    // A part that could not be made (a template's condition that did not read back) is refused here
    // rather than followed into a crash.
    for (const ConditionPtr& c : b.preconditions)
        if (!c)
            return fail(
                words::Behaviours::tr("the behaviour %1 could not be made: one of its conditions is missing")
                    .arg(quoted(b.name)));
    for (const ActionPtr& a : b.actions)
        if (!a)
            return fail(
                words::Behaviours::tr("the behaviour %1 could not be made: one of its steps is missing")
                    .arg(quoted(b.name)));
    Transaction tx(m_db);
    if (!tx.started())
        return fail(tx.error());
    auto q = m_db.run(
        QStringLiteral("INSERT INTO behaviours (name, user_behaviour_id, priority, interruptible, enabled,"
                       " is_skill, description, once_per_occasion) VALUES (?,?,?,?,?,?,?,?)"),
        {b.name, b.userBehaviourId ? QVariant(b.userBehaviourId) : QVariant(), b.priority,
         b.interruptible ? 1 : 0, b.enabled ? 1 : 0, b.isSkill ? 1 : 0,
         b.description.isNull() ? QStringLiteral("") : b.description, b.oncePerOccasion ? 1 : 0});
    if (!q)
        return fail(
            words::Behaviours::tr("the behaviour %1 could not be saved: %2").arg(quoted(b.name), q.error()));
    const int id = q->lastInsertId().toInt();
    for (int i = 0; i < b.preconditions.size(); ++i) {
        const Condition& c = *b.preconditions.at(i);
        auto p =
            m_db.run(QStringLiteral(
                         "INSERT INTO preconditions (behaviour_id, ord, spec, text, sql) VALUES (?,?,?,?,?)"),
                     {id, i, compact(c.toJson()), c.text(m_house), c.sql().display()});
        if (!p)
            return fail(p.error());
    }
    for (int i = 0; i < b.actions.size(); ++i) {
        const Action& a = *b.actions.at(i);
        auto p = m_db.run(
            QStringLiteral("INSERT INTO actions (behaviour_id, ord, spec, text, wait) VALUES (?,?,?,?,?)"),
            {id, i, compact(a.toJson()), a.text(m_house), a.waits() ? 1 : 0});
        if (!p)
            return fail(p.error());
    }
    if (Status c = tx.commit(); !c)
        return fail(c.error());
    return id;
}

Status BehaviourStore::remove(int id)
{
    auto q = m_db.run(QStringLiteral("DELETE FROM behaviours WHERE id = ?"), {id});
    if (!q)
        return fail(q.error());
    return {};
}

Status BehaviourStore::setFlags(int id, int priority, bool interruptible, bool enabled)
{
    auto q = m_db.run(
        QStringLiteral("UPDATE behaviours SET priority = ?, interruptible = ?, enabled = ? WHERE id = ?"),
        {priority, interruptible ? 1 : 0, enabled ? 1 : 0, id});
    if (!q)
        return fail(q.error());
    if (q->numRowsAffected() == 0)
        return fail(words::Behaviours::tr("there is no behaviour %1").arg(id));
    return {};
}

int BehaviourStore::idByName(const QString& name) const
{
    auto q = m_db.run(QStringLiteral("SELECT id FROM behaviours WHERE name = ?"), {name.trimmed()});
    return q && q->next() ? q->value(0).toInt() : 0;
}

} // namespace ts
