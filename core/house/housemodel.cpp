#include "core/house/housemodel.h"

#include <cmath>

namespace ts {

const HouseRoom* HouseModel::room(int id) const
{
    for (const HouseRoom& r : rooms)
        if (r.id == id)
            return &r;
    return nullptr;
}

const HousePlace* HouseModel::place(int id) const
{
    for (const HousePlace& p : places)
        if (p.id == id)
            return &p;
    return nullptr;
}

const HouseSensor* HouseModel::sensor(int id) const
{
    for (const HouseSensor& s : sensors)
        if (s.id == id)
            return &s;
    return nullptr;
}

const HouseFurniture* HouseModel::furnitureByKey(const QString& key) const
{
    for (const HouseFurniture& f : furniture)
        if (f.key == key)
            return &f;
    return nullptr;
}

QString HouseModel::roomLabel(int id) const
{
    const HouseRoom* r = room(id);
    return r ? shownName(r->labels, r->name) : QString();
}

QString HouseModel::placeLabel(int id) const
{
    const HousePlace* p = place(id);
    if (p)
        return shownName(p->labels, p->name);
    return roomLabel(id); // a room is a place too
}

QString HouseModel::sensorLabel(int id) const
{
    const HouseSensor* s = sensor(id);
    return s ? shownName(s->labels, s->name) : QString();
}

const HouseObject* HouseModel::object(int id) const
{
    for (const HouseObject& o : objects)
        if (o.id == id)
            return &o;
    return nullptr;
}

QString HouseModel::objectLabel(int id) const
{
    const HouseObject* o = object(id);
    return o ? shownName(o->labels, o->name) : QString();
}

int HouseModel::roomAt(const QPointF& p) const
{
    for (const HouseRoom& r : rooms)
        if (polygonContains(r.polygon, p))
            return r.id;
    return 0;
}

bool polygonContains(const QList<QPointF>& polygon, const QPointF& p)
{
    const qsizetype n = polygon.size();
    if (n < 3)
        return false;
    bool inside = false;
    for (qsizetype i = 0, j = n - 1; i < n; j = i++) {
        const QPointF& a = polygon[i];
        const QPointF& b = polygon[j];
        // On the edge a-b?
        const double cross = (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
        if (std::abs(cross) < 1e-9 && p.x() >= std::min(a.x(), b.x()) - 1e-9 &&
            p.x() <= std::max(a.x(), b.x()) + 1e-9 && p.y() >= std::min(a.y(), b.y()) - 1e-9 &&
            p.y() <= std::max(a.y(), b.y()) + 1e-9)
            return true;
        if ((a.y() > p.y()) != (b.y() > p.y())) {
            const double xCross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            if (p.x() < xCross)
                inside = !inside;
        }
    }
    return inside;
}

} // namespace ts
