#include "core/behaviour/behaviourservice.h"

#include "core/behaviour/behaviourstore.h"
#include "core/behaviour/houseindex.h"
#include "core/behaviour/templates/templatekind.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"
#include "core/util/plaintext.h"
#include "core/util/words.h"

#include <QJsonDocument>
#include <QSet>
#include <QVariant>

namespace ts {

namespace {

QString compact(const QJsonObject& o)
{
    return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact));
}

QString idList(const QList<int>& ids)
{
    QStringList parts;
    for (int id : ids)
        parts << QString::number(id);
    return parts.join(QLatin1Char(','));
}

QList<int> parseIds(const QString& text)
{
    QList<int> ids;
    for (const QString& p : text.split(QLatin1Char(','), Qt::SkipEmptyParts))
        ids << p.toInt();
    return ids;
}

// Makes the group's semantic sensors inside the caller's transaction.
class StoreBuilder : public GroupBuilder
{
public:
    StoreBuilder(SensorStore& sensors, const HouseIndex& house) : m_sensors(sensors), m_house(house) {}
    Result<int> semantic(const QString& name, double initial, bool counter) override
    {
        int id = 0;
        for (int candidate = sensorid::kFirstTaught; candidate < sensorid::kFirstActivity && !id; ++candidate)
            if (!m_sensors.contains(candidate))
                id = candidate;
        if (!id)
            return fail(words::Behaviours::tr(
                            "there is no room for another taught sensor (ids %1 to %2 are all used)")
                            .arg(sensorid::kFirstTaught)
                            .arg(sensorid::kFirstActivity - 1));
        SensorDef d;
        d.id = id;
        d.name = name;
        d.kind = SensorKind::Semantic;
        d.type = counter ? QStringLiteral("counter") : QStringLiteral("state");
        d.initialValue = initial;
        d.activeWord = counter ? QString(QLatin1String("")) : QStringLiteral("True");
        d.inactiveWord = counter ? QString(QLatin1String("")) : QStringLiteral("False");
        if (Status s = m_sensors.define(d); !s)
            return fail(s.error());
        m_made << id;
        return id;
    }
    const HouseIndex& house() const override { return m_house; }
    Millis now() const override { return m_sensors.clock().now(); }
    QList<int> made() const { return m_made; }

private:
    SensorStore& m_sensors;
    const HouseIndex& m_house;
    QList<int> m_made;
};

} // namespace

BehaviourService::BehaviourService(Database& db, SensorStore& sensors, HouseIndex& house, QObject* parent)
    : QObject(parent), m_db(db), m_sensors(sensors), m_house(house)
{
}

QStringList BehaviourService::problems(const TemplateSpec& spec) const
{
    QStringList p;
    if (spec.name.trimmed().isEmpty())
        p << words::Behaviours::tr("the behaviour needs a name");
    else if (const QString why =
                 plaintext::nameProblem(spec.name, words::Behaviours::tr("the behaviour's name"));
             !why.isEmpty())
        p << why;
    if (spec.kind == TemplateSpec::Kind::Diary && !spec.text.trimmed().isEmpty())
        if (const QString why = plaintext::wordsProblem(spec.text); !why.isEmpty())
            p << why;
    if (spec.actions.isEmpty() && spec.kind != TemplateSpec::Kind::Diary)
        p << words::Behaviours::tr("there is no step for the robot to do");
    if (spec.priority < 0 || spec.priority > 1000)
        p << words::Behaviours::tr("the priority must be between 0 and 1000");
    for (const ActionPtr& a : spec.actions) {
        const QJsonObject o = a->toJson();
        if (a->kind() == QLatin1String("say"))
            if (const QString why = plaintext::wordsProblem(o.value(QStringLiteral("text")).toString());
                !why.isEmpty())
                p << why;
        if (o.contains(QStringLiteral("place"))) {
            const Location* l = m_house.location(o.value(QStringLiteral("place")).toInt());
            if (!l)
                p << words::Behaviours::tr("the place %1 is not in this house")
                         .arg(o.value(QStringLiteral("place")).toInt());
            else if (a->kind() == QLatin1String("move_to") && !l->robot)
                p << words::Behaviours::tr(
                         "the robot cannot go to the %1: it is not a place the robot may stand")
                         .arg(l->name);
        }
        if (!a->skillName().isEmpty() && !skillExists(a->skillName()))
            p << words::Behaviours::tr("there is no skill called %1").arg(quoted(a->skillName()));
    }
    if (const TemplateKind* t = templateKind(spec.kind))
        p << t->problems(spec, m_house);
    return p;
}

QStringList BehaviourService::render(const TemplateSpec& spec) const
{
    const TemplateKind* t = templateKind(spec.kind);
    return t ? t->render(spec, m_house) : QStringList();
}

