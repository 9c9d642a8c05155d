#include "core/learning/slicer.h"

#include "core/learning/features.h"

#include <algorithm>

namespace ts::learn {

QString representationName(Representation r)
{
    switch (r) {
    case Representation::Raw:
        return QStringLiteral("raw");
    case Representation::ChangePoint:
        return QStringLiteral("change");
    case Representation::LastFired:
        return QStringLiteral("last");
    }
    return {};
}

std::optional<Representation> representationFromName(const QString& name)
{
    const QString n = name.toLower();
    if (n == QStringLiteral("raw"))
        return Representation::Raw;
    if (n == QStringLiteral("change") || n == QStringLiteral("changepoint") ||
        n == QStringLiteral("change-point"))
        return Representation::ChangePoint;
    if (n == QStringLiteral("last") || n == QStringLiteral("lastfired") || n == QStringLiteral("last-fired"))
        return Representation::LastFired;
    return std::nullopt;
}

SliceSet makeSlices(const EventLog& log, const SliceOptions& o)
{
    SliceSet out;
    const Millis w = std::max<Millis>(o.width, kSecond);
    const Millis t0 = log.firstTime() / w * w;
    out.start = t0;
    const int n = static_cast<int>((log.lastTime() - t0) / w + 1);
    const int S = static_cast<int>(log.sensors.size());
    auto slice = [&](Millis t) { return static_cast<int>(std::clamp<Millis>((t - t0) / w, 0, n - 1)); };

    std::vector<Attribute> attrs;
    for (const QString& s : log.sensors)
        attrs.push_back(Attribute::discrete(s, {QStringLiteral("0"), QStringLiteral("1")}));
    const int todAttr = o.timeOfDay ? static_cast<int>(attrs.size()) : -1;
    if (o.timeOfDay)
        attrs.push_back(Attribute::continuous(QStringLiteral("Hour of day")));
    const int sinceAttr = o.sinceFired ? static_cast<int>(attrs.size()) : -1;
    if (o.sinceFired)
        for (const QString& s : log.sensors)
            attrs.push_back(Attribute::continuous(QStringLiteral("Minutes since %1").arg(s)));
    QStringList classes{QStringLiteral("idle")};
    classes << log.activities;
    if (o.previousActivity) {
        out.previousAttribute = static_cast<int>(attrs.size());
        attrs.push_back(Attribute::discrete(QStringLiteral("Previous activity"), classes));
    }
    out.data = Dataset(attrs, classes);
    out.data.resize(n);
    out.data.x().setZero();

    // Labels: later-starting activities overwrite earlier ones where they overlap.
    std::vector<Interval> labels = log.labels;
    std::stable_sort(labels.begin(), labels.end(),
                     [](const Interval& a, const Interval& b) { return a.start < b.start; });
    std::vector<int> label(static_cast<size_t>(n), 0);
    for (const Interval& l : labels)
        for (int s = slice(l.start); s <= slice(l.end); ++s)
            label[static_cast<size_t>(s)] = l.id + 1;

    // Every switch (on or off) in time order.
    struct Switch
    {
        Millis at;
        int sensor;
    };
    std::vector<Switch> switches;
    for (const Interval& r : log.readings) {
        switches.push_back({r.start, r.id});
        switches.push_back({r.end, r.id});
        if (o.representation == Representation::Raw)
            for (int s = slice(r.start); s <= slice(r.end); ++s)
                out.data.setValue(s, r.id, 1);
        if (o.representation == Representation::ChangePoint) {
            out.data.setValue(slice(r.start), r.id, 1);
            out.data.setValue(slice(r.end), r.id, 1);
        }
    }
    std::stable_sort(switches.begin(), switches.end(),
                     [](const Switch& a, const Switch& b) { return a.at < b.at; });
    std::vector<Millis> lastSwitch(static_cast<size_t>(S), -1);
    size_t next = 0;
    int lastSensor = -1;
    for (int s = 0; s < n; ++s) {
        const Millis end = t0 + (s + 1) * w;
        while (next < switches.size() && switches[next].at < end) {
            lastSensor = switches[next].sensor;
            lastSwitch[static_cast<size_t>(lastSensor)] = switches[next].at;
            ++next;
        }
        if (o.representation == Representation::LastFired && lastSensor >= 0)
            out.data.setValue(s, lastSensor, 1);
        if (todAttr >= 0)
            out.data.setValue(s, todAttr, features::hourOfDay(t0 + s * w));
        if (sinceAttr >= 0)
            for (int k = 0; k < S; ++k) {
                const Millis at = lastSwitch[static_cast<size_t>(k)];
                out.data.setValue(s, sinceAttr + k, at < 0 ? kMissing : features::minutesSince(end - at));
            }
        if (out.previousAttribute >= 0)
            out.data.setValue(s, out.previousAttribute,
                              s > 0 ? static_cast<float>(label[static_cast<size_t>(s - 1)]) : kMissing);
        out.data.setClass(s, label[static_cast<size_t>(s)]);
    }

    const qint64 firstDay = housetime::dayNumber(t0);
    out.day.resize(static_cast<size_t>(n));
    for (int s = 0; s < n; ++s) {
        const int d = static_cast<int>(housetime::dayNumber(t0 + s * w) - firstDay);
        out.day[static_cast<size_t>(s)] = d;
        while (static_cast<int>(out.dayName.size()) <= d)
            out.dayName.push_back(housetime::toDateTime(t0 + s * w).date().toString(Qt::ISODate));
    }
    return out;
}

} // namespace ts::learn
