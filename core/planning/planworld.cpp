#include "core/planning/planworld.h"

#include "core/util/words.h"

namespace ts::planning {

void PlanWorld::index()
{
    m_objectAt.clear();
    m_placeAt.clear();
    m_sensorAt.clear();
    m_objectByName.clear();
    m_placeByName.clear();
    m_sensorByName.clear();
    for (int i = 0; i < objects.size(); ++i) {
        m_objectAt.insert(objects[i].id, i);
        m_objectByName.insert(objects[i].name.toLower(), objects[i].id);
    }
    for (int i = 0; i < places.size(); ++i) {
        m_placeAt.insert(places[i].id, i);
        m_placeByName.insert(places[i].name.toLower(), places[i].id);
    }
    for (int i = 0; i < sensors.size(); ++i) {
        m_sensorAt.insert(sensors[i].id, i);
        m_sensorByName.insert(sensors[i].name.toLower(), sensors[i].id);
    }
}

const PlanObject* PlanWorld::object(int id) const
{
    auto it = m_objectAt.constFind(id);
    return it == m_objectAt.cend() ? nullptr : &objects[*it];
}

const PlanPlace* PlanWorld::place(int id) const
{
    auto it = m_placeAt.constFind(id);
    return it == m_placeAt.cend() ? nullptr : &places[*it];
}

const PlanSensor* PlanWorld::sensor(int id) const
{
    auto it = m_sensorAt.constFind(id);
    return it == m_sensorAt.cend() ? nullptr : &sensors[*it];
}

int PlanWorld::objectByName(const QString& name) const
{
    return m_objectByName.value(name.toLower(), 0);
}

int PlanWorld::placeByName(const QString& name) const
{
    return m_placeByName.value(name.toLower(), 0);
}

int PlanWorld::sensorByName(const QString& name) const
{
    return m_sensorByName.value(name.toLower(), 0);
}

int PlanWorld::roomOf(int id) const
{
    const PlanPlace* p = place(id);
    return p ? p->roomId : 0;
}

QString PlanWorld::nameOf(int value) const
{
    if (value == kOnTray)
        return words::Actions::tr("my tray");
    if (value == kWithPerson || value == kNearPerson)
        return words::Actions::tr("you");
    if (const PlanObject* o = object(value))
        return o->shown.isEmpty() ? o->name : o->shown;
    if (const PlanPlace* p = place(value))
        return p->shown.isEmpty() ? p->name : p->shown;
    if (const PlanSensor* s = sensor(value))
        return s->shown.isEmpty() ? s->name : s->shown;
    return QString::number(value);
}

int PlanState::onTray() const
{
    int n = 0;
    for (auto it = where.cbegin(); it != where.cend(); ++it)
        n += it.value() == kOnTray ? 1 : 0;
    return n;
}

bool PlanState::operator==(const PlanState& o) const
{
    return robotPlace == o.robotPlace && personPlace == o.personPlace && personRoom == o.personRoom &&
           where == o.where && sensors == o.sensors;
}

} // namespace ts::planning