Result<QList<UserBehaviour>> BehaviourService::userBehaviours() const
{
    auto q = m_db.run(QStringLiteral("SELECT id, name, spec, enabled, created_at, updated_at, sensor_ids"
                                     " FROM user_behaviours ORDER BY id"));
    if (!q)
        return fail(q.error());
    QList<UserBehaviour> out;
    while (q->next()) {
        UserBehaviour u;
        u.id = q->value(0).toInt();
        u.name = q->value(1).toString();
        u.stored = QJsonDocument::fromJson(q->value(2).toString().toUtf8()).object();
        auto spec = TemplateSpec::fromJson(u.stored, m_house);
        if (spec) {
            u.spec = *spec;
        } else {
            u.spec.name = u.name;
            u.unreadable = spec.error();
        }
        u.enabled = q->value(3).toInt() != 0;
        u.createdAt = q->value(4).toLongLong();
        u.updatedAt = q->value(5).toLongLong();
        u.sensorIds = parseIds(q->value(6).toString());
        out << u;
    }
    auto b = m_db.run(
        QStringLiteral("SELECT user_behaviour_id, id FROM behaviours WHERE user_behaviour_id IS NOT NULL"
                       " ORDER BY id"));
    if (!b)
        return fail(b.error());
    while (b->next())
        for (UserBehaviour& u : out)
            if (u.id == b->value(0).toInt())
                u.behaviourIds << b->value(1).toInt();
    return out;
}

Result<UserBehaviour> BehaviourService::userBehaviour(int id) const
{
    auto all = userBehaviours();
    if (!all)
        return fail(all.error());
    for (const UserBehaviour& u : *all)
        if (u.id == id)
            return u;
    return fail(words::Behaviours::tr("there is no behaviour %1").arg(id));
}

// Generates and saves the group of user behaviour `id` (inside the caller's transaction).
static Status saveGroup(Database& db, SensorStore& sensors, const HouseIndex& house, int id,
                        const TemplateSpec& spec, bool enabled)
{
    StoreBuilder builder(sensors, house);
    auto group = templateKind(spec.kind)->generate(spec, builder);
    if (!group)
        return fail(group.error());
    BehaviourStore store(db, house);
    for (Behaviour b : *group) {
        b.userBehaviourId = id;
        b.enabled = enabled;
        auto r = store.insert(b);
        if (!r)
            return fail(r.error());
    }
    auto q = db.run(QStringLiteral("UPDATE user_behaviours SET sensor_ids = ? WHERE id = ?"),
                    {idList(builder.made()), id});
    if (!q)
        return fail(q.error());
    return {};
}

static Status removeGroup(Database& db, SensorStore& sensors, int id)
{
    auto q = db.run(QStringLiteral("SELECT sensor_ids FROM user_behaviours WHERE id = ?"), {id});
    if (!q || !q->next())
        return fail(words::Behaviours::tr("there is no behaviour %1").arg(id));
    const QList<int> ids = parseIds(q->value(0).toString());
    q->finish();
    if (auto d = db.run(QStringLiteral("DELETE FROM behaviours WHERE user_behaviour_id = ?"), {id}); !d)
        return fail(d.error());
    for (int s : ids)
        if (sensors.contains(s))
            if (Status r = sensors.remove(s); !r)
                return r;
    return {};
}

Status BehaviourService::announce(const Status& saved)
{
    if (saved)
        emit changed();
    return saved;
}

Result<int> BehaviourService::create(const TemplateSpec& spec)
{
    if (const QStringList p = problems(spec); !p.isEmpty())
        return fail(p.join(QStringLiteral("; ")));
    const Millis now = m_sensors.clock().now();
    int id = 0;
    const Status saved = m_sensors.changeTogether([&]() -> Status {
        auto q =
            m_db.run(QStringLiteral(
                         "INSERT INTO user_behaviours (name, template, spec, enabled, created_at, updated_at)"
                         " VALUES (?,?,?,1,?,?)"),
                     {spec.name, templateKindName(spec.kind), compact(spec.toJson()), now, now});
        if (!q) {
            auto same = m_db.run(QStringLiteral("SELECT 1 FROM user_behaviours WHERE name = ?"), {spec.name});
            return fail(
                same && same->next()
                    ? words::Behaviours::tr("there is already a behaviour called %1").arg(quoted(spec.name))
                    : q.error());
        }
        id = q->lastInsertId().toInt();
        return saveGroup(m_db, m_sensors, m_house, id, spec, true);
    });
    if (!announce(saved))
        return fail(saved.error());
    return id;
}

Status BehaviourService::update(int id, const TemplateSpec& spec)
{
    if (const QStringList p = problems(spec); !p.isEmpty())
        return fail(p.join(QStringLiteral("; ")));
    auto old = userBehaviour(id);
    if (!old)
        return fail(old.error());
    if (auto same = m_db.run(QStringLiteral("SELECT 1 FROM user_behaviours WHERE name = ? AND id != ?"),
                             {spec.name, id});
        same && same->next())
        return fail(words::Behaviours::tr("there is already a behaviour called %1").arg(quoted(spec.name)));
    return announce(m_sensors.changeTogether([&]() -> Status {
        if (Status s = removeGroup(m_db, m_sensors, id); !s)
            return s;
        auto q = m_db.run(
            QStringLiteral("UPDATE user_behaviours SET name = ?, template = ?, spec = ?, updated_at = ?"
                           " WHERE id = ?"),
            {spec.name, templateKindName(spec.kind), compact(spec.toJson()), m_sensors.clock().now(), id});
        if (!q)
            return fail(words::Behaviours::tr("the behaviour could not be renamed to %1: %2")
                            .arg(quoted(spec.name), q.error()));
        return saveGroup(m_db, m_sensors, m_house, id, spec, old->enabled);
    }));
}

