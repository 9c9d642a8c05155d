#include "core/learning/activitystore.h"

#include "core/util/plaintext.h"
#include "core/util/words.h"

namespace ts::learn {

ActivityStore::ActivityStore(Database& db, SensorStore& sensors) : m_db(db), m_sensors(sensors) {}

QList<Activity> ActivityStore::all() const
{
    QList<Activity> out;
    auto q = m_db.run(QStringLiteral(
        "SELECT id, name, COALESCE(parent_id, 0), COALESCE(sensor_id, 0) FROM activities ORDER BY id"));
    if (!q)
        return out;
    while (q->next())
        out.append(
            {q->value(0).toInt(), q->value(1).toString(), q->value(2).toInt(), q->value(3).toInt(), 1});
    // Depth from the parent links (parents may have larger ids after a rename-free move; loop until fixed).
    for (Activity& a : out) {
        int depth = 1, parent = a.parentId;
        while (parent && depth <= kMaxActivityDepth + 1) {
            ++depth;
            int next = 0;
            for (const Activity& p : out)
                if (p.id == parent)
                    next = p.parentId;
            parent = next;
        }
        a.depth = depth;
    }
    return out;
}

std::optional<Activity> ActivityStore::find(int id) const
{
    for (const Activity& a : all())
        if (a.id == id)
            return a;
    return std::nullopt;
}

std::optional<Activity> ActivityStore::findByName(const QString& name) const
{
    for (const Activity& a : all())
        if (a.name.compare(name.trimmed(), Qt::CaseInsensitive) == 0)
            return a;
    return std::nullopt;
}

QList<int> ActivityStore::withDescendants(int id) const
{
    const QList<Activity> list = all();
    QList<int> out{id};
    for (qsizetype i = 0; i < out.size(); ++i)
        for (const Activity& a : list)
            if (a.parentId == out[i] && !out.contains(a.id))
                out.append(a.id);
    return out;
}

QList<int> ActivityStore::ancestors(int id) const
{
    const QList<Activity> list = all();
    QList<int> out;
    int current = id;
    for (int guard = 0; guard < kMaxActivityDepth + 1; ++guard) {
        int parent = 0;
        for (const Activity& a : list)
            if (a.id == current)
                parent = a.parentId;
        if (!parent)
            break;
        out.append(parent);
        current = parent;
    }
    return out;
}

QString ActivityStore::nameProblem(const QString& name)
{
    const QString trimmed = name.trimmed();
    if (trimmed.isEmpty())
        return words::Learning::tr("Please give the activity a name, such as \"Preparing food\".");
    if (trimmed.size() > kMaxActivityName)
        return words::Learning::tr(
                   "That name is too long (%1 letters). Please use a few words, at most %2 letters.")
            .arg(trimmed.size())
            .arg(kMaxActivityName);
    if (plaintext::hasUnshowable(trimmed))
        return words::Learning::tr(
            "That name has a character that cannot be shown (such as a NUL or a control "
            "character). Please type it again.");
    if (plaintext::hasInvisible(trimmed))
        return words::Learning::tr(
            "That name has an invisible character or one that turns the writing around "
            "(such as a zero-width space or a right-to-left override). Please type it again.");
    return {};
}

Status ActivityStore::checkName(const QString& name, int except) const
{
    if (const QString why = nameProblem(name); !why.isEmpty())
        return fail(why);
    if (auto other = findByName(name); other && other->id != except)
        return fail(
            words::Learning::tr("There is already an activity called \"%1\". Please choose another name.")
                .arg(other->name));
    if (int clash = m_sensors.idByName(name.trimmed()); clash && clash != except) {
        const SensorState* s = m_sensors.find(clash);
        if (s && s->kind != SensorKind::Activity)
            return fail(
                words::Learning::tr("\"%1\" is already the name of a sensor. Please choose another name.")
                    .arg(name.trimmed()));
    }
    return {};
}

Result<Activity> ActivityStore::create(const QString& rawName, int parentId)
{
    const QString name = rawName.trimmed();
    if (Status s = checkName(name, 0); !s)
        return fail(s.error());
    int depth = 1;
    if (parentId) {
        const auto parent = find(parentId);
        if (!parent)
            return fail(words::Learning::tr("The activity to put \"%1\" inside no longer exists.").arg(name));
        depth = parent->depth + 1;
        if (depth > kMaxActivityDepth)
            return fail(
                words::Learning::tr(
                    "Activities can be nested only three levels deep; \"%1\" would be a fourth level.")
                    .arg(name));
    }
    const int sensorId = m_sensors.freeId(sensorid::kFirstActivity, sensorid::kLastActivity);
    if (!sensorId)
        return fail(words::Learning::tr(
            "There is no room for another activity; please delete one you no longer need."));
    SensorDef def;
    def.id = sensorId;
    def.name = name;
    def.kind = SensorKind::Activity;
    def.type = QStringLiteral("activity");
    def.activeWord = QStringLiteral("True");
    def.inactiveWord = QStringLiteral("False");
    int id = 0;
    const Status saved = m_sensors.changeTogether([&]() -> Status {
        if (Status s = m_sensors.define(def); !s)
            return s;
        auto q = m_db.run(
            QStringLiteral(
                "INSERT INTO activities (name, parent_id, sensor_id, created_at) VALUES (?, ?, ?, ?)"),
            {name, parentId ? QVariant(parentId) : QVariant(), sensorId, m_sensors.clock().now()});
        if (!q)
            return fail(q.error());
        id = q->lastInsertId().toInt();
        return {};
    });
    if (!saved)
        return fail(saved.error());
    return Activity{id, name, parentId, sensorId, depth};
}

Status ActivityStore::rename(int id, const QString& rawName)
{
    const QString name = rawName.trimmed();
    const auto a = find(id);
    if (!a)
        return fail(words::Learning::tr("That activity no longer exists."));
    if (Status s = checkName(name, id); !s)
        return s;
    return m_sensors.changeTogether([&]() -> Status {
        if (auto q = m_db.run(QStringLiteral("UPDATE activities SET name = ? WHERE id = ?"), {name, id}); !q)
            return fail(q.error());
        if (const SensorState* s = m_sensors.find(a->sensorId)) {
            SensorDef def;
            def.id = s->id;
            def.name = name;
            def.kind = SensorKind::Activity;
            def.type = s->type;
            def.activeWord = s->activeWord;
            def.inactiveWord = s->inactiveWord;
            if (Status st = m_sensors.define(def); !st)
                return st;
        }
        return {};
    });
}

Status ActivityStore::remove(int id)
{
    const QList<int> ids = withDescendants(id);
    if (!find(id))
        return fail(words::Learning::tr("That activity no longer exists."));
    QList<int> sensorIds;
    for (int i : ids)
        if (auto a = find(i); a && a->sensorId)
            sensorIds << a->sensorId;
    return m_sensors.changeTogether([&]() -> Status {
        for (int i : ids) {
            for (const char* sql :
                 {"DELETE FROM sample_labels WHERE activity_id = ?",
                  "DELETE FROM models WHERE activity_id = ?", "DELETE FROM activities WHERE id = ?"})
                if (auto q = m_db.run(QString::fromLatin1(sql), {i}); !q)
                    return fail(q.error());
        }
        for (int s : sensorIds)
            if (m_sensors.contains(s))
                if (Status st = m_sensors.remove(s); !st)
                    return st;
        return {};
    });
}

} // namespace ts::learn
