// Reading planning domains (docs/planning.md): names resolved against the house, every refusal naming
// its field, and the checks that make a loaded domain safe to plan with (domain.h).
#include "core/planning/domain.h"
#include "core/util/jsonfile.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QSet>

namespace ts::planning {

namespace {

enum class Arg { Object, Place, Room, Any };

struct PredSpec
{
    const char* name;
    Pred pred;
    QList<Arg> args;
};

const QList<PredSpec>& predicates()
{
    static const QList<PredSpec> specs = {
        {"at", Pred::At, {Arg::Object, Arg::Place}},
        {"robot_at", Pred::RobotAt, {Arg::Place}},
        {"on_tray", Pred::OnTray, {Arg::Object}},
        {"with_person", Pred::WithPerson, {Arg::Object}},
        {"tray_free", Pred::TrayFree, {}},
        {"graspable", Pred::Graspable, {Arg::Object}},
        {"object", Pred::Object, {Arg::Object}},
        {"reachable", Pred::Reachable, {Arg::Place}},
        {"in_room", Pred::InRoom, {Arg::Place, Arg::Room}},
        {"same_room", Pred::SameRoom, {Arg::Place, Arg::Place}},
        {"person_at", Pred::PersonAt, {Arg::Place}},
        {"person_in", Pred::PersonIn, {Arg::Room}},
        {"near_person", Pred::NearPerson, {}},
        {"sensor", Pred::Sensor, {}},
        {"eq", Pred::Eq, {Arg::Any, Arg::Any}},
        {"not", Pred::Not, {}},
    };
    return specs;
}

QList<Arg> opArgs(Op op)
{
    return op == Op::GoToPerson ? QList<Arg>{}
           : op == Op::MoveTo   ? QList<Arg>{Arg::Place}
                                : QList<Arg>{Arg::Object};
}

QString names(const QStringList& l)
{
    return l.join(QStringLiteral(", "));
}

/// One method's variables while it is read: their names and which are bound so far.
struct Scope
{
    QStringList variables;
    QSet<int> bound;

    int index(const QString& name)
    {
        int i = static_cast<int>(variables.indexOf(name));
        if (i < 0) {
            variables.append(name);
            i = static_cast<int>(variables.size()) - 1;
        }
        return i;
    }
};

class Reader
{
public:
    Reader(const PlanWorld& world, const QStringList& taskNames, const QList<int>& arities)
        : m_world(world), m_taskNames(taskNames), m_arities(arities)
    {
    }

    Result<TaskDef> task(const QJsonObject& o, const QString& path);

private:
    Result<Method> method(const QJsonObject& o, const TaskDef& task, const QString& path);
    Result<Literal> literal(const QJsonValue& v, Scope& scope, bool binds, const QString& path);
    Result<SubTask> subtask(const QJsonValue& v, Scope& scope, const QString& path);
    Result<Term> term(const QJsonValue& v, Arg type, Scope& scope, bool binds, const QString& path);
    Result<int> constant(const QString& name, Arg type, const QString& path) const;
    bool alwaysFalse(const Literal& l) const;

