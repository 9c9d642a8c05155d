#include "gui/teach/draftwarnings.h"

#include "core/behaviour/conditionjson.h"
#include "core/behaviour/houseindex.h"
#include "core/store/sensorstore.h"

#include <QHash>

namespace ts::gui {

namespace {

struct SensorIs
{
    int sensor = 0;
    double value = 0;
};

// The sensor and value of a plain "the X is V" condition; sensor 0 for any other kind.
SensorIs sensorIs(const DraftCondition& c)
{
    if (c.type != DraftCondition::Type::Sensor || !conditionjson::isSensor(c.json))
        return {};
    const QString op = c.json.value(QStringLiteral("op")).toString(QStringLiteral("="));
    if (op != QLatin1String("="))
        return {};
    return {c.json.value(QStringLiteral("sensor")).toInt(), c.json.value(QStringLiteral("value")).toDouble()};
}

bool alwaysTime(const DraftCondition& c)
{
    return c.type == DraftCondition::Type::Sensor && conditionjson::isTime(c.json) &&
           c.json.value(QStringLiteral("after")).toString() == QLatin1String("00:00");
}

} // namespace

QStringList draftWarnings(const Draft& draft, const HouseIndex& house, const SensorStore& sensors)
{
    QStringList out;
    const QList<DraftCondition>& cs = draft.conditions;
    // Groups of "or": indexes of the conditions in each.
    QList<QList<int>> groups;
    for (int i = 0; i < cs.size(); ++i) {
        if (groups.isEmpty() || !cs[i].orWithPrevious)
            groups.append(QList<int>{});
        groups.last().append(i);
    }
    const bool several = groups.size() > 1;

    QStringList moments; // "the moment it happens", and a momentary sensor "while it is so"
    QStringList passing; // the latter only
    for (int i = 0; i < cs.size(); ++i) {
        const DraftCondition& c = cs[i];
        const SensorIs s = sensorIs(c);
        const SensorState* state = s.sensor ? sensors.find(s.sensor) : nullptr;
        const QString text = conditionText(c, house);
        const bool passes =
            state && state->momentary && c.timing == DraftCondition::Timing::Now && s.value != 0;
        if (c.timing == DraftCondition::Timing::Happens || passes)
            moments << text;
        if (passes)
            passing << text;
        if (state && !state->momentary && c.timing == DraftCondition::Timing::Happens &&
            state->value == s.value)
            out << Draft::tr(
                       "It is so already: “%1” waits until it changes and becomes so again. If you mean "
                       "“while it is so”, choose that.")
                       .arg(text);
        if (alwaysTime(c))
            out << Draft::tr("“%1” is always so: it does not change when I do it.").arg(text);
        for (int j = 0; j < i; ++j)
            if (cs[j] == c || (cs[j].json == c.json && cs[j].type == c.type && cs[j].timing == c.timing &&
                               cs[j].time == c.time && cs[j].weekdays == c.weekdays)) {
                out << Draft::tr("You taught me “%1” twice; once is enough.").arg(text);
                break;
            }
    }
    if (moments.size() > 1 && several)
        out << Draft::tr(
                   "“%1” and “%2” are both moments: they will almost never happen at the same time, so I "
                   "would hardly ever do it. Make one of them “while it is so” or “at some time within the "
                   "last”.")
                   .arg(moments.at(0), moments.at(1));
    else if (!passing.isEmpty() && cs.size() > 1)
        out << Draft::tr(
                   "“%1” lasts only a moment: together with other conditions I would hardly ever find them "
                   "all so. Choose “the moment it happens” or “at some time within the last”.")
                   .arg(passing.first());
    for (const QList<int>& g : groups) {
        // "the TV is On or the TV is Off": always so.
        QHash<int, QSet<double>> values;
        for (int i : g)
            if (const SensorIs s = sensorIs(cs[i]); s.sensor && cs[i].timing == DraftCondition::Timing::Now)
                values[s.sensor].insert(s.value);
        for (auto it = values.cbegin(); it != values.cend(); ++it)
            if (it.value().contains(0) && it.value().size() > 1)
                out << Draft::tr(
                           "“%1” is either so or not, so this is always true: I would do it all the time.")
                           .arg(house.shownSensorName(it.key()));
    }
    // "the TV is On and the TV is Off": never.
    QHash<int, double> must;
    for (const QList<int>& g : groups) {
        if (g.size() != 1)
            continue;
        const SensorIs s = sensorIs(cs[g.first()]);
        if (!s.sensor || cs[g.first()].timing == DraftCondition::Timing::Happens)
            continue;
        if (must.contains(s.sensor) && must.value(s.sensor) != s.value)
            out << Draft::tr("“%1” cannot be two things at once, so I would never do it.")
                       .arg(house.shownSensorName(s.sensor));
        must.insert(s.sensor, s.value);
    }
    out.removeDuplicates();
    return out;
}

} // namespace ts::gui
