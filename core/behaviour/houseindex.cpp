#include "core/behaviour/houseindex.h"

#include "core/behaviour/condition.h"
#include "core/house/houseobjects.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"
#include "core/util/plaintext.h"
#include "core/util/words.h"

#include <QVariant>
#include <algorithm>
#include <cmath>

namespace ts {

HouseIndex::HouseIndex(Database& db, const SensorStore& sensors) : m_db(db), m_sensors(sensors) {}

Result<std::unique_ptr<HouseIndex>> HouseIndex::open(Database& db, const SensorStore& sensors)
{
    std::unique_ptr<HouseIndex> index(new HouseIndex(db, sensors));
    if (Status s = index->refresh(); !s)
        return fail(words::Store::tr("The house's places could not be read: %1").arg(s.error()));
    return index;
}

Status HouseIndex::refresh()
{
    auto q = m_db.run(QStringLiteral(
        "SELECT id, name, kind, parent_id, x, y, valid_robot, valid_person FROM locations ORDER BY id"));
    if (!q)
        return fail(q.error());
    QHash<int, Location> loaded;
    while (q->next()) {
        Location l;
        l.id = q->value(0).toInt();
        l.name = q->value(1).toString();
        l.kind = q->value(2).toString();
        l.parentId = q->value(3).toInt();
        l.x = q->value(4).toDouble();
        l.y = q->value(5).toDouble();
        l.robot = q->value(6).toInt() != 0;
        l.person = q->value(7).toInt() != 0;
        loaded.insert(l.id, l);
    }
    m_locations = std::move(loaded);
    auto n = m_db.run(QStringLiteral("SELECT value FROM house_info WHERE key = 'name'"));
    m_houseName = n && n->next() ? n->value(0).toString() : QString();
    auto j = m_db.run(QStringLiteral("SELECT value FROM house_info WHERE key = 'house_json'"));
    const QByteArray houseJson = j && j->next() ? j->value(0).toString().toUtf8() : QByteArray();
    m_objects = houseobjects::fromHouseJson(houseJson);
    // A room that is also a place (the living room) shows the room's label; a label of the place
    // alone still shows.
    housefile::StoredLabels labels = housefile::labelsFromHouseJson(houseJson);
    m_locationLabels = std::move(labels.places);
    for (auto it = labels.rooms.cbegin(); it != labels.rooms.cend(); ++it)
        m_locationLabels.insert(it.key(), it.value());
    m_sensorLabels = std::move(labels.sensors);
    return {};
}

const SensorState* HouseIndex::sensor(int id) const
{
    return m_sensors.find(id);
}

QString HouseIndex::sensorName(int id) const
{
    const SensorState* s = m_sensors.find(id);
    return s ? s->name : QStringLiteral("sensor %1").arg(id);
}

QString HouseIndex::shownSensorName(int id) const
{
    const auto it = m_sensorLabels.constFind(id);
    return it == m_sensorLabels.constEnd() ? sensorName(id) : shownName(*it, sensorName(id));
}

Result<int> HouseIndex::sensorRef(const QJsonValue& v, const QString& field) const
{
    if (v.isDouble()) {
        const int id = v.toInt();
        if (!m_sensors.contains(id))
            return fail(QStringLiteral("%1: there is no sensor %2").arg(field, QString::number(id)));
        return id;
    }
    if (v.isString()) {
        const int id = m_sensors.idByName(v.toString());
        if (id == 0)
            return fail(QStringLiteral("%1: there is no sensor called %2")
                            .arg(field, quoted(plaintext::shown(v.toString()))));
        return id;
    }
    return fail(QStringLiteral("%1: a sensor's name or number is needed").arg(field));
}

Result<double> HouseIndex::valueRef(int id, const QJsonValue& v, const QString& field) const
{
    if (v.isDouble())
        return v.toDouble();
    if (v.isBool())
        return v.toBool() ? 1.0 : 0.0;
    const SensorState* s = m_sensors.find(id);
    if (v.isString() && s) {
        const QString w = v.toString().trimmed();
        if (s->kind == SensorKind::Location) {
            if (auto loc = locationRef(v, field, {}); loc)
                return double(*loc);
            if (s->type == QLatin1String("object")) {
                if (w.compare(QStringLiteral("on the tray"), Qt::CaseInsensitive) == 0)
                    return houseobjects::kOnTray;
                if (w.compare(QStringLiteral("with the person"), Qt::CaseInsensitive) == 0)
                    return houseobjects::kWithPerson;
                return fail(QStringLiteral("%1: %2 is not a place, \"on the tray\" or \"with the person\"")
                                .arg(field, quoted(plaintext::shown(w))));
            }
        }
        if (w.compare(s->activeWord, Qt::CaseInsensitive) == 0 ||
            w.compare(QStringLiteral("true"), Qt::CaseInsensitive) == 0)
            return 1.0;
        if (w.compare(s->inactiveWord, Qt::CaseInsensitive) == 0 ||
            w.compare(QStringLiteral("false"), Qt::CaseInsensitive) == 0)
            return 0.0;
        bool ok = false;
        const double d = w.toDouble(&ok);
        // "NaN" and "inf" read as numbers but cannot be stored in a file or compared: refused.
        if (ok && std::isfinite(d))
            return d;
        return fail(QStringLiteral("%1: %2 is not a value of %3 (it can be %4 or %5)")
                        .arg(field, quoted(plaintext::shown(w)), quoted(s->name), quoted(s->activeWord),
                             quoted(s->inactiveWord)));
    }
    return fail(
        QStringLiteral("%1: a value is needed (a number, true/false or the sensor's word)").arg(field));
}

QString HouseIndex::valueWord(int id, double v) const
{
    const SensorState* s = m_sensors.find(id);
    if (!s)
        return QString::number(v);
    if (s->kind == SensorKind::Location) {
        if (v == houseobjects::kOnTray)
            return words::Conditions::tr("on the tray");
        if (v == houseobjects::kWithPerson)
            return words::Conditions::tr("with the person");
        return v == 0 ? words::Conditions::tr("nowhere") : shownLocationName(int(v));
    }
    return s->wordFor(v);
}

const Location* HouseIndex::location(int id) const
{
    auto it = m_locations.constFind(id);
    return it == m_locations.constEnd() ? nullptr : &*it;
}

QString HouseIndex::locationName(int id) const
{
    const Location* l = location(id);
    return l ? l->name : QStringLiteral("place %1").arg(id);
}

QString HouseIndex::shownLocationName(int id) const
{
    const auto it = m_locationLabels.constFind(id);
    return it == m_locationLabels.constEnd() ? locationName(id) : shownName(*it, locationName(id));
}

Result<int> HouseIndex::locationRef(const QJsonValue& v, const QString& field, const QString& kind) const
{
    const QString what = kind.isEmpty() ? QStringLiteral("place or room") : kind;
    const Location* found = nullptr;
    if (v.isDouble()) {
        found = location(v.toInt());
        if (!found)
            return fail(QStringLiteral("%1: there is no %2 %3").arg(field, what, QString::number(v.toInt())));
    } else if (v.isString()) {
        const QString name = v.toString().trimmed();
        for (const Location& l : m_locations)
            if (l.name.compare(name, Qt::CaseInsensitive) == 0 && (kind.isEmpty() || l.kind == kind) &&
                (!found || (found->kind != kind && l.kind == QLatin1String("place"))))
                found = &l;
        if (!found)
            return fail(QStringLiteral("%1: there is no %2 called %3")
                            .arg(field, what, quoted(plaintext::shown(name))));
    } else {
        return fail(QStringLiteral("%1: the name of a %2 is needed").arg(field, what));
    }
    if (!kind.isEmpty() && found->kind != kind)
        return fail(QStringLiteral("%1: %2 is not a %3").arg(field, quoted(found->name), kind));
    return found->id;
}

QList<Location> HouseIndex::places() const
{
    QList<Location> out;
    for (const Location& l : m_locations)
        if (l.kind == QLatin1String("place"))
            out.append(l);
    std::sort(out.begin(), out.end(), [](const Location& a, const Location& b) { return a.id < b.id; });
    return out;
}

QList<Location> HouseIndex::rooms() const
{
    QList<Location> out;
    for (const Location& l : m_locations)
        if (l.kind == QLatin1String("room"))
            out.append(l);
    std::sort(out.begin(), out.end(), [](const Location& a, const Location& b) { return a.id < b.id; });
    return out;
}

int HouseIndex::roomOf(int locationId) const
{
    for (int guard = 0; guard < 16; ++guard) {
        const Location* l = location(locationId);
        if (!l)
            return 0;
        if (l->kind == QLatin1String("room"))
            return l->id;
        locationId = l->parentId;
    }
    return 0;
}

} // namespace ts

namespace ts {

const HouseObject* HouseIndex::object(int id) const
{
    for (const HouseObject& o : m_objects)
        if (o.id == id)
            return &o;
    return nullptr;
}

Result<int> HouseIndex::objectRef(const QJsonValue& v, const QString& field) const
{
    for (const HouseObject& o : m_objects)
        if ((v.isDouble() && v.toInt() == o.id) ||
            (v.isString() && v.toString().trimmed().compare(o.name, Qt::CaseInsensitive) == 0))
            return o.id;
    QStringList names;
    for (const HouseObject& o : m_objects)
        names << o.name;
    if (names.isEmpty())
        return fail(QStringLiteral("%1: this house has no objects (the house file lists none)").arg(field));
    return fail(
        QStringLiteral("%1: there is no object %2 in the house (it has %3)")
            .arg(field, quoted(plaintext::shown(v.isString() ? v.toString() : QString::number(v.toDouble()))),
                 names.join(QStringLiteral(", "))));
}

} // namespace ts