    const PlanWorld& m_world;
    QStringList m_taskNames;
    QList<int> m_arities;
};

Result<int> Reader::constant(const QString& name, Arg type, const QString& path) const
{
    const int object = m_world.objectByName(name);
    const int place = m_world.placeByName(name);
    if (type == Arg::Object) {
        if (!object)
            return fail(QStringLiteral("%1: there is no object called \"%2\" in the house").arg(path, name));
        return object;
    }
    if (type == Arg::Any && object)
        return object;
    if (!place)
        return fail(QStringLiteral("%1: there is no %2 called \"%3\" in the house")
                        .arg(path,
                             type == Arg::Room    ? QStringLiteral("room")
                             : type == Arg::Place ? QStringLiteral("place")
                                                  : QStringLiteral("object or place"),
                             name));
    if (type == Arg::Room && m_world.roomOf(place) != place)
        return fail(QStringLiteral("%1: \"%2\" is a place, not a room").arg(path, name));
    return place;
}

Result<Term> Reader::term(const QJsonValue& v, Arg type, Scope& scope, bool binds, const QString& path)
{
    if (!v.isString() || v.toString().trimmed().isEmpty())
        return fail(QStringLiteral("%1: should be a ?variable or a name in quotes").arg(path));
    const QString s = v.toString().trimmed();
    if (s.startsWith(QLatin1Char('?'))) {
        static const QRegularExpression ok(QStringLiteral("^\\?[A-Za-z_][A-Za-z0-9_]*$"));
        if (!ok.match(s).hasMatch())
            return fail(QStringLiteral("%1: \"%2\" is not a variable name (a ? then letters, digits or _)")
                            .arg(path, s));
        const int i = scope.index(s);
        if (!scope.bound.contains(i)) {
            if (!binds)
                return fail(QStringLiteral(
                                "%1: unbound variable %2: no parameter or earlier condition gives it a value")
                                .arg(path, s));
        }
        return Term{true, i};
    }
    auto c = constant(s, type, path);
    if (!c)
        return fail(c.error());
    return Term{false, *c};
}

Result<Literal> Reader::literal(const QJsonValue& v, Scope& scope, bool binds, const QString& path)
{
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.isEmpty() || !a.at(0).isString())
        return fail(
            QStringLiteral("%1: a condition is a list starting with its name, e.g. [\"at\", \"?object\", "
                           "\"?place\"]")
                .arg(path));
    const QString name = a.at(0).toString();
    const PredSpec* spec = nullptr;
    QStringList known;
    for (const PredSpec& p : predicates()) {
        known << QString::fromLatin1(p.name);
        if (name == QLatin1String(p.name))
            spec = &p;
    }
    if (!spec)
        return fail(QStringLiteral("%1: \"%2\" is not a condition the planner knows (one of %3)")
                        .arg(path, name, names(known)));
    Literal l;
    l.pred = spec->pred;
    if (spec->pred == Pred::Not) {
        if (a.size() < 2)
            return fail(QStringLiteral("%1: \"not\" needs at least one condition").arg(path));
        // Variables first seen inside stay local to it: "no object is on the table".
        Scope inner = scope;
        for (int i = 1; i < a.size(); ++i) {
            auto in = literal(a.at(i), inner, true, QStringLiteral("%1[%2]").arg(path).arg(i));
            if (!in)
                return fail(in.error());
            l.inner.append(*in);
        }
        for (int i = static_cast<int>(scope.variables.size()); i < inner.variables.size(); ++i)
            scope.variables.append(inner.variables[i] + QStringLiteral("#local"));
        return l;
    }
    if (spec->pred == Pred::Sensor) {
        if (a.size() != 3 || !a.at(1).isString())
            return fail(QStringLiteral(
                            "%1: \"sensor\" takes a sensor's name and a value: [\"sensor\", \"Microwave\", "
                            "\"On\"]")
                            .arg(path));
        const int id = m_world.sensorByName(a.at(1).toString());
        if (!id)
            return fail(QStringLiteral("%1[1]: there is no sensor called \"%2\" in the house")
                            .arg(path, a.at(1).toString()));
        const PlanSensor* s = m_world.sensor(id);
        const QJsonValue want = a.at(2);
        if (want.isDouble())
            l.number = want.toDouble();
        else if (want.isBool())
            l.number = want.toBool() ? 1 : 0;
        else if (want.isString() && want.toString().compare(s->activeWord, Qt::CaseInsensitive) == 0)
            l.number = 1;
        else if (want.isString() && want.toString().compare(s->inactiveWord, Qt::CaseInsensitive) == 0)
            l.number = 0;
        else
            return fail(QStringLiteral("%1[2]: %2 is \"%3\" or \"%4\" (or a number)")
                            .arg(path, s->name, s->activeWord, s->inactiveWord));
        l.args = {Term{false, id}};
        return l;
    }
    if (a.size() - 1 != spec->args.size())
        return fail(QStringLiteral("%1: \"%2\" takes %3 argument(s), not %4")
                        .arg(path, name)
                        .arg(spec->args.size())
                        .arg(a.size() - 1));
    // eq binds its second argument only once the first is bound, and never both.
    QList<int> newlyBound;
    for (int i = 1; i < a.size(); ++i) {
        const bool mayBind = binds && (spec->pred != Pred::Eq || i == 2);
        auto t = term(a.at(i), spec->args[i - 1], scope, mayBind, QStringLiteral("%1[%2]").arg(path).arg(i));
        if (!t)
            return fail(t.error());
        if (t->variable && !scope.bound.contains(t->value))
            newlyBound.append(t->value);
        l.args.append(*t);
    }
    for (int i : newlyBound)
        scope.bound.insert(i);
    return l;
}

// A condition on constants that no house state can make true.
bool Reader::alwaysFalse(const Literal& l) const
{
    for (const Term& t : l.args)
        if (t.variable)
            return false;
    const auto arg = [&](int i) { return l.args[i].value; };
    switch (l.pred) {
    case Pred::Graspable:
        return !m_world.object(arg(0))->graspable;
    case Pred::Reachable:
    case Pred::RobotAt:
        return !m_world.place(arg(0))->robot;
    case Pred::InRoom:
        return m_world.roomOf(arg(0)) != arg(1);
    case Pred::SameRoom:
        return m_world.roomOf(arg(0)) != m_world.roomOf(arg(1));
    case Pred::Eq:
        return arg(0) != arg(1);
    default:
        return false;
    }
}

bool sameLiteral(const Literal& a, const Literal& b)
{
    if (a.pred != b.pred || a.args.size() != b.args.size() || a.number != b.number || !a.inner.isEmpty())
        return false;
    for (int i = 0; i < a.args.size(); ++i)
        if (a.args[i].variable != b.args[i].variable || a.args[i].value != b.args[i].value)
            return false;
    return true;
}

Result<SubTask> Reader::subtask(const QJsonValue& v, Scope& scope, const QString& path)
{
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.isEmpty() || !a.at(0).isString())
        return fail(
            QStringLiteral("%1: a step is a list starting with a task or an action, e.g. [\"!move_to\", "
                           "\"?place\"]")
                .arg(path));
    const QString name = a.at(0).toString();
    SubTask s;
    QList<Arg> types;
    if (name.startsWith(QLatin1Char('!'))) {
        int found = -1;
        QStringList ops;
        for (int i = 0; i < kOpCount; ++i) {
            ops << opName(Op(i));
            if (opName(Op(i)) == name)
                found = i;
        }
        if (found < 0)
            return fail(QStringLiteral("%1: \"%2\" is not an action of the robot (one of %3)")
                            .arg(path, name, names(ops)));
        s.primitive = true;
        s.op = Op(found);
        types = opArgs(s.op);
    } else {
        s.task = static_cast<int>(m_taskNames.indexOf(name));
        if (s.task < 0)
            return fail(
                QStringLiteral("%1: unknown task \"%2\" (the tasks are %3; the robot's actions start with !)")
                    .arg(path, name, names(m_taskNames)));
        types = QList<Arg>(m_arities[s.task], Arg::Any);
    }
    if (a.size() - 1 != types.size())
        return fail(QStringLiteral("%1: \"%2\" takes %3 argument(s), not %4")
                        .arg(path, name)
                        .arg(types.size())
                        .arg(a.size() - 1));
    for (int i = 1; i < a.size(); ++i) {
        auto t = term(a.at(i), types[i - 1], scope, false, QStringLiteral("%1[%2]").arg(path).arg(i));
        if (!t)
            return fail(t.error());
        s.args.append(*t);
    }
    return s;
}

