#include "core/scenario/script.h"

#include "core/util/jsonfile.h"
#include "core/util/plaintext.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>

namespace ts {

QString scriptActionName(ScriptEvent::Action action)
{
    switch (action) {
    case ScriptEvent::Action::Set:
        return QStringLiteral("set");
    case ScriptEvent::Action::Press:
        return QStringLiteral("press");
    case ScriptEvent::Action::Walk:
        return QStringLiteral("walk");
    case ScriptEvent::Action::Sit:
        return QStringLiteral("sit");
    case ScriptEvent::Action::Lie:
        return QStringLiteral("lie");
    case ScriptEvent::Action::Stand:
        return QStringLiteral("stand");
    case ScriptEvent::Action::Tray:
        return QStringLiteral("tray");
    case ScriptEvent::Action::Answer:
        return QStringLiteral("answer");
    case ScriptEvent::Action::PickUp:
        return QStringLiteral("pick_up");
    case ScriptEvent::Action::PutDown:
        return QStringLiteral("put_down");
    }
    return {};
}

QList<ScriptEvent> Script::eventsOfDay(Millis dayStart, Millis from, Millis to) const
{
    // Ordered by time of day, then by place in the file: a stable sort of the entries that fall today.
    const qint64 d = (dayStart - housetime::startOfDay(from)) / kDay;
    const int weekday = housetime::weekday(dayStart);
    QList<std::pair<Millis, qsizetype>> today;
    for (qsizetype i = 0; i < entries.size(); ++i) {
        const ScriptEntry& e = entries[i];
        if (e.everyDay ? d < e.day : d != e.day)
            continue;
        if (!e.weekdays.isEmpty() && !e.weekdays.contains(weekday))
            continue;
        const Millis t = dayStart + e.event.at;
        if (t >= from && t < to)
            today.append({t, i});
    }
    std::stable_sort(today.begin(), today.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first < b.first : a.second < b.second;
    });
    QList<ScriptEvent> out;
    out.reserve(today.size());
    for (const auto& [t, i] : today) {
        ScriptEvent ev = entries[i].event;
        ev.at = t;
        out.append(ev);
    }
    return out;
}

QList<ScriptEvent> Script::expand(Millis from, Millis to) const
{
    QList<ScriptEvent> out;
    for (Millis day = housetime::startOfDay(from); day < to; day += kDay)
        out += eventsOfDay(day, from, to);
    return out;
}

ScriptStream::ScriptStream(const Script& script, Millis from, Millis to)
    : m_script(std::make_shared<const Script>(script)), m_from(from), m_to(to),
      m_nextDay(housetime::startOfDay(from))
{
}

ScriptStream::ScriptStream(QList<ScriptEvent> events) : m_buffer(std::move(events))
{
    std::stable_sort(m_buffer.begin(), m_buffer.end(),
                     [](const ScriptEvent& a, const ScriptEvent& b) { return a.at < b.at; });
}

void ScriptStream::fill()
{
    // Days without events are skipped over; a day is made only when the one before is used up.
    while (m_script && m_next >= m_buffer.size() && m_nextDay < m_to) {
        m_buffer = m_script->eventsOfDay(m_nextDay, m_from, m_to);
        m_next = 0;
        m_nextDay += kDay;
    }
}

const ScriptEvent* ScriptStream::peek()
{
    fill();
    return m_next < m_buffer.size() ? &m_buffer.at(m_next) : nullptr;
}

void ScriptStream::pop()
{
    fill();
    if (m_next < m_buffer.size())
        ++m_next;
}

