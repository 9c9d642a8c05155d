// The original's 'R' rules (MySQL over its Sensors, Users and Robot tables) read back into our
// condition kinds. Each SQL shape the original's Teach Me and its technical editor wrote is matched
// whole; anything else is refused with the reason, never guessed.
#include "core/behaviour/condition.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/houseindex.h"
#include "core/import/uhcontext.h"
#include "core/util/timeutil.h"

#include <QRegularExpression>

namespace ts::uh::detail {

namespace {

using QRE = QRegularExpression;
constexpr auto kCi = QRE::CaseInsensitiveOption;

// `SELECT * FROM Sensors WHERE sensorId = 51 AND value > 0 and lastUpdate+INTERVAL 120 SECOND <= NOW()`
// and the any-of form `WHERE (sensorId = 50 or sensorId = 51) AND status = 'on' ...`.
const QRE kSensorRule(
    QStringLiteral(
        R"re(^\s*SELECT\s+\*\s+FROM\s+Sensors\s+WHERE\s+(?:sensorId\s*=\s*(\d+)|\(\s*(sensorId\s*=\s*\d+)((?:\s+or\s+sensorId\s*=\s*\d+)*)\s*\))\s+AND\s+(value|status|lastActiveValue|lastStatus)\s*(=|!=|<>|>=|<=|>|<)\s*("[^"]*"|'[^']*'|-?[0-9.]+)(?:\s+and\s+lastUpdate\s*\+\s*INTERVAL\s+(\d+)\s+(SECOND|MINUTE|HOUR|DAY)\s*(<=|>=)\s*NOW\(\))?\s*;?\s*$)re"),
    kCi);
const QRE kTimeRule(
    QStringLiteral(
        R"(^\s*CALL\s+spBetweenTimeCheck\(\s*'(\d\d?:\d\d:\d\d)'\s*,\s*'(\d\d?:\d\d:\d\d)'\s*\)\s*;?\s*$)"),
    kCi);
const QRE kEveryRule(
    QStringLiteral(
        R"(^\s*SELECT\s+1\s+from\s+DUAL\s+Where\s+\(\s*SELECT\s+DATEDIFF\(\s*'(\d{4}-\d\d-\d\d)'\s*,\s*)"
        R"(DATE\(fnGetSchedulerDateTime\(\)\)\s*\)\s*%\s*(\d+)\s*=\s*0\s*\)\s*;?\s*$)"),
    kCi);
const QRE kTrueRule(QStringLiteral(R"(^\s*select\s+1\s*;?\s*$)"), kCi);
// Where the user or the robot is: its location, or one nested in it (two levels), as the original's
// Teach Me wrote it.
const QRE kWhereRule(
    QStringLiteral(
        R"(^\s*SELECT\s+locationId\s+FROM\s+(Users|Robot)\s+WHERE\s+\(\s*locationId\s+IN\s*\(.*)"
        R"(a\.locationId\s*=\s*(\d+)\s+AND\s+a\.locationId\s*=\s*b\.where.*\)\s+AND\s+(?:userId|robotId)\s*=\s*\d+\s*\))"
        R"(\s+or\s+\(\s*\d+\s*=\s*0\s+and\s+(?:userId|robotId)\s*=\s*\d+\s*\)\s*;?\s*$)"),
    kCi | QRE::DotMatchesEverythingOption);
const QRE kWithUserRule(
    QStringLiteral(R"(FROM\s+Robot\s+r\s*,\s*Users\s+u\s+WHERE.*r\.locationId\s*=\s*u\.locationId)"),
    kCi | QRE::DotMatchesEverythingOption);

QString unquote(const QString& v)
{
    if (v.size() >= 2 && (v.startsWith(QLatin1Char('"')) || v.startsWith(QLatin1Char('\''))))
        return v.mid(1, v.size() - 2);
    return v;
}

bool isQuoted(const QString& v)
{
    return v.startsWith(QLatin1Char('"')) || v.startsWith(QLatin1Char('\''));
}

Millis interval(const QString& n, const QString& unit)
{
    const qint64 v = n.toLongLong();
    const QString u = unit.toUpper();
    if (u == QLatin1String("MINUTE"))
        return v * kMinute;
    if (u == QLatin1String("HOUR"))
        return v * kHour;
    if (u == QLatin1String("DAY"))
        return v * kDay;
    return v * kSecond;
}

// The original's words for "active" and "inactive" of its sensor types (its SensorType table), and
// the ones its semantic sensors and editors used.
bool activeWord(const QString& w)
{
    static const QStringList words{QStringLiteral("on"),   QStringLiteral("open"), QStringLiteral("occupied"),
                                   QStringLiteral("full"), QStringLiteral("true"), QStringLiteral("high")};
    return words.contains(w.toLower());
}
bool inactiveWord(const QString& w)
{
    static const QStringList words{QStringLiteral("off"),   QStringLiteral("closed"),
                                   QStringLiteral("free"),  QStringLiteral("unoccupied"),
                                   QStringLiteral("empty"), QStringLiteral("false")};
    return words.contains(w.toLower());
}

// Whether a physical sensor's test means "active" (ours: 1) or "inactive" (0). Pressure mats in the
// 2013 house read 0 when someone sits (Sensors.status "Occupied" beside value 0); power monitors
// read watts, so "> N" is on and "= 0" off.
std::optional<bool> physicalActive(int type, const QString& field, const QString& op, const QString& value)
{
    const QString f = field.toLower();
    if (f == QLatin1String("status") || f == QLatin1String("laststatus") || isQuoted(value)) {
        const QString w = unquote(value);
        if (op != QLatin1String("="))
            return std::nullopt;
        if (activeWord(w))
            return true;
        if (inactiveWord(w))
            return false;
        bool number = false;
        const double v = w.toDouble(&number);
        if (!number)
            return std::nullopt;
        return physicalActive(type, QStringLiteral("value"), op, QString::number(v));
    }
    bool number = false;
    const double v = value.toDouble(&number);
    if (!number)
        return std::nullopt;
    if ((op == QLatin1String(">") && v >= 0) || (op == QLatin1String(">=") && v > 0))
        return true;
    if (op == QLatin1String("!=") || op == QLatin1String("<>"))
        return v == 0 ? std::optional<bool>(true) : std::nullopt;
    if (op != QLatin1String("="))
        return std::nullopt;
    if (type == 3) // pressure mat: 0 occupied, 1 free
        return v == 0 ? std::optional<bool>(true) : v == 1 ? std::optional<bool>(false) : std::nullopt;
    return v != 0;
}

// One semantic sensor compared with a word: its condition here.
Mapped semanticTest(const Semantic& s, const QString& word, bool equal)
{
    Mapped m;
    const QString w = word.toLower();
    QJsonObject c;
    switch (s.shape) {
    case Semantic::Shape::Tray: {
        static const QHash<QString, QString> states{{QStringLiteral("empty"), QStringLiteral("empty")},
                                                    {QStringLiteral("full"), QStringLiteral("full")},
                                                    {QStringLiteral("raised"), QStringLiteral("raised")},
                                                    {QStringLiteral("lowered"), QStringLiteral("lowered")}};
        if (!states.contains(w)) {
            m.problem = QStringLiteral("the tray is never %1 here").arg(quoted(word));
            return m;
        }
        c = conditionjson::tray(states.value(w));
        break;
    }
    case Semantic::Shape::Bool:
    case Semantic::Shape::Two: {
        const bool one =
            s.shape == Semantic::Shape::Bool ? w == QLatin1String("true") : w == s.active.toLower();
        c = conditionjson::semantic(s.id, one ? 1 : 0);
        break;
    }
    case Semantic::Shape::Split:
        if (!s.split.contains(w)) {
            m.problem = QStringLiteral("%1 is never %2").arg(quoted(s.name), quoted(word));
            return m;
        }
        c = conditionjson::semantic(s.split.value(w), 1);
        break;
    }
    if (!equal)
        c = conditionjson::negation(c);
    m.items << c;
    return m;
}

Mapped sensorRule(const QRegularExpressionMatch& mt, const Context& ctx)
{
    Mapped m;
    QList<int> ids;
    if (!mt.captured(1).isEmpty()) {
        ids << mt.captured(1).toInt();
    } else {
        static const QRE number(QStringLiteral(R"(\d+)"));
        for (auto it = number.globalMatch(mt.captured(2) + mt.captured(3)); it.hasNext();)
            ids << it.next().captured(0).toInt();
    }
    const QString field = mt.captured(4).toLower();
    QString op = mt.captured(5);
    if (op == QLatin1String("<>"))
        op = QStringLiteral("!=");
    const QString value = mt.captured(6);
    const bool hasInterval = !mt.captured(7).isEmpty();
    const Millis d = hasInterval ? interval(mt.captured(7), mt.captured(8)) : 0;
    const bool since = mt.captured(9) == QLatin1String("<="); // lastUpdate + D <= now: "for more than D"
    const bool last = field == QLatin1String("lastactivevalue") || field == QLatin1String("laststatus");
    if (last && (!hasInterval || since)) {
        m.problem =
            QStringLiteral("it asks the value the sensor had when last active without \"within the last\"");
        return m;
    }
    if (!last && hasInterval && !since) {
        m.problem = QStringLiteral("\"changed within the last %1 and still is\" is not a condition here")
                        .arg(housetime::formatDuration(d));
        return m;
    }
    if (hasInterval && since && d == 0)
        m.note = QStringLiteral("\"for more than 0 seconds\" is the value itself");
    QList<QJsonObject> parts;
    for (int id : ids) {
        QJsonObject plain;
        if (ctx.semantic.contains(id)) {
            if (op != QLatin1String("=") && op != QLatin1String("!=")) {
                m.problem = QStringLiteral("a semantic sensor is compared with %1").arg(op);
                return m;
            }
            Mapped s = semanticTest(ctx.semantic.value(id), unquote(value), op == QLatin1String("="));
            if (!s.problem.isEmpty()) {
                m.problem = s.problem;
                return m;
            }
            plain = s.items.first();
        } else {
            const int ours = ctx.physical(id);
            if (!ours) {
                m.problem = QStringLiteral("the sensor %1 (%2) has no counterpart in this house")
                                .arg(id)
                                .arg(quoted(ctx.originalName(id)));
                return m;
            }
            const SensorRow* row = ctx.original.value(id);
            const auto active = physicalActive(row ? row->typeId : -1, field, op, value);
            if (!active) {
                m.problem = QStringLiteral("%1 %2 %3 does not say whether the %4 is on or off")
                                .arg(field, op, value, ctx.house.sensorName(ours));
                return m;
            }
            bool number = false;
            const double threshold = unquote(value).toDouble(&number);
            if (number && op == QLatin1String(">") && threshold > 0)
                m.note = QStringLiteral("above %1 counts as %2 here (the sensor says only on or off)")
                             .arg(threshold)
                             .arg(ctx.house.valueWord(ours, 1));
            plain = conditionjson::sensor(ours, *active ? 1 : 0);
        }
        if (!hasInterval || d == 0)
            parts << plain;
        else if (since)
            parts << conditionjson::held(d, plain);
        else
            parts << conditionjson::within(d, plain);
    }
    if (parts.size() == 1) {
        m.items << parts.first();
    } else {
        QJsonArray of;
        for (const QJsonObject& p : parts)
            of.append(p);
        m.items << conditionjson::any(of);
    }
    return m;
}

Mapped whereRule(const QRegularExpressionMatch& mt, const Context& ctx)
{
    Mapped m;
    const bool person = mt.captured(1).compare(QLatin1String("Users"), Qt::CaseInsensitive) == 0;
    const int original = mt.captured(2).toInt();
    const int ours = ctx.location(original);
    const Location* l = ctx.house.location(ours);
    if (!l) {
        m.problem = QStringLiteral("the location %1 has no counterpart in this house").arg(original);
        return m;
    }
    if (l->kind == QLatin1String("room")) {
        if (person)
            m.items << conditionjson::personIn(ours);
        else
            m.items << conditionjson::sensor(sensorid::kRobotRoom, ours);
        return m;
    }
    if (!person && !l->robot) {
        m.problem = QStringLiteral("the robot cannot stand at the %1").arg(l->name);
        return m;
    }
    // The original counted the places nested in this one too (the Living Room Table is in the Sofa Area).
    QJsonArray of;
    auto at = [&](int place) {
        return person ? conditionjson::personAt(place) : conditionjson::robotAt(place);
    };
    of.append(at(ours));
    for (const LocationRow& r : ctx.data.locations)
        if (r.where == original && r.id != original)
            if (const int inner = ctx.location(r.id); inner && inner != ours)
                if (const Location* il = ctx.house.location(inner);
                    il && il->kind != QLatin1String("room") && (person ? il->person : il->robot))
                    of.append(at(inner));
    if (of.size() == 1)
        m.items << of.first().toObject();
    else
        m.items << conditionjson::any(of);
    return m;
}

} // namespace

Mapped mapRule(const Rule& rule, const Context& ctx)
{
    Mapped m;
    const QString& sql = rule.sql;
    if (auto mt = kSensorRule.match(sql); mt.hasMatch()) {
        m = sensorRule(mt, ctx);
    } else if (auto t = kTimeRule.match(sql); t.hasMatch()) {
        const QString to = t.captured(2);
        const std::optional<Millis> from = housetime::parseTimeOfDay(t.captured(1));
        const std::optional<Millis> until = housetime::parseTimeOfDay(to);
        if (!from || !until)
            m.problem = QStringLiteral("%1 is not a time of day").arg(quoted(from ? to : t.captured(1)));
        else if (to == QLatin1String("23:59:59"))
            m.items << conditionjson::timeAfter(*from);
        else
            m.items << conditionjson::timeBetween(*from, *until);
        if (to == QLatin1String("23:59:59"))
            m.note = QStringLiteral("until 23:59:59 is until midnight here");
    } else if (auto e = kEveryRule.match(sql); e.hasMatch()) {
        const int n = e.captured(2).toInt();
        if (n < 1) {
            m.problem = QStringLiteral("every %1 days is not a repetition").arg(n);
        } else {
            m.items << conditionjson::everyDays(n, QDate::fromString(e.captured(1), Qt::ISODate));
            if (n == 1)
                m.note = QStringLiteral("every day: always true");
        }
    } else if (kTrueRule.match(sql).hasMatch()) {
        m.note = QStringLiteral("\"select 1\" is always true: no condition is needed");
    } else if (auto w = kWhereRule.match(sql); w.hasMatch()) {
        m = whereRule(w, ctx);
    } else if (kWithUserRule.match(sql).hasMatch()) {
        m.problem = QStringLiteral("\"the robot is where the person is\" is not a condition here");
    } else {
        m.problem = QStringLiteral("this SQL is not one of the shapes the original's editors wrote");
    }
    if (m.problem.isEmpty() && rule.negated && !m.items.isEmpty())
        m.items[0] = conditionjson::negation(m.items.at(0));
    return m;
}

void collectSemanticValues(const Rule& rule, QHash<int, QStringList>& values)
{
    if (rule.type == QLatin1Char('R')) {
        const auto mt = kSensorRule.match(rule.sql);
        if (mt.hasMatch() && !mt.captured(1).isEmpty() && isQuoted(mt.captured(6)))
            values[mt.captured(1).toInt()] << unquote(mt.captured(6));
        return;
    }
    const QStringList p = rule.action.split(QLatin1Char(','));
    if (p.size() >= 4 && p.at(0).trimmed().compare(QLatin1String("cond"), Qt::CaseInsensitive) == 0)
        values[p.at(2).trimmed().toInt()] << p.at(3).trimmed();
    // A tap on a tablet's choice makes its predicate True.
    if (p.size() >= 4 && p.at(0).trimmed().compare(QLatin1String("aposs"), Qt::CaseInsensitive) == 0)
        if (const int predicate = possibilityPredicate(p.at(2).trimmed().toInt()))
            values[predicate] << QStringLiteral("True");
}

} // namespace ts::uh::detail