Result<Method> Reader::method(const QJsonObject& o, const TaskDef& task, const QString& path)
{
    Method m;
    m.name = o.value(QStringLiteral("name")).toString().trimmed();
    if (m.name.isEmpty())
        return fail(QStringLiteral("%1.name: a method needs a name (it is shown in the history)").arg(path));
    Scope scope;
    for (const QString& p : task.params)
        scope.bound.insert(scope.index(p));
    const QJsonValue pre = o.value(QStringLiteral("pre"));
    if (!pre.isUndefined() && !pre.isArray())
        return fail(QStringLiteral("%1.pre: should be a list of conditions").arg(path));
    const QJsonArray pres = pre.toArray();
    for (int i = 0; i < pres.size(); ++i) {
        const QString p = QStringLiteral("%1.pre[%2]").arg(path).arg(i);
        auto l = literal(pres.at(i), scope, true, p);
        if (!l)
            return fail(l.error());
        if (alwaysFalse(*l))
            return fail(
                QStringLiteral("%1: this method can never apply: the condition is false in every house")
                    .arg(p));
        for (const Literal& earlier : m.pre)
            if (l->pred == Pred::Not && l->inner.size() == 1 && sameLiteral(l->inner[0], earlier))
                return fail(QStringLiteral(
                                "%1: this method can never apply: it asks for a condition and its opposite")
                                .arg(p));
        m.pre.append(*l);
    }
    const QJsonValue steps = o.value(QStringLiteral("do"));
    if (!steps.isArray())
        return fail(QStringLiteral("%1.do: should be a list of steps (it may be empty: nothing left to do)")
                        .arg(path));
    const QJsonArray list = steps.toArray();
    for (int i = 0; i < list.size(); ++i) {
        auto s = subtask(list.at(i), scope, QStringLiteral("%1.do[%2]").arg(path).arg(i));
        if (!s)
            return fail(s.error());
        m.subtasks.append(*s);
    }
    m.because = o.value(QStringLiteral("because")).toString().trimmed();
    static const QRegularExpression var(QStringLiteral("\\?[A-Za-z_][A-Za-z0-9_]*"));
    for (auto it = var.globalMatch(m.because); it.hasNext();) {
        const QString v = it.next().captured(0);
        const int i = static_cast<int>(scope.variables.indexOf(v));
        if (i < 0 || !scope.bound.contains(i))
            return fail(
                QStringLiteral("%1.because: unbound variable %2: no parameter or condition gives it a value")
                    .arg(path, v));
    }
    m.variables = scope.variables;
    return m;
}