Status BehaviourService::remove(int id)
{
    return announce(m_sensors.changeTogether([&]() -> Status {
        if (Status s = removeGroup(m_db, m_sensors, id); !s)
            return s;
        if (auto q = m_db.run(QStringLiteral("DELETE FROM user_behaviours WHERE id = ?"), {id}); !q)
            return fail(q.error());
        return {};
    }));
}

Status BehaviourService::setEnabled(int id, bool enabled)
{
    return announce(m_sensors.changeTogether([&]() -> Status {
        auto q = m_db.run(QStringLiteral("UPDATE user_behaviours SET enabled = ? WHERE id = ?"),
                          {enabled ? 1 : 0, id});
        if (!q)
            return fail(q.error());
        if (q->numRowsAffected() == 0)
            return fail(words::Behaviours::tr("there is no behaviour %1").arg(id));
        if (auto b = m_db.run(QStringLiteral("UPDATE behaviours SET enabled = ? WHERE user_behaviour_id = ?"),
                              {enabled ? 1 : 0, id});
            !b)
            return fail(b.error());
        return {};
    }));
}

Status BehaviourService::acknowledge(int id)
{
    auto u = userBehaviour(id);
    if (!u)
        return fail(u.error());
    for (int s : u->sensorIds)
        if (const SensorState* st = m_sensors.find(s);
            st && st->name.endsWith(QStringLiteral(": Cond-Remind-again")))
            if (auto r = m_sensors.set(s, 0); !r)
                return fail(r.error());
    return {};
}

Result<QList<Behaviour>> BehaviourService::behaviours() const
{
    return BehaviourStore(m_db, m_house).loadAll();
}

Result<QList<Behaviour>> BehaviourService::generatedBehaviours(int userBehaviourId) const
{
    auto all = behaviours();
    if (!all)
        return all;
    QList<Behaviour> out;
    for (const Behaviour& b : *all)
        if (b.userBehaviourId == userBehaviourId)
            out << b;
    return out;
}

Status BehaviourService::setPriority(int behaviourId, int priority)
{
    if (priority < 0 || priority > 1000)
        return fail(words::Behaviours::tr("the priority must be between 0 and 1000"));
    auto q =
        m_db.run(QStringLiteral("UPDATE behaviours SET priority = ? WHERE id = ?"), {priority, behaviourId});
    if (!q)
        return fail(q.error());
    if (q->numRowsAffected() == 0)
        return fail(words::Behaviours::tr("there is no behaviour %1").arg(behaviourId));
    emit changed();
    return {};
}

Status BehaviourService::setInterruptible(int behaviourId, bool interruptible)
{
    auto q = m_db.run(QStringLiteral("UPDATE behaviours SET interruptible = ? WHERE id = ?"),
                      {interruptible ? 1 : 0, behaviourId});
    if (!q)
        return fail(q.error());
    if (q->numRowsAffected() == 0)
        return fail(words::Behaviours::tr("there is no behaviour %1").arg(behaviourId));
    emit changed();
    return {};
}

Status BehaviourService::setOncePerOccasion(int behaviourId, bool once)
{
    auto q = m_db.run(QStringLiteral("UPDATE behaviours SET once_per_occasion = ? WHERE id = ?"),
                      {once ? 1 : 0, behaviourId});
    if (!q)
        return fail(q.error());
    if (q->numRowsAffected() == 0)
        return fail(words::Behaviours::tr("there is no behaviour %1").arg(behaviourId));
    emit changed();
    return {};
}

Result<int> BehaviourService::addBehaviour(const Behaviour& behaviour)
{
    if (const QString why =
            plaintext::nameProblem(behaviour.name, words::Behaviours::tr("the behaviour's name"));
        !why.isEmpty())
        return fail(why);
    if (behaviour.priority < 0 || behaviour.priority > 1000)
        return fail(words::Behaviours::tr("the priority must be between 0 and 1000"));
    for (const ActionPtr& a : behaviour.actions)
        if (a->kind() == QLatin1String("say"))
            if (const QString why =
                    plaintext::wordsProblem(a->toJson().value(QStringLiteral("text")).toString());
                !why.isEmpty())
                return fail(why);

    for (const ActionPtr& a : behaviour.actions)
        if (!a->skillName().isEmpty() && !skillExists(a->skillName()))
            return fail(words::Behaviours::tr("there is no skill called %1").arg(quoted(a->skillName())));
    auto r = BehaviourStore(m_db, m_house).insert(behaviour);
    if (r)
        emit changed();
    return r;
}

} // namespace ts
