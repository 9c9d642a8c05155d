// Calendar conditions: "time" (at, after, before, between, or a part of the day), "weekdays", "date"
// and "every_days". They read the clock's time of day, weekday and day number, bound as parameters.
// Parts of the day (docs/behaviour-format.md): morning 06:00-12:00, afternoon 12:00-18:00,
// evening 18:00-22:00, night 22:00-06:00. "At t" holds for the minute starting at t.
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/conditions/kinds.h"
#include "core/util/words.h"

#include <QJsonArray>
#include <QLocale>
#include <algorithm>

namespace ts {

namespace {

QString clockText(Millis t)
{
    return housetime::formatTimeOfDay(t).left(t % kMinute == 0 ? 5 : 8);
}

// Day-based kinds can change only when a new day starts.
Millis nextMidnight(const EvalContext& ctx)
{
    return (ctx.day + 1) * kDay;
}

struct Period
{
    const char* name;
    Millis from, to;
};
// The parts of the day as a sentence says them ("it is the morning").
QString periodText(const QString& period)
{
    using words::Conditions;
    if (period == QLatin1String("morning"))
        return Conditions::tr("the morning");
    if (period == QLatin1String("afternoon"))
        return Conditions::tr("the afternoon");
    if (period == QLatin1String("evening"))
        return Conditions::tr("the evening");
    return Conditions::tr("night");
}

constexpr Period kPeriods[] = {{"morning", 6 * kHour, 12 * kHour},
                               {"afternoon", 12 * kHour, 18 * kHour},
                               {"evening", 18 * kHour, 22 * kHour},
                               {"night", 22 * kHour, 6 * kHour}};

class TimeOfDayCondition : public Condition
{
public:
    enum class Mode { At, After, Before, Between, Period };
    TimeOfDayCondition(Mode mode, Millis from, Millis to, QString period = {})
        : m_mode(mode), m_from(from), m_to(to), m_period(std::move(period))
    {
    }
    static constexpr char kKind[] = "time";
    QString kind() const override { return QLatin1String(kKind); }
    QString text(const HouseIndex&) const override
    {
        using words::Conditions;
        switch (m_mode) {
        case Mode::At:
            return Conditions::tr("it is %1").arg(clockText(m_from));
        case Mode::After:
            return Conditions::tr("it is after %1").arg(clockText(m_from));
        case Mode::Before:
            return Conditions::tr("it is before %1").arg(clockText(m_to));
        case Mode::Between:
            return Conditions::tr("it is between %1 and %2").arg(clockText(m_from), clockText(m_to));
        case Mode::Period:
            return Conditions::tr("it is %1 (%2 to %3)")
                .arg(periodText(m_period), clockText(m_from), clockText(m_to));
        }
        return {};
    }
    // [from, to) on the clock face; a span across midnight is two pieces.
    CompiledSql sql() const override
    {
        if (m_from <= m_to)
            return {QStringLiteral("SELECT 1 WHERE ? >= ? AND ? < ?"),
                    {SqlParam::timeOfDay(), SqlParam::of(m_from), SqlParam::timeOfDay(), SqlParam::of(m_to)}};
        return {QStringLiteral("SELECT 1 WHERE ? >= ? OR ? < ?"),
                {SqlParam::timeOfDay(), SqlParam::of(m_from), SqlParam::timeOfDay(), SqlParam::of(m_to)}};
    }
    bool evaluate(const EvalContext& ctx) const override
    {
        const Millis t = ctx.timeOfDay;
        return m_from <= m_to ? (t >= m_from && t < m_to) : (t >= m_from || t < m_to);
    }
    // The next time the clock face shows one of the span's ends (the one showing now: a day on).
    Millis nextChange(const EvalContext& ctx) const override
    {
        const auto until = [&](Millis c) {
            const Millis d = ((c % kDay) - ctx.timeOfDay + kDay) % kDay;
            return d == 0 ? kDay : d;
        };
        return ctx.now + std::min(until(m_from), until(m_to));
    }
    QJsonObject toJson(const HouseIndex*) const override
    {
        QJsonObject o{{QStringLiteral("kind"), kind()}};
        switch (m_mode) {
        case Mode::At:
            o.insert(QStringLiteral("at"), clockText(m_from));
            break;
        case Mode::After:
            o.insert(QStringLiteral("after"), clockText(m_from));
            break;
        case Mode::Before:
            o.insert(QStringLiteral("before"), clockText(m_to));
            break;
        case Mode::Between:
            o.insert(QStringLiteral("from"), clockText(m_from));
            o.insert(QStringLiteral("to"), clockText(m_to));
            break;
        case Mode::Period:
            o.insert(QStringLiteral("period"), m_period);
            break;
        }
        return o;
    }

private:
    Mode m_mode;
    Millis m_from, m_to;
    QString m_period;
};

Result<Millis> clockField(const QJsonObject& o, const QString& key, const QString& path)
{
    const QString text = o.value(key).toString();
    auto t = housetime::parseTimeOfDay(text);
    if (!t)
        return fail(QStringLiteral("%1.%2: %3 is not a time of day (write it like \"17:00\" or \"5pm\")")
                        .arg(path, key, quoted(text)));
    return *t;
}

Result<ConditionPtr> parseTime(const QJsonObject& o, const HouseIndex&, const QString& path)
{
    using M = TimeOfDayCondition::Mode;
    if (o.contains(QStringLiteral("period"))) {
        const QString p = o.value(QStringLiteral("period")).toString().toLower();
        for (const Period& period : kPeriods)
            if (p == QLatin1String(period.name))
                return ConditionPtr(
                    std::make_shared<TimeOfDayCondition>(M::Period, period.from, period.to, p));
        return fail(
            QStringLiteral("%1.period: %2 is not a part of the day (morning, afternoon, evening or night)")
                .arg(path, quoted(p)));
    }
    for (const auto& [key, mode] :
         {std::pair{QStringLiteral("at"), M::At}, std::pair{QStringLiteral("after"), M::After},
          std::pair{QStringLiteral("before"), M::Before}}) {
        if (!o.contains(key))
            continue;
        auto t = clockField(o, key, path);
        if (!t)
            return fail(t.error());
        if (mode == M::At)
            return ConditionPtr(std::make_shared<TimeOfDayCondition>(mode, *t, (*t + kMinute) % kDay));
        if (mode == M::After)
            return ConditionPtr(std::make_shared<TimeOfDayCondition>(mode, *t, kDay));
        return ConditionPtr(std::make_shared<TimeOfDayCondition>(mode, 0, *t));
    }
    if (o.contains(QStringLiteral("from")) || o.contains(QStringLiteral("to"))) {
        auto a = clockField(o, QStringLiteral("from"), path);
        if (!a)
            return fail(a.error());
        auto b = clockField(o, QStringLiteral("to"), path);
        if (!b)
            return fail(b.error());
        if (*a == *b)
            return fail(QStringLiteral("%1: the time span starts and ends at the same time").arg(path));
        return ConditionPtr(std::make_shared<TimeOfDayCondition>(M::Between, *a, *b));
    }
    return fail(QStringLiteral(
                    "%1: a time condition needs \"at\", \"after\", \"before\", \"from\"/\"to\" or \"period\"")
                    .arg(path));
}

const char* const kDayNames[] = {"Mon", "Tue", "Wed", "Thu", "Fri", "Sat", "Sun"};
// English names (the file format's), marked for translation where a sentence says them.
const char* const kDayLong[] = {
    QT_TRANSLATE_NOOP("ts::Time", "Monday"),    QT_TRANSLATE_NOOP("ts::Time", "Tuesday"),
    QT_TRANSLATE_NOOP("ts::Time", "Wednesday"), QT_TRANSLATE_NOOP("ts::Time", "Thursday"),
    QT_TRANSLATE_NOOP("ts::Time", "Friday"),    QT_TRANSLATE_NOOP("ts::Time", "Saturday"),
    QT_TRANSLATE_NOOP("ts::Time", "Sunday")};

class WeekdaysCondition : public Condition
{
public:
    explicit WeekdaysCondition(QList<int> days) : m_days(std::move(days)) {}
    static constexpr char kKind[] = "weekdays";
    QString kind() const override { return QLatin1String(kKind); }
    QString text(const HouseIndex&) const override
    {
        using words::Conditions;
        QStringList names;
        for (int d : m_days)
            names << words::Time::tr(kDayLong[d - 1]);
        if (names.size() == 1)
            return Conditions::tr("it is a %1").arg(names.first());
        const QString last = names.takeLast();
        return Conditions::tr("it is a %1 or %2").arg(names.join(Conditions::tr(", ")), last);
    }
    CompiledSql sql() const override
    {
        CompiledSql s{QStringLiteral("SELECT 1 WHERE ? IN (%1)")
                          .arg(QStringList(m_days.size(), QStringLiteral("?")).join(QStringLiteral(", "))),
                      {SqlParam::weekday()}};
        for (int d : m_days)
            s.params << SqlParam::of(d);
        return s;
    }
    bool evaluate(const EvalContext& ctx) const override { return m_days.contains(ctx.weekday); }
    Millis nextChange(const EvalContext& ctx) const override { return nextMidnight(ctx); }
    QJsonObject toJson(const HouseIndex*) const override
    {
        QJsonArray a;
        for (int d : m_days)
            a.append(QLatin1String(kDayNames[d - 1]));
        return {{QStringLiteral("kind"), kind()}, {QStringLiteral("days"), a}};
    }

private:
    QList<int> m_days;
};

Result<ConditionPtr> parseWeekdays(const QJsonObject& o, const HouseIndex&, const QString& path)
{
    auto days = weekdaysFromJson(o.value(QStringLiteral("days")), path + QStringLiteral(".days"));
    if (!days)
        return fail(days.error());
    QList<int> sorted = days->values();
    std::sort(sorted.begin(), sorted.end());
    return ConditionPtr(std::make_shared<WeekdaysCondition>(sorted));
}

QString dateText(qint64 day)
{
    // Month names in the window's language (Language sets the default locale): "14 December 2026".
    return QLocale().toString(housetime::toDateTime(day * kDay).date(), QStringLiteral("d MMMM yyyy"));
}

QString dateJson(qint64 day)
{
    return housetime::toDateTime(day * kDay).date().toString(Qt::ISODate);
}

Result<qint64> dateField(const QJsonObject& o, const QString& key, const QString& path)
{
    const QString text = o.value(key).toString();
    const QDate d = QDate::fromString(text, Qt::ISODate);
    if (!d.isValid())
        return fail(QStringLiteral("%1.%2: %3 is not a date (write it like \"2026-12-24\")")
                        .arg(path, key, quoted(text)));
    return housetime::dayNumber(housetime::fromDateTime(d, QTime(0, 0)));
}

class DateCondition : public Condition
{
public:
    explicit DateCondition(qint64 day) : m_day(day) {}
    static constexpr char kKind[] = "date";
    QString kind() const override { return QLatin1String(kKind); }
    QString text(const HouseIndex&) const override
    {
        return words::Conditions::tr("it is %1").arg(dateText(m_day));
    }
    CompiledSql sql() const override
    {
        return {QStringLiteral("SELECT 1 WHERE ? = ?"), {SqlParam::day(), SqlParam::of(m_day)}};
    }
    bool evaluate(const EvalContext& ctx) const override { return ctx.day == m_day; }
    Millis nextChange(const EvalContext& ctx) const override { return nextMidnight(ctx); }
    QJsonObject toJson(const HouseIndex*) const override
    {
        return {{QStringLiteral("kind"), kind()}, {QStringLiteral("date"), dateJson(m_day)}};
    }

private:
    qint64 m_day;
};

class EveryDaysCondition : public Condition
{
public:
    EveryDaysCondition(int n, qint64 from) : m_n(n), m_from(from) {}
    static constexpr char kKind[] = "every_days";
    QString kind() const override { return QLatin1String(kKind); }
    QString text(const HouseIndex&) const override
    {
        if (m_n == 1)
            return words::Conditions::tr("it is any day from %1").arg(dateText(m_from));
        return words::Conditions::tr("it is one of every %1 days, counting from %2")
            .arg(m_n)
            .arg(dateText(m_from));
    }
    CompiledSql sql() const override
    {
        return {QStringLiteral("SELECT 1 WHERE ? >= ? AND (? - ?) % ? = 0"),
                {SqlParam::day(), SqlParam::of(m_from), SqlParam::day(), SqlParam::of(m_from),
                 SqlParam::of(m_n)}};
    }
    bool evaluate(const EvalContext& ctx) const override
    {
        return ctx.day >= m_from && (ctx.day - m_from) % m_n == 0;
    }
    Millis nextChange(const EvalContext& ctx) const override { return nextMidnight(ctx); }
    QJsonObject toJson(const HouseIndex*) const override
    {
        return {{QStringLiteral("kind"), kind()},
                {QStringLiteral("n"), m_n},
                {QStringLiteral("from"), dateJson(m_from)}};
    }

private:
    int m_n;
    qint64 m_from;
};

Result<ConditionPtr> parseEveryDays(const QJsonObject& o, const HouseIndex&, const QString& path)
{
    const int n = o.value(QStringLiteral("n")).toInt(0);
    if (n < 1 || n > 366)
        return fail(QStringLiteral("%1.n: the number of days must be between 1 and 366").arg(path));
    auto from = dateField(o, QStringLiteral("from"), path);
    if (!from)
        return fail(from.error());
    return ConditionPtr(std::make_shared<EveryDaysCondition>(n, *from));
}

} // namespace

Result<QSet<int>> weekdaysFromJson(const QJsonValue& v, const QString& path)
{
    if (!v.isArray() || v.toArray().isEmpty())
        return fail(QStringLiteral("%1: a list of days is needed, such as [\"Mon\", \"Wed\"]").arg(path));
    QSet<int> days;
    const QJsonArray a = v.toArray();
    for (int i = 0; i < a.size(); ++i) {
        const QString name = a.at(i).toString();
        int found = 0;
        for (int d = 0; d < 7; ++d)
            if (name.compare(QLatin1String(kDayNames[d]), Qt::CaseInsensitive) == 0 ||
                name.compare(QLatin1String(kDayLong[d]), Qt::CaseInsensitive) == 0)
                found = d + 1;
        if (!found)
            return fail(QStringLiteral("%1[%2]: %3 is not a day of the week")
                            .arg(path, QString::number(i), quoted(name)));
        days.insert(found);
    }
    return days;
}

QJsonArray weekdaysToJson(const QSet<int>& days)
{
    QList<int> sorted = days.values();
    std::sort(sorted.begin(), sorted.end());
    QJsonArray a;
    for (int d : sorted)
        a.append(QLatin1String(kDayNames[d - 1]));
    return a;
}

QString weekdaysText(const QSet<int>& days)
{
    QList<int> sorted = days.values();
    std::sort(sorted.begin(), sorted.end());
    // Said of a habit: "Mondays and Wednesdays" (the plural, as "on Mondays" needs it).
    static const char* const kPlural[] = {
        QT_TRANSLATE_NOOP("ts::Time", "Mondays"),    QT_TRANSLATE_NOOP("ts::Time", "Tuesdays"),
        QT_TRANSLATE_NOOP("ts::Time", "Wednesdays"), QT_TRANSLATE_NOOP("ts::Time", "Thursdays"),
        QT_TRANSLATE_NOOP("ts::Time", "Fridays"),    QT_TRANSLATE_NOOP("ts::Time", "Saturdays"),
        QT_TRANSLATE_NOOP("ts::Time", "Sundays")};
    QStringList names;
    for (int d : sorted)
        names << words::Time::tr(kPlural[d - 1]);
    if (names.size() <= 1)
        return names.join(QString());
    const QString last = names.takeLast();
    return words::Time::tr("%1 and %2").arg(names.join(words::Time::tr(", ")), last);
}

void registerTimeKinds(ConditionFactory& f)
{
    f.add<TimeOfDayCondition>(parseTime);
    f.add<WeekdaysCondition>(parseWeekdays);
    f.add<DateCondition>(
        [](const QJsonObject& o, const HouseIndex&, const QString& path) -> Result<ConditionPtr> {
            auto d = dateField(o, QStringLiteral("date"), path);
            if (!d)
                return fail(d.error());
            return ConditionPtr(std::make_shared<DateCondition>(*d));
        });
    f.add<EveryDaysCondition>(parseEveryDays);
}

namespace {
QJsonObject timeJson(std::initializer_list<std::pair<QString, QJsonValue>> fields)
{
    QJsonObject o{{QStringLiteral("kind"), QLatin1String(TimeOfDayCondition::kKind)}};
    for (const auto& [k, v] : fields)
        o.insert(k, v);
    return o;
}
} // namespace

QJsonObject conditionjson::timeAfter(Millis timeOfDay)
{
    return timeJson({{QStringLiteral("after"), clockText(timeOfDay)}});
}

QJsonObject conditionjson::timeBefore(Millis timeOfDay)
{
    return timeJson({{QStringLiteral("before"), clockText(timeOfDay)}});
}

QJsonObject conditionjson::timeBetween(Millis from, Millis to)
{
    return timeJson({{QStringLiteral("from"), clockText(from)}, {QStringLiteral("to"), clockText(to)}});
}

QJsonObject conditionjson::timePeriod(const QString& period)
{
    return timeJson({{QStringLiteral("period"), period}});
}

QJsonObject conditionjson::everyDays(int n, const QDate& from)
{
    return {{QStringLiteral("kind"), QLatin1String(EveryDaysCondition::kKind)},
            {QStringLiteral("n"), n},
            {QStringLiteral("from"), from.toString(Qt::ISODate)}};
}

QJsonObject conditionjson::weekdays(const QSet<int>& days)
{
    return {{QStringLiteral("kind"), QLatin1String(WeekdaysCondition::kKind)},
            {QStringLiteral("days"), weekdaysToJson(days)}};
}

bool conditionjson::isWeekdays(const QJsonObject& json)
{
    return json.value(QStringLiteral("kind")).toString() == QLatin1String(WeekdaysCondition::kKind);
}

bool conditionjson::isTime(const QJsonObject& json)
{
    return json.value(QStringLiteral("kind")).toString() == QLatin1String(TimeOfDayCondition::kKind);
}

} // namespace ts