Result<TaskDef> Reader::task(const QJsonObject& o, const QString& path)
{
    TaskDef t;
    t.name = o.value(QStringLiteral("task")).toString();
    for (const QJsonValue& p : o.value(QStringLiteral("params")).toArray())
        t.params.append(p.toString());
    t.noPlan = o.value(QStringLiteral("no_plan")).toString().trimmed();
    static const QRegularExpression var(QStringLiteral("\\?[A-Za-z_][A-Za-z0-9_]*"));
    for (auto it = var.globalMatch(t.noPlan); it.hasNext();) {
        const QString v = it.next().captured(0);
        if (!t.params.contains(v))
            return fail(
                QStringLiteral("%1.no_plan: unbound variable %2: only the task's parameters (%3) can be used")
                    .arg(path, v, names(t.params)));
    }
    const QJsonArray methods = o.value(QStringLiteral("methods")).toArray();
    if (methods.isEmpty())
        return fail(QStringLiteral("%1.methods: a task needs at least one method").arg(path));
    for (int i = 0; i < methods.size(); ++i) {
        const QString p = QStringLiteral("%1.methods[%2]").arg(path).arg(i);
        if (!methods.at(i).isObject())
            return fail(QStringLiteral("%1: a method must be an object").arg(p));
        auto m = method(methods.at(i).toObject(), t, p);
        if (!m)
            return fail(m.error());
        t.methods.append(*m);
    }
    return t;
}

struct Source
{
    QJsonObject json;
    QString file;
};

