// BehaviourService: the JSON export and import of behaviours (docs/behaviour-format.md). User
// behaviours travel as their template and fields, by name, and are generated again on import;
// skills and technical behaviours travel as conditions and actions; generated behaviours are written
// for reference (with their SQL) and not imported.
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/houseindex.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"
#include "core/util/jsonfile.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

namespace ts {

namespace {

const QString kFormat = QStringLiteral("teachshow-behaviours");

QJsonObject behaviourJson(const Behaviour& b, const HouseIndex& house, bool withSql)
{
    QJsonArray conds, acts;
    for (const ConditionPtr& c : b.preconditions) {
        QJsonObject o = c->toJson(&house);
        if (withSql) {
            o.insert(QStringLiteral("text"), c->text(house));
            o.insert(QStringLiteral("sql"), c->sql().display());
        }
        conds.append(o);
    }
    for (const ActionPtr& a : b.actions)
        acts.append(a->toJson(&house));
    QJsonObject o{{QStringLiteral("name"), b.name},
                  {QStringLiteral("conditions"), conds},
                  {QStringLiteral("actions"), acts}};
    if (!b.isSkill) {
        o.insert(QStringLiteral("priority"), b.priority);
        o.insert(QStringLiteral("interruptible"), b.interruptible);
        o.insert(QStringLiteral("enabled"), b.enabled);
        o.insert(QStringLiteral("once_per_occasion"), b.oncePerOccasion);
    }
    if (!b.description.isEmpty())
        o.insert(QStringLiteral("description"), b.description);
    return o;
}

} // namespace

Result<QByteArray> BehaviourService::exportJson() const
{
    auto users = userBehaviours();
    if (!users)
        return fail(users.error());
    auto all = behaviours();
    if (!all)
        return fail(all.error());
    QJsonArray u, skillList, technical, generated;
    QHash<int, QString> userNames;
    for (const UserBehaviour& ub : *users) {
        // One that no longer reads goes out as it was stored: an export never invents an empty one.
        QJsonObject o = ub.unreadable.isEmpty() ? ub.spec.toJson(&m_house) : ub.stored;
        o.insert(QStringLiteral("enabled"), ub.enabled);
        u.append(o);
        userNames.insert(ub.id, ub.name);
    }
    for (const Behaviour& b : *all) {
        if (b.isSkill) {
            if (!builtInSkillNames().contains(b.name))
                skillList.append(behaviourJson(b, m_house, false));
        } else if (b.userBehaviourId) {
            QJsonObject o = behaviourJson(b, m_house, true);
            o.insert(QStringLiteral("generated_from"), userNames.value(b.userBehaviourId));
            generated.append(o);
        } else {
            technical.append(behaviourJson(b, m_house, false));
        }
    }
    QJsonObject root{{QStringLiteral("format"), kFormat},
                     {QStringLiteral("version"), 1},
                     {QStringLiteral("house"), m_house.houseName()},
                     {QStringLiteral("user_behaviours"), u},
                     {QStringLiteral("skills"), skillList},
                     {QStringLiteral("behaviours"), technical},
                     {QStringLiteral("generated"), generated}};
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Status BehaviourService::exportFile(const QString& path) const
{
    auto json = exportJson();
    if (!json)
        return fail(json.error());
    const QString shown = QFileInfo(path).fileName();
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return fail(
            QStringLiteral("%1: the behaviours file could not be written (%2)").arg(shown, f.errorString()));
    if (f.write(*json) != json->size() || !f.commit())
        return fail(
            QStringLiteral("%1: the behaviours file could not be written (%2)").arg(shown, f.errorString()));
    return {};
}

Result<int> BehaviourService::importFile(const QString& path)
{
    auto bytes = jsonfile::read(path, QStringLiteral("behaviours"), 16);
    if (!bytes)
        return fail(bytes.error());
    return importJson(*bytes, QFileInfo(path).fileName());
}

Result<int> BehaviourService::importJson(const QByteArray& json, const QString& fileName)
{
    const bool quiet = signalsBlocked();
    blockSignals(true);
    // All or none: the groups made before a bad entry roll back, with their sensors in memory.
    Result<int> r = fail(QString());
    const Status saved = m_sensors.changeTogether([&]() -> Status {
        r = importAll(json, fileName);
        return r ? Status() : fail(r.error());
    });
    blockSignals(quiet);
    if (!announce(saved))
        return fail(r ? QStringLiteral("%1: %2").arg(fileName, saved.error()) : saved.error());
    return r;
}

Result<int> BehaviourService::importAll(const QByteArray& json, const QString& fileName)
{
    auto object = jsonfile::parseObject(
        json, fileName, QStringLiteral("a behaviours file is a JSON object, not a list or a value"));
    if (!object)
        return fail(object.error());
    const QJsonObject root = *object;
    if (root.value(QStringLiteral("format")).toString() != kFormat)
        return fail(QStringLiteral("%1: format: this is not a behaviours file (\"format\" must be \"%2\")")
                        .arg(fileName, kFormat));
    if (root.value(QStringLiteral("version")).toInt() != 1)
        return fail(QStringLiteral("%1: version: only version 1 can be read").arg(fileName));
    const QString at = fileName + QStringLiteral(": ");
    int count = 0; // inside importJson's transaction
    auto bail = [&](const QString& message) -> Result<int> { return fail(at + message); };
    const QJsonArray skillList = root.value(QStringLiteral("skills")).toArray();
    // Skills may run each other in any order of the file: all are saved at once, checked once.
    QList<NamedSkill> fileSkills;
    for (int i = 0; i < skillList.size(); ++i) {
        const QJsonObject o = skillList.at(i).toObject();
        const QString path = QStringLiteral("skills[%1]").arg(i);
        auto acts = ActionFactory::instance().createList(o.value(QStringLiteral("actions")).toArray(),
                                                         m_house, path + QStringLiteral(".actions"));
        if (!acts)
            return bail(acts.error());
        fileSkills.append({o.value(QStringLiteral("name")).toString(), *acts, path});
    }
    if (!fileSkills.isEmpty()) {
        auto ids = saveSkills(fileSkills);
        if (!ids)
            return bail(ids.error());
        count += int(ids->size());
    }
    const QJsonArray users = root.value(QStringLiteral("user_behaviours")).toArray();
    for (int i = 0; i < users.size(); ++i) {
        const QString path = QStringLiteral("user_behaviours[%1]").arg(i);
        auto spec = TemplateSpec::fromJson(users.at(i).toObject(), m_house, path);
        if (!spec) {
            return bail(spec.error());
        }
        auto id = create(*spec);
        if (!id) {
            return bail(QStringLiteral("%1: %2").arg(path, id.error()));
        }
        if (!users.at(i).toObject().value(QStringLiteral("enabled")).toBool(true))
            if (Status off = setEnabled(*id, false); !off)
                return bail(QStringLiteral("%1: %2").arg(path, off.error()));
        ++count;
    }
    const QJsonArray technical = root.value(QStringLiteral("behaviours")).toArray();
    for (int i = 0; i < technical.size(); ++i) {
        const QJsonObject o = technical.at(i).toObject();
        const QString path = QStringLiteral("behaviours[%1]").arg(i);
        Behaviour b;
        b.name = o.value(QStringLiteral("name")).toString().trimmed();
        auto prio = priorityFromJson(o, path);
        if (!prio)
            return bail(prio.error());
        b.priority = *prio;
        b.interruptible = o.value(QStringLiteral("interruptible")).toBool(true);
        b.enabled = o.value(QStringLiteral("enabled")).toBool(true);
        b.description = o.value(QStringLiteral("description")).toString();
        auto conds = ConditionFactory::instance().createList(o.value(QStringLiteral("conditions")).toArray(),
                                                             m_house, path + QStringLiteral(".conditions"));
        if (!conds) {
            return bail(conds.error());
        }
        auto acts = ActionFactory::instance().createList(o.value(QStringLiteral("actions")).toArray(),
                                                         m_house, path + QStringLiteral(".actions"));
        if (!acts) {
            return bail(acts.error());
        }
        b.preconditions = *conds;
        b.actions = *acts;
        // Telling a carer once per occasion unless the file says otherwise: a message every 500 ms
        // while the taps run is never what anyone wants.
        const QJsonValue once = o.value(QStringLiteral("once_per_occasion"));
        if (!once.isUndefined() && !once.isBool())
            return bail(QStringLiteral("%1.once_per_occasion: must be true or false").arg(path));
        b.oncePerOccasion = once.toBool(b.tellsCarer());
        auto id = addBehaviour(b);
        if (!id) {
            return bail(QStringLiteral("%1: %2").arg(path, id.error()));
        }
        ++count;
    }
    return count;
}

} // namespace ts