namespace script {

namespace {

constexpr qsizetype kMaxEvents = 100000;

std::optional<int> weekdayFromName(const QString& name)
{
    static const char* names[] = {"mon", "tue", "wed", "thu", "fri", "sat", "sun"};
    const QString n = name.trimmed().toLower();
    for (int i = 0; i < 7; ++i)
        if (n.size() >= 3 && QString::fromLatin1(names[i]) == n.left(3))
            return i + 1;
    return std::nullopt;
}

// Resolves a sensor given by id or name; house sensors only.
const HouseSensor* findSensor(const HouseModel& house, const QJsonValue& v)
{
    if (v.isDouble())
        return house.sensor(v.toInt());
    const QString name = v.toString().trimmed();
    for (const HouseSensor& s : house.sensors)
        if (s.name.compare(name, Qt::CaseInsensitive) == 0)
            return &s;
    return nullptr;
}

const HousePlace* findPlace(const HouseModel& house, const QJsonValue& v)
{
    if (v.isDouble())
        return house.place(v.toInt());
    const QString name = v.toString().trimmed();
    for (const HousePlace& p : house.places)
        if (p.name.compare(name, Qt::CaseInsensitive) == 0)
            return &p;
    return nullptr;
}

std::optional<double> sensorValue(const HouseSensor& s, const QJsonValue& v)
{
    if (v.isDouble() && std::isfinite(v.toDouble()))
        return v.toDouble();
    if (v.isBool())
        return v.toBool() ? 1.0 : 0.0;
    const QString w = v.toString().trimmed();
    if (w.compare(s.activeWord, Qt::CaseInsensitive) == 0 ||
        w.compare(QLatin1String("on"), Qt::CaseInsensitive) == 0)
        return 1.0;
    if (w.compare(s.inactiveWord, Qt::CaseInsensitive) == 0 ||
        w.compare(QLatin1String("off"), Qt::CaseInsensitive) == 0)
        return 0.0;
    return std::nullopt;
}

} // namespace

Result<Script> load(const QString& path, const HouseModel& house)
{
    auto bytes = jsonfile::read(path, QStringLiteral("script"), 64);
    if (!bytes)
        return fail(bytes.error());
    return parse(*bytes, QFileInfo(path).fileName(), house);
}

Result<Script> parse(const QByteArray& json, const QString& fileName, const HouseModel& house)
{
    auto object =
        jsonfile::parseObject(json, fileName, QStringLiteral("a script is a JSON object with \"events\""));
    if (!object)
        return fail(object.error());
    const QJsonObject root = *object;
    auto bad = [&](const QString& where, const QString& why) {
        return fail(QStringLiteral("%1: %2: %3").arg(fileName, where, why));
    };
    if (root.value(QStringLiteral("format")).toString() != QLatin1String("teachshow-script"))
        return bad(QStringLiteral("format"), QStringLiteral("should be \"teachshow-script\""));
    const int version = root.value(QStringLiteral("version")).toInt(0);
    if (version != 1)
        return bad(QStringLiteral("version"), version > 1
                                                  ? QStringLiteral("version %1 is newer than this program "
                                                                   "understands (1)")
                                                        .arg(version)
                                                  : QStringLiteral("should be 1"));
    const QJsonValue eventsValue = root.value(QStringLiteral("events"));
    if (!eventsValue.isArray())
        return bad(QStringLiteral("events"), QStringLiteral("should be a list of events"));
    const QJsonArray events = eventsValue.toArray();
    if (events.size() > kMaxEvents)
        return bad(QStringLiteral("events"), QStringLiteral("has more than %1 events").arg(kMaxEvents));

    Script script;
    for (qsizetype i = 0; i < events.size(); ++i) {
        const QString where = QStringLiteral("events[%1]").arg(i);
        if (!events[i].isObject())
            return bad(where, QStringLiteral("should be an object"));
        const QJsonObject o = events[i].toObject();
        ScriptEntry entry;
        entry.event.source = where;

        const QString atText = o.value(QStringLiteral("at")).toString();
        const auto tod = housetime::parseTimeOfDay(atText);
        if (!tod)
            return bad(
                where + QStringLiteral(".at"),
                atText.isEmpty()
                    ? QStringLiteral("is missing (a time of day such as \"08:30\")")
                    : QStringLiteral("\"%1\" is not a time of day (use 24-hour \"08:30\" or \"14:05:30\")")
                          .arg(plaintext::shown(atText)));
        entry.event.at = *tod;
        if (o.contains(QStringLiteral("day"))) {
            const double d = o.value(QStringLiteral("day")).toDouble(-1);
            if (d < 0 || d != std::floor(d) || d > 3650)
                return bad(where + QStringLiteral(".day"),
                           QStringLiteral("should be a whole number of days from 0"));
            entry.day = static_cast<int>(d);
        }
        if (o.contains(QStringLiteral("every"))) {
            if (o.value(QStringLiteral("every")).toString() != QLatin1String("day"))
                return bad(where + QStringLiteral(".every"), QStringLiteral("can only be \"day\""));
            entry.everyDay = true;
        }
        if (o.contains(QStringLiteral("days"))) {
            const QJsonArray days = o.value(QStringLiteral("days")).toArray();
            if (days.isEmpty())
                return bad(where + QStringLiteral(".days"),
                           QStringLiteral("should list at least one weekday"));
            for (const QJsonValue& d : days) {
                const auto wd = weekdayFromName(d.toString());
                if (!wd)
                    return bad(
                        where + QStringLiteral(".days"),
                        QStringLiteral("\"%1\" is not a weekday").arg(plaintext::shown(d.toString(), 20)));
                entry.weekdays.insert(*wd);
            }
            entry.everyDay = true;
        }

        const QString action = o.value(QStringLiteral("do")).toString();
        ScriptEvent& ev = entry.event;
        auto needSensor = [&]() -> const HouseSensor* {
            return findSensor(house, o.value(QStringLiteral("sensor")));
        };
        auto sensorError = [&]() {
            const QJsonValue v = o.value(QStringLiteral("sensor"));
            if (v.isUndefined())
                return bad(where + QStringLiteral(".sensor"), QStringLiteral("is missing"));
            return bad(where + QStringLiteral(".sensor"),
                       QStringLiteral("there is no sensor %1 in %2")
                           .arg(v.isDouble()
                                    ? QString::number(v.toInt())
                                    : QStringLiteral("\"%1\"").arg(plaintext::shown(v.toString(), 60)),
                                house.name));
        };
        auto placeError = [&](const QString& why) { return bad(where + QStringLiteral(".place"), why); };

        if (action == QLatin1String("set")) {
            ev.action = ScriptEvent::Action::Set;
            const HouseSensor* s = needSensor();
            if (!s)
                return sensorError();
            const auto v = sensorValue(*s, o.value(QStringLiteral("value")));
            if (!v)
                return bad(where + QStringLiteral(".value"),
                           QStringLiteral("should be a number, \"%1\" or \"%2\"")
                               .arg(s->activeWord, s->inactiveWord));
            ev.sensorId = s->id;
            ev.value = *v;
        } else if (action == QLatin1String("press")) {
            ev.action = ScriptEvent::Action::Press;
            const HouseSensor* s = needSensor();
            if (!s)
                return sensorError();
            ev.sensorId = s->id;
            ev.value = 1;
        } else if (action == QLatin1String("walk") || action == QLatin1String("sit") ||
                   action == QLatin1String("lie")) {
            ev.action = action == QLatin1String("walk")  ? ScriptEvent::Action::Walk
                        : action == QLatin1String("sit") ? ScriptEvent::Action::Sit
                                                         : ScriptEvent::Action::Lie;
            if (ev.action == ScriptEvent::Action::Walk && o.contains(QStringLiteral("to"))) {
                const QJsonArray to = o.value(QStringLiteral("to")).toArray();
                if (to.size() != 2 || !to[0].isDouble() || !to[1].isDouble())
                    return bad(where + QStringLiteral(".to"),
                               QStringLiteral("should be a point [x, y] in metres"));
                const QPointF p(to[0].toDouble(), to[1].toDouble());
                if (house.roomAt(p) == 0)
                    return bad(where + QStringLiteral(".to"), QStringLiteral("is not inside any room"));
                ev.point = p;
            } else {
                const QJsonValue pv = o.value(QStringLiteral("place"));
                if (pv.isUndefined())
                    return placeError(QStringLiteral("is missing"));
                const HousePlace* p = findPlace(house, pv);
                if (!p)
                    return placeError(QStringLiteral("there is no place %1 in %2")
                                          .arg(pv.isDouble() ? QString::number(pv.toInt())
                                                             : QStringLiteral("\"%1\"").arg(
                                                                   plaintext::shown(pv.toString(), 60)),
                                               house.name));
                if (!p->person)
                    return placeError(QStringLiteral("\"%1\" is not a place a person can be").arg(p->name));
                ev.placeId = p->id;
            }
        } else if (action == QLatin1String("stand")) {
            ev.action = ScriptEvent::Action::Stand;
        } else if (action == QLatin1String("tray")) {
            ev.action = ScriptEvent::Action::Tray;
            const QString v = o.value(QStringLiteral("value")).toString().trimmed().toLower();
            if (v != QLatin1String("full") && v != QLatin1String("empty"))
                return bad(where + QStringLiteral(".value"),
                           QStringLiteral("should be \"full\" or \"empty\""));
            ev.value = v == QLatin1String("full") ? 1 : 0;
        } else if (action == QLatin1String("answer")) {
            // The person picks an answer of the question on the robot's screen.
            ev.action = ScriptEvent::Action::Answer;
            const QJsonValue v = o.value(QStringLiteral("choice"));
            if (!v.isDouble() || v.toDouble() != double(v.toInt()) || v.toInt() < 1 || v.toInt() > 6)
                return bad(where + QStringLiteral(".choice"),
                           QStringLiteral("should be the number of the answer, 1 to 6 (1 = the first)"));
            ev.value = v.toInt();
        } else if (action == QLatin1String("pick_up") || action == QLatin1String("put_down")) {
            // The person picks an object up (from where it lies or from the tray) or puts it down.
            ev.action = action == QLatin1String("pick_up") ? ScriptEvent::Action::PickUp
                                                           : ScriptEvent::Action::PutDown;
            const QJsonValue ov = o.value(QStringLiteral("object"));
            const HouseObject* obj = nullptr;
            for (const HouseObject& h : house.objects)
                if ((ov.isString() && ov.toString().trimmed().compare(h.name, Qt::CaseInsensitive) == 0) ||
                    (ov.isDouble() && ov.toInt() == h.id))
                    obj = &h;
            if (!obj)
                return bad(where + QStringLiteral(".object"),
                           ov.isUndefined()
                               ? QStringLiteral("is missing (the object's name, such as \"cup\")")
                               : QStringLiteral("there is no object %1 in %2")
                                     .arg(ov.isDouble() ? QString::number(ov.toInt())
                                                        : QStringLiteral("\"%1\"").arg(
                                                              plaintext::shown(ov.toString(), 60)),
                                          house.name));
            ev.sensorId = obj->id;
            if (ev.action == ScriptEvent::Action::PutDown) {
                const QJsonValue pv = o.value(QStringLiteral("place"));
                if (pv.isUndefined())
                    return placeError(
                        QStringLiteral("is missing (a place, or \"tray\" for the robot's tray)"));
                const HousePlace* p = findPlace(house, pv);
                if (!p && pv.toString().trimmed().compare(QStringLiteral("tray"), Qt::CaseInsensitive) != 0)
                    return placeError(QStringLiteral("there is no place %1 in %2")
                                          .arg(pv.isDouble() ? QString::number(pv.toInt())
                                                             : QStringLiteral("\"%1\"").arg(
                                                                   plaintext::shown(pv.toString(), 60)),
                                               house.name));
                ev.placeId = p ? p->id : -1; // -1: the tray (houseobjects::kOnTray)
            }
        } else {
            return bad(
                where + QStringLiteral(".do"),
                action.isEmpty()
                    ? QStringLiteral(
                          "is missing (set, press, walk, sit, lie, stand, tray, answer, pick_up or put_down)")
                    : QStringLiteral("\"%1\" is not something a script can do (use set, press, "
                                     "walk, sit, lie, stand, tray, answer, pick_up or put_down)")
                          .arg(plaintext::shown(action)));
        }
        script.entries.append(entry);
    }
    return script;
}

} // namespace script
} // namespace ts
