#include "core/behaviour/condition.h"

#include "core/behaviour/behaviour.h"
#include "core/store/sensorstore.h"
#include "core/util/plaintext.h"
#include "core/util/words.h"

#include <QRegularExpression>
#include <cmath>

namespace ts {

QVariantList CompiledSql::bind(Millis now) const
{
    QVariantList out;
    out.reserve(params.size());
    for (const SqlParam& p : params) {
        switch (p.source) {
        case SqlParam::Source::Value:
            out.append(p.value);
            break;
        case SqlParam::Source::Now:
            out.append(now);
            break;
        case SqlParam::Source::TimeOfDay:
            out.append(housetime::timeOfDay(now));
            break;
        case SqlParam::Source::Weekday:
            out.append(housetime::weekday(now));
            break;
        case SqlParam::Source::Day:
            out.append(housetime::dayNumber(now));
            break;
        }
    }
    return out;
}

QString CompiledSql::display() const
{
    QString out;
    int next = 0;
    for (const QChar c : statement) {
        if (c != QLatin1Char('?') || next >= params.size()) {
            out.append(c);
            continue;
        }
        const SqlParam& p = params.at(next++);
        switch (p.source) {
        case SqlParam::Source::Value:
            out.append(p.value.typeId() == QMetaType::QString
                           ? QStringLiteral("'%1'").arg(
                                 p.value.toString().replace(QLatin1Char('\''), QStringLiteral("''")))
                           : p.value.toString());
            break;
        case SqlParam::Source::Now:
            out.append(QStringLiteral(":now"));
            break;
        case SqlParam::Source::TimeOfDay:
            out.append(QStringLiteral(":time_of_day"));
            break;
        case SqlParam::Source::Weekday:
            out.append(QStringLiteral(":weekday"));
            break;
        case SqlParam::Source::Day:
            out.append(QStringLiteral(":day"));
            break;
        }
    }
    return out;
}

EvalContext EvalContext::at(const SensorStore& sensors, Millis now)
{
    const qint64 day = housetime::dayNumber(now);
    return EvalContext{sensors, now, housetime::timeOfDay(now), housetime::weekdayOfDay(day), day};
}

Millis Condition::nextChange(const EvalContext& ctx) const
{
    return ctx.now + 1;
}

Result<ConditionPtr> Condition::heldFor(Millis) const
{
    return fail(QStringLiteral("“%1” conditions cannot be given a duration").arg(kind()));
}

Result<Millis> parseDuration(const QJsonValue& v, const QString& field)
{
    using P = housetime::ParsedDuration::Problem;
    housetime::ParsedDuration d;
    if (v.isDouble()) {
        if (v.toDouble() < 0)
            return fail(QStringLiteral("%1: a duration cannot be negative").arg(field));
        d = housetime::durationFromNumber(v.toDouble(), kMaxDuration);
    } else if (v.isString()) {
        d = housetime::parseDuration(v.toString(), kMaxDuration);
    } else {
        return fail(
            QStringLiteral("%1: a duration is needed, such as \"30s\", \"5m\" or \"1h30m\"").arg(field));
    }
    switch (d.problem) {
    case P::None:
        return d.value;
    case P::TooLong:
        return fail(QStringLiteral("%1: a duration can be at most a year (366 days)").arg(field));
    case P::NotWholeMilliseconds:
        return fail(
            QStringLiteral("%1: a duration is counted in whole milliseconds (such as \"1.5s\" or 1500)")
                .arg(field));
    case P::NotADuration:
        break;
    }
    return fail(QStringLiteral("%1: %2 is not a duration (write it like \"30s\", \"5m\" or \"1h30m\")")
                    .arg(field, quoted(plaintext::shown(v.toString()))));
}

Result<int> priorityFromJson(const QJsonObject& o, const QString& path)
{
    const QJsonValue v = o.value(QStringLiteral("priority"));
    if (v.isUndefined() || v.isNull())
        return priority::kTaught;
    const double d = v.toDouble(-1);
    if (!v.isDouble() || d < 0 || d > 1000 || d != std::floor(d))
        return fail(
            QStringLiteral("%1priority: must be a whole number from 0 to 1000")
                .arg(path.isEmpty() || path.endsWith(QLatin1Char('.')) ? path : path + QLatin1Char('.')));
    return int(d);
}

QString durationJson(Millis d)
{
    return housetime::durationText(d);
}

QString quoted(const QString& text)
{
    return words::Conditions::tr("“%1”", "quotation marks around a name or words").arg(text);
}

} // namespace ts
