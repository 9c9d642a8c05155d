// The original's 'A' rules (CSV commands for the Care-O-bot: `base,0,[x:y:theta],7,wait`,
// `speak,0,text,,wait`, `tray,0,up`, `cond,0,501,raised`, `sequence,0,lowerTray`, `light,0,yellow`,
// `torso,0,back`, `sleep,0,1`) as our actions. `GUI` questions are assembled in uhmapping.cpp, since
// they make behaviours of their own.
#include "core/behaviour/condition.h"
#include "core/behaviour/houseindex.h"
#include "core/import/uhcontext.h"
#include "core/robot/robot.h"

#include <QRegularExpression>
#include <cmath>

namespace ts::uh::detail {

namespace {

QJsonObject action(const QString& kind, bool wait)
{
    QJsonObject o{{QStringLiteral("do"), kind}};
    if (!wait)
        o.insert(QStringLiteral("wait"), false);
    return o;
}

bool hasWait(const QStringList& parts, int from)
{
    for (int i = from; i < parts.size(); ++i)
        if (parts.at(i).trimmed().compare(QLatin1String("wait"), Qt::CaseInsensitive) == 0)
            return true;
    return false;
}

// The tablet's "action possibilities" (`APoss,R,N,1|0`): the dump has no ActionPossibility table, so
// which predicate a tap sets is read from the sequences that answer them (docs/decisions.md 137).
const QHash<int, int>& possibilityPredicates()
{
    static const QHash<int, int> p{{200, 512}, {201, 514}, {202, 513}, {203, 518}, {204, 507}};
    return p;
}

// The Care-O-bot 3.6's faces (`expression,R,N[,name]`) by number and by name.
QString faceOf(const QStringList& p)
{
    static const QHash<QString, QString> names{{QStringLiteral("basic"), QStringLiteral("basic")},
                                               {QStringLiteral("joy"), QStringLiteral("happy")},
                                               {QStringLiteral("sad"), QStringLiteral("sad")},
                                               {QStringLiteral("surprised"), QStringLiteral("surprised")}};
    static const QHash<int, QString> numbers{{1, QStringLiteral("basic")},
                                             {2, QStringLiteral("sad")},
                                             {6, QStringLiteral("happy")},
                                             {7, QStringLiteral("surprised")}};
    const QString name = p.value(3).trimmed().toLower();
    if (!name.isEmpty())
        return names.value(name);
    return numbers.value(p.value(2).trimmed().toInt());
}

} // namespace

int possibilityPredicate(int possibility)
{
    return possibilityPredicates().value(possibility, 0);
}

QString calledSequence(const Rule& rule)
{
    const QStringList p = rule.action.split(QLatin1Char(','));
    if (p.size() >= 3 && p.at(0).trimmed().compare(QLatin1String("sequence"), Qt::CaseInsensitive) == 0)
        return p.mid(2).join(QLatin1Char(',')).trimmed();
    return {};
}

Mapped setSemantic(int original, const QString& word, const Context& ctx)
{
    Mapped m;
    auto it = ctx.semantic.constFind(original);
    if (it == ctx.semantic.constEnd()) {
        m.problem = QStringLiteral("the sensor %1 (%2) has no counterpart in this house")
                        .arg(original)
                        .arg(quoted(ctx.originalName(original)));
        return m;
    }
    const Semantic& s = *it;
    const QString w = word.trimmed().toLower();
    auto set = [](int id, double v) {
        return QJsonObject{{QStringLiteral("do"), QStringLiteral("set")},
                           {QStringLiteral("sensor"), id},
                           {QStringLiteral("value"), v}};
    };
    switch (s.shape) {
    case Semantic::Shape::Tray:
        m.note = QStringLiteral("the robot reports its tray itself");
        break;
    case Semantic::Shape::Bool:
        if (w != QLatin1String("true") && w != QLatin1String("false"))
            m.problem = QStringLiteral("%1 is True or False, not %2").arg(quoted(s.name), quoted(word));
        else
            m.items << set(s.id, w == QLatin1String("true") ? 1 : 0);
        break;
    case Semantic::Shape::Two:
        if (w == s.active.toLower())
            m.items << set(s.id, 1);
        else if (w == s.inactive.toLower())
            m.items << set(s.id, 0);
        else
            m.problem = QStringLiteral("%1 is %2 or %3, not %4")
                            .arg(quoted(s.name), s.active, s.inactive, quoted(word));
        break;
    case Semantic::Shape::Split: {
        // One True/False sensor per value the rules test: the one named is True, the others False.
        QList<QString> values = s.split.keys();
        std::sort(values.begin(), values.end());
        for (const QString& v : values)
            m.items << set(s.split.value(v), v == w ? 1 : 0);
        break;
    }
    }
    return m;
}

Mapped offerPossibility(const Rule& rule, const QStringList& p, const Context& ctx)
{
    Mapped m;
    const int possibility = p.value(2).trimmed().toInt();
    const QString on = p.value(3).trimmed();
    if (on != QLatin1String("0") && on != QLatin1String("1")) {
        m.problem =
            QStringLiteral("an action possibility is shown (1) or taken away (0), not %1").arg(quoted(on));
        return m;
    }
    const int predicate = possibilityPredicate(possibility);
    auto it = ctx.semantic.constFind(predicate);
    int sensor = 0;
    if (it != ctx.semantic.constEnd()) {
        if (it->shape == Semantic::Shape::Bool)
            sensor = it->id;
        else if (it->shape == Semantic::Shape::Split)
            sensor = it->split.value(QStringLiteral("true"));
        else if (it->shape == Semantic::Shape::Two &&
                 it->active.compare(QLatin1String("true"), Qt::CaseInsensitive) == 0)
            sensor = it->id;
    }
    if (!sensor) {
        m.problem = QStringLiteral("the tablet's action possibility %1 sets no predicate known here")
                        .arg(possibility);
        return m;
    }
    // The words the tablet showed: the rule's text between "::N::" and " to 1", without "(Dutch)".
    static const QRegularExpression words(
        QStringLiteral(R"(::\d+::\s*(.*?)\s*(\((?:dutch)\))?\s+to\s+[01]\s*$)"),
        QRegularExpression::CaseInsensitiveOption);
    const auto mt = words.match(rule.text.simplified());
    QString text = mt.hasMatch() ? mt.captured(1).trimmed() : QString();
    if (text.isEmpty())
        text = QStringLiteral("Choice %1").arg(possibility);
    QJsonObject o = action(QStringLiteral("offer"), true);
    o.insert(QStringLiteral("text"), text);
    o.insert(QStringLiteral("sensor"), sensor);
    if (on == QLatin1String("0"))
        o.insert(QStringLiteral("show"), false);
    m.items << o;
    m.note =
        QStringLiteral("choosing it on the screen sets %1 (the dump has no ActionPossibility table; read "
                       "from the sequences that answer it)")
            .arg(quoted(ctx.originalName(predicate)));
    return m;
}

Mapped mapAction(const Rule& rule, const Context& ctx)
{
    Mapped m;
    const QStringList p = rule.action.split(QLatin1Char(','));
    const QString cmd = p.value(0).trimmed().toLower();
    if (cmd == QLatin1String("base")) {
        const bool wait = hasWait(p, 4);
        const int loc = p.value(3).trimmed().toInt();
        if (loc == 999) {
            m.items << action(QStringLiteral("go_to_person"), wait);
            return m;
        }
        const int ours = ctx.location(loc);
        const Location* l = ctx.house.location(ours);
        if (!l) {
            m.problem = QStringLiteral("the location %1 has no counterpart in this house").arg(loc);
        } else if (!l->robot) {
            m.problem = QStringLiteral("the robot cannot stand at the %1").arg(l->name);
        } else {
            QJsonObject o = action(QStringLiteral("move_to"), wait);
            o.insert(QStringLiteral("place"), ours);
            m.items << o;
        }
        return m;
    }
    if (cmd == QLatin1String("speak")) {
        QString text = p.mid(2).join(QLatin1Char(','));
        bool wait = false;
        for (const QString& tail : {QStringLiteral(",,wait"), QStringLiteral(",wait")})
            if (text.endsWith(tail, Qt::CaseInsensitive)) {
                text.chop(tail.size());
                wait = true;
                break;
            }
        text = text.trimmed();
        if (text.isEmpty()) {
            m.problem = QStringLiteral("there is nothing to say");
            return m;
        }
        QJsonObject o = action(QStringLiteral("say"), wait);
        o.insert(QStringLiteral("text"), text);
        m.items << o;
        return m;
    }
    if (cmd == QLatin1String("tray")) {
        const QString pos = p.value(2).trimmed().toLower();
        // The Care-O-bot 3.6 said "deliverup" and "store" for raised and lowered.
        const bool up = pos == QLatin1String("up") || pos == QLatin1String("deliverup");
        if (!up && pos != QLatin1String("down") && pos != QLatin1String("store")) {
            m.problem = QStringLiteral("the tray does not go %1").arg(quoted(pos));
            return m;
        }
        QJsonObject o = action(QStringLiteral("tray"), hasWait(p, 3));
        o.insert(QStringLiteral("position"), up ? QStringLiteral("up") : QStringLiteral("down"));
        m.items << o;
        return m;
    }
    if (cmd == QLatin1String("cond")) {
        if (p.size() < 4) {
            m.problem = QStringLiteral("it names no sensor and value");
            return m;
        }
        return setSemantic(p.at(2).trimmed().toInt(), p.mid(3).join(QLatin1Char(',')), ctx);
    }
    if (cmd == QLatin1String("sequence")) {
        const QString name = calledSequence(rule);
        const Sequence* s = ctx.sequence(rule.house, name);
        if (!s) {
            m.problem = QStringLiteral("there is no sequence %1 in the dump").arg(quoted(name));
            return m;
        }
        QJsonObject o = action(QStringLiteral("skill"), true);
        o.insert(QStringLiteral("skill"),
                 ctx.sequenceNames.value(QStringLiteral("%1/%2").arg(s->house).arg(s->name.toLower())));
        m.items << o;
        return m;
    }
    if (cmd == QLatin1String("light")) {
        const QString colour = p.value(2).trimmed().toLower();
        if (!lightColours().contains(colour)) {
            m.problem = QStringLiteral("the light cannot be %1").arg(quoted(colour));
            return m;
        }
        QJsonObject o = action(QStringLiteral("light"), hasWait(p, 3));
        o.insert(QStringLiteral("colour"), colour);
        m.items << o;
        return m;
    }
    if (cmd == QLatin1String("torso")) {
        static const QHash<QString, Gesture> gestures{{QStringLiteral("front"), Gesture::LookDown},
                                                      {QStringLiteral("back"), Gesture::LeanBack},
                                                      {QStringLiteral("home"), Gesture::Home},
                                                      {QStringLiteral("shake"), Gesture::Shake},
                                                      {QStringLiteral("nod"), Gesture::Nod}};
        const QString g = p.value(2).trimmed().toLower();
        if (!gestures.contains(g)) {
            m.problem = QStringLiteral("the torso has no movement %1").arg(quoted(g));
            return m;
        }
        QJsonObject o = action(QStringLiteral("gesture"), hasWait(p, 3));
        o.insert(QStringLiteral("gesture"), gestureName(gestures.value(g)));
        m.items << o;
        return m;
    }
    if (cmd == QLatin1String("sleep")) {
        bool ok = false;
        const double seconds = p.value(2).trimmed().toDouble(&ok);
        if (!ok || seconds <= 0 || seconds > 86400) {
            m.problem = QStringLiteral("%1 is not a time to wait").arg(quoted(p.value(2)));
            return m;
        }
        // Whole seconds: a pause shorter than a second is one second here (the light's flashes).
        const qint64 s = std::max<qint64>(1, qint64(std::ceil(seconds)));
        if (double(s) != seconds)
            m.note = QStringLiteral("a wait of %1 s lasts %2 s here").arg(seconds).arg(s);
        QJsonObject o = action(QStringLiteral("wait"), true);
        o.insert(QStringLiteral("for"), durationJson(s * kSecond));
        m.items << o;
        return m;
    }
    if (cmd == QLatin1String("expression")) {
        const QString face = faceOf(p);
        if (face.isEmpty()) {
            m.problem =
                QStringLiteral("the screen has no face %1").arg(quoted(p.mid(2).join(QLatin1Char(','))));
            return m;
        }
        QJsonObject o = action(QStringLiteral("face"), true);
        o.insert(QStringLiteral("face"), face);
        m.items << o;
        return m;
    }
    if (cmd == QLatin1String("aposs"))
        return offerPossibility(rule, p, ctx);
    if (cmd == QLatin1String("head")) {
        // The Care-O-bot 3.6 turned its eyes; this robot's always look ahead, which is where "front" puts
        // them.
        if (p.value(2).trimmed().compare(QLatin1String("front"), Qt::CaseInsensitive) == 0)
            m.note = QStringLiteral("the robot's eyes always look to the front here");
        else
            m.problem =
                QStringLiteral("this robot's eyes always look to the front, not %1").arg(quoted(p.value(2)));
        return m;
    }
    if (cmd == QLatin1String("arm"))
        m.problem =
            QStringLiteral("this robot's arm takes no direct commands, only planned tasks (bring, take)");
    else
        m.problem = QStringLiteral("%1 is not a command this robot knows").arg(quoted(cmd));
    return m;
}

} // namespace ts::uh::detail