Result<Domain> loadAll(const QList<Source>& sources, const PlanWorld& world)
{
    // First every task's name and parameters, so a task may use one defined after it or in another file.
    QStringList taskNames;
    QList<int> arities;
    Domain d;
    static const QRegularExpression param(QStringLiteral("^\\?[A-Za-z_][A-Za-z0-9_]*$"));
    static const QRegularExpression taskName(QStringLiteral("^[a-z][a-z0-9_]*$"));
    for (const Source& s : sources) {
        if (s.json.value(QStringLiteral("format")).toString() != QLatin1String("teachshow-planning"))
            return fail(
                QStringLiteral("%1: format: should be \"teachshow-planning\" (is this a planning domain?)")
                    .arg(s.file));
        if (s.json.value(QStringLiteral("version")).toInt() != 1)
            return fail(QStringLiteral("%1: version: this program reads version 1").arg(s.file));
        if (!s.json.value(QStringLiteral("tasks")).isArray() ||
            s.json.value(QStringLiteral("tasks")).toArray().isEmpty())
            return fail(QStringLiteral("%1: tasks: should be a list of at least one task").arg(s.file));
        const QJsonArray tasks = s.json.value(QStringLiteral("tasks")).toArray();
        for (int i = 0; i < tasks.size(); ++i) {
            const QString p = QStringLiteral("%1: tasks[%2]").arg(s.file).arg(i);
            const QJsonObject t = tasks.at(i).toObject();
            const QString name = t.value(QStringLiteral("task")).toString();
            if (!taskName.match(name).hasMatch())
                return fail(
                    QStringLiteral("%1.task: a task's name is lower-case letters, digits and _ (\"bring\")")
                        .arg(p));
            if (taskNames.contains(name))
                return fail(QStringLiteral("%1.task: there is already a task called \"%2\"").arg(p, name));
            if (opName(Op::MoveTo) == name)
                return fail(QStringLiteral("%1.task: \"%2\" is an action of the robot").arg(p, name));
            const QJsonValue params = t.value(QStringLiteral("params"));
            if (!params.isUndefined() && !params.isArray())
                return fail(QStringLiteral("%1.params: should be a list of ?variables").arg(p));
            QSet<QString> seen;
            for (const QJsonValue& v : params.toArray()) {
                if (!param.match(v.toString()).hasMatch())
                    return fail(QStringLiteral("%1.params: \"%2\" is not a ?variable").arg(p, v.toString()));
                if (seen.contains(v.toString()))
                    return fail(QStringLiteral("%1.params: %2 is named twice").arg(p, v.toString()));
                seen.insert(v.toString());
            }
            taskNames.append(name);
            arities.append(static_cast<int>(params.toArray().size()));
        }
    }
    Reader reader(world, taskNames, arities);
    for (const Source& s : sources) {
        const QJsonArray tasks = s.json.value(QStringLiteral("tasks")).toArray();
        for (int i = 0; i < tasks.size(); ++i) {
            auto t = reader.task(tasks.at(i).toObject(), QStringLiteral("%1: tasks[%2]").arg(s.file).arg(i));
            if (!t)
                return fail(t.error());
            d.tasks.append(*t);
        }
        if (d.name.isEmpty()) {
            d.name = s.json.value(QStringLiteral("name")).toString();
            d.description = s.json.value(QStringLiteral("description")).toString();
        }
    }
    return d;
}

Result<Source> readSource(const QString& path)
{
    const QString file = QFileInfo(path).fileName();
    QByteArray bytes;
    if (path.startsWith(QLatin1Char(':'))) {
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            return fail(QStringLiteral("%1: the planning domain is not there").arg(file));
        bytes = f.readAll();
    } else {
        auto b = jsonfile::read(path, QStringLiteral("planning domain"), 4);
        if (!b)
            return fail(b.error());
        bytes = *b;
    }
    auto o =
        jsonfile::parseObject(bytes, file, QStringLiteral("a planning domain is an object with \"tasks\""));
    if (!o)
        return fail(o.error());
    return Source{*o, file};
}

} // namespace

QString opName(Op op)
{
    switch (op) {
    case Op::MoveTo:
        return QStringLiteral("!move_to");
    case Op::Grasp:
        return QStringLiteral("!grasp");
    case Op::Put:
        return QStringLiteral("!put");
    case Op::Offer:
        return QStringLiteral("!offer");
    case Op::Receive:
        return QStringLiteral("!receive");
    case Op::GoToPerson:
        return QStringLiteral("!go_to_person");
    }
    return {};
}

int opArity(Op op)
{
    return op == Op::GoToPerson ? 0 : 1;
}

int Domain::task(const QString& name) const
{
    for (int i = 0; i < tasks.size(); ++i)
        if (tasks[i].name == name)
            return i;
    return -1;
}

Result<Domain> loadDomain(const QJsonObject& json, const PlanWorld& world, const QString& file)
{
    return loadAll({Source{json, file}}, world);
}

Result<Domain> loadDomainFile(const QString& path, const PlanWorld& world)
{
    return loadDomainFiles({path}, world);
}

Result<Domain> loadDomainFiles(const QStringList& paths, const PlanWorld& world)
{
    QList<Source> sources;
    for (const QString& p : paths) {
        auto s = readSource(p);
        if (!s)
            return fail(s.error());
        sources.append(*s);
    }
    return loadAll(sources, world);
}

QStringList shippedDomainFiles()
{
    QStringList out;
    for (const QString& f :
         QDir(QStringLiteral(":/planning")).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
        out << QStringLiteral(":/planning/") + f;
    return out;
}

} // namespace ts::planning
