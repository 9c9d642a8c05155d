#include "core/house/houseobjects.h"

#include "core/house/shownnames.h"
#include "core/util/plaintext.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <cmath>

namespace ts::houseobjects {

bool isSurface(const HouseFurniture& f)
{
    static const QStringList kinds = {QStringLiteral("table"), QStringLiteral("worktop"),
                                      QStringLiteral("desk"),  QStringLiteral("cupboard"),
                                      QStringLiteral("shelf"), QStringLiteral("tv")};
    return kinds.contains(f.kind);
}

namespace {

double distanceTo(const HouseFurniture& f, const QPointF& p)
{
    const double dx = std::max({f.x0 - p.x(), 0.0, p.x() - f.x1});
    const double dy = std::max({f.y0 - p.y(), 0.0, p.y() - f.y1});
    return std::hypot(dx, dy);
}

// A place given as an id or a name.
int placeRef(const QJsonValue& v, const HouseModel& house)
{
    if (v.isDouble()) {
        const HousePlace* p = house.place(v.toInt());
        return p ? p->id : 0;
    }
    for (const HousePlace& p : house.places)
        if (p.name.compare(v.toString(), Qt::CaseInsensitive) == 0)
            return p.id;
    return 0;
}

} // namespace

Result<QList<HouseObject>> parse(const QJsonValue& value, const HouseModel& house)
{
    QList<HouseObject> out;
    if (value.isUndefined() || value.isNull())
        return out;
    if (!value.isArray())
        return fail(QStringLiteral("objects: should be a list"));
    const QJsonArray list = value.toArray();
    if (list.size() > kLastId - kFirstId + 1)
        return fail(
            QStringLiteral("objects: a house may have at most %1 objects").arg(kLastId - kFirstId + 1));
    QSet<int> ids;
    QSet<QString> names;
    for (const HouseSensor& s : house.sensors)
        names.insert(s.name.toLower());
    for (qsizetype i = 0; i < list.size(); ++i) {
        const QString path = QStringLiteral("objects[%1]").arg(i);
        if (!list[i].isObject())
            return fail(path + QStringLiteral(": should be an object with fields"));
        const QJsonObject o = list[i].toObject();
        HouseObject obj;
        const QJsonValue id = o.value(QStringLiteral("id"));
        if (!id.isDouble() || id.toDouble() != std::floor(id.toDouble()))
            return fail(
                path +
                QStringLiteral(".id: should be a whole number from %1 to %2").arg(kFirstId).arg(kLastId));
        obj.id = id.toInt();
        if (obj.id < kFirstId || obj.id > kLastId)
            return fail(path + QStringLiteral(".id: objects use ids %1 to %2, not %3")
                                   .arg(kFirstId)
                                   .arg(kLastId)
                                   .arg(obj.id));
        if (ids.contains(obj.id))
            return fail(path + QStringLiteral(".id: %1 is used twice").arg(obj.id));
        if (!o.value(QStringLiteral("name")).isString())
            return fail(path + QStringLiteral(".name: is missing (an object needs a name, such as \"cup\")"));
        obj.name = o.value(QStringLiteral("name")).toString().trimmed();
        if (const QString why = plaintext::nameProblem(obj.name, QStringLiteral("the name")); !why.isEmpty())
            return fail(path + QStringLiteral(".name: ") + why);
        if (names.contains(obj.name.toLower()))
            return fail(path + QStringLiteral(
                                   ".name: \"%1\" is the name of a sensor or another object; behaviours name "
                                   "objects, so each needs its own")
                                   .arg(obj.name));
        if (const QJsonValue label = o.value(QStringLiteral("label")); !label.isUndefined()) {
            auto labels = housefile::parseLabels(label, path + QStringLiteral(".label"));
            if (!labels)
                return fail(labels.error());
            obj.labels = *labels;
        }
        const QJsonValue surface = o.value(QStringLiteral("surface"));
        if (!surface.isUndefined() && !surface.isString())
            return fail(path + QStringLiteral(".surface: should be the key of a piece of furniture"));
        obj.surface = surface.toString();
        const HouseFurniture* f = obj.surface.isEmpty() ? nullptr : house.furnitureByKey(obj.surface);
        if (!obj.surface.isEmpty() && !f)
            return fail(
                path +
                QStringLiteral(".surface: there is no furniture \"%1\"").arg(plaintext::shown(obj.surface)));
        const QJsonValue place = o.value(QStringLiteral("place"));
        if (place.isUndefined()) {
            if (!f)
                return fail(path + QStringLiteral(": needs a \"place\" or a \"surface\" where it starts"));
            // The robot place nearest the surface.
            double best = 1e300;
            for (const HousePlace& p : house.places)
                if (p.robot && distanceTo(*f, QPointF(p.x, p.y)) < best)
                    best = distanceTo(*f, QPointF(p.x, p.y)), obj.placeId = p.id;
        } else {
            if (!place.isDouble() && !place.isString())
                return fail(path + QStringLiteral(".place: should be a place's id or name"));
            obj.placeId = placeRef(place, house);
            if (!obj.placeId)
                return fail(path + QStringLiteral(".place: there is no place %1")
                                       .arg(place.isDouble() ? QString::number(place.toDouble())
                                                             : QStringLiteral("\"%1\"").arg(
                                                                   plaintext::shown(place.toString()))));
        }
        const QJsonValue grasp = o.value(QStringLiteral("graspable"));
        if (!grasp.isUndefined() && !grasp.isBool())
            return fail(path + QStringLiteral(".graspable: should be true or false"));
        obj.graspable = grasp.toBool(true);
        ids.insert(obj.id);
        names.insert(obj.name.toLower());
        out.append(obj);
    }
    return out;
}

QJsonArray serialise(const QList<HouseObject>& objects)
{
    QJsonArray a;
    for (const HouseObject& o : objects) {
        QJsonObject j{{QStringLiteral("id"), o.id},
                      {QStringLiteral("name"), o.name},
                      {QStringLiteral("place"), o.placeId},
                      {QStringLiteral("graspable"), o.graspable}};
        if (!o.surface.isEmpty())
            j.insert(QStringLiteral("surface"), o.surface);
        if (!o.labels.isEmpty())
            j.insert(QStringLiteral("label"), housefile::serialiseLabels(o.labels));
        a.append(j);
    }
    return a;
}

QList<HouseObject> fromHouseJson(const QByteArray& json)
{
    QList<HouseObject> out;
    const QJsonArray a = QJsonDocument::fromJson(json).object().value(QStringLiteral("objects")).toArray();
    for (const QJsonValue& v : a) {
        const QJsonObject o = v.toObject();
        HouseObject obj;
        obj.id = o.value(QStringLiteral("id")).toInt();
        obj.name = o.value(QStringLiteral("name")).toString();
        obj.placeId = o.value(QStringLiteral("place")).toInt();
        obj.surface = o.value(QStringLiteral("surface")).toString();
        obj.graspable = o.value(QStringLiteral("graspable")).toBool(true);
        if (auto labels = housefile::parseLabels(o.value(QStringLiteral("label")), QStringLiteral("label")))
            obj.labels = *labels; // lenient: a label that does not read shows the name
        if (obj.id >= kFirstId && obj.id <= kLastId && !obj.name.isEmpty())
            out.append(obj);
    }
    return out;
}

QString surfaceAt(const HouseModel& house, int placeId)
{
    const HousePlace* p = house.place(placeId);
    if (!p)
        return {};
    const HouseFurniture* best = nullptr;
    double bestDistance = 1.8;
    for (const HouseFurniture& f : house.furniture)
        if (isSurface(f) && f.roomId == p->roomId && distanceTo(f, QPointF(p->x, p->y)) <= bestDistance)
            best = &f, bestDistance = distanceTo(f, QPointF(p->x, p->y));
    return best ? best->key : QString();
}

QPointF restingPoint(const HouseModel& house, int placeId, const QString& surface)
{
    const HousePlace* p = house.place(placeId);
    const QPointF at = p ? QPointF(p->x, p->y) : QPointF();
    const HouseFurniture* f = house.furnitureByKey(surface.isEmpty() ? surfaceAt(house, placeId) : surface);
    if (!f)
        return at;
    // The point of the surface nearest the place, a little way in from its edge.
    const double inset = std::min({0.12, (f->x1 - f->x0) / 2, (f->y1 - f->y0) / 2});
    return {std::clamp(at.x(), f->x0 + inset, f->x1 - inset),
            std::clamp(at.y(), f->y0 + inset, f->y1 - inset)};
}

} // namespace ts::houseobjects
