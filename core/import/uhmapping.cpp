#include "core/import/uhmapping.h"

#include "core/behaviour/condition.h"
#include "core/behaviour/conditionjson.h"
#include "core/behaviour/houseindex.h"
#include "core/import/uhcontext.h"
#include "core/store/sensorstore.h"

#include <QSet>
#include <algorithm>

namespace ts::uh {

using namespace detail;

namespace detail {

namespace {
// The ZUYD apartment (experimental location 2) by what its sensors and places are. The UH house's
// own ids (1-59, and the locations the built-in house keeps) are the same here.
const QHash<int, int> kZuydSensors{{302, 59}, {303, 61}, {306, 49}, {301, 15}, {304, 16}, {305, 17}};
const QHash<int, int> kZuydPlaces{{602, 40}, {603, 42}, {604, 42}, {605, 15}, {606, 15},
                                  {607, 15}, {608, 15}, {609, 14}, {610, 5},  {611, 14}};
} // namespace

int Context::physical(int originalId) const
{
    if (kZuydSensors.contains(originalId))
        return kZuydSensors.value(originalId);
    if (originalId >= 1 && originalId <= 99 && house.sensor(originalId))
        return originalId;
    return 0;
}

int Context::location(int originalId) const
{
    if (kZuydPlaces.contains(originalId))
        return kZuydPlaces.value(originalId);
    if (originalId > 0 && originalId < 300 && house.location(originalId))
        return originalId;
    return 0;
}

QString Context::originalName(int originalId) const
{
    const SensorRow* r = original.value(originalId);
    return r ? r->name : QStringLiteral("sensor %1").arg(originalId);
}

const Sequence* Context::sequence(int houseId, const QString& name) const
{
    if (const Sequence* s = sequences.value(QStringLiteral("%1/%2").arg(houseId).arg(name.toLower())))
        return s;
    for (const Sequence& s : data.sequences)
        if (s.name.compare(name, Qt::CaseInsensitive) == 0)
            return &s;
    return nullptr;
}

} // namespace detail

QString resultName(MappedSequence::Result r)
{
    switch (r) {
    case MappedSequence::Result::Full:
        return QStringLiteral("imported");
    case MappedSequence::Result::Off:
        return QStringLiteral("switched off");
    case MappedSequence::Result::Refused:
        return QStringLiteral("refused");
    }
    return {};
}

namespace {

QString key(int house, const QString& name)
{
    return QStringLiteral("%1/%2").arg(house).arg(name.toLower());
}

bool negativeWord(const QString& w)
{
    static const QStringList words{
        QStringLiteral("false"),       QStringLiteral("null"),    QStringLiteral("notgiven"),
        QStringLiteral("notreminded"), QStringLiteral("lowered"), QStringLiteral("empty"),
        QStringLiteral("no"),          QStringLiteral("none"),    QStringLiteral("off")};
    return words.contains(w.toLower());
}

// A question on the tablet (`GUI,0,a@b@c`): the sensors it reports through.
struct GuiPlan
{
    QStringList targets;
    int asking = 0;
    QList<int> chose;
};

class Planner
{
public:
    Planner(const Data& data, const HouseIndex& house, const SensorStore& store)
        : m_ctx{data, house, {}, {}, {}, {}, {}, {}}, m_store(store)
    {
    }

    Mapping run();

private:
    int freeId(int band);
    QString freeName(const QString& name);
    void planSemantic();
    void planGui();
    QList<const Rule*> rulesOf(const Sequence& s) const;
    MappedSequence mapSequence(const Sequence& s) const;

    Context m_ctx;
    const SensorStore& m_store;
    Mapping m_out;
    QSet<QString> m_names;
    QHash<QString, GuiPlan> m_gui; ///< "house/sequence/ruleOrder"
    QSet<QString> m_refused;       ///< keys of refused sequences
    QSet<QString> m_called;        ///< keys of sequences run by others
};

int Planner::freeId(int band)
{
    const int from = band >= 700 ? 700 : 500, to = band >= 700 ? 899 : 699;
    if (band >= from && band <= to && !m_store.contains(band) && !m_ctx.usedIds.contains(band)) {
        m_ctx.usedIds.insert(band);
        return band;
    }
    for (int id = from; id <= to; ++id)
        if (!m_store.contains(id) && !m_ctx.usedIds.contains(id)) {
            m_ctx.usedIds.insert(id);
            return id;
        }
    return 0;
}

QString Planner::freeName(const QString& name)
{
    QString n = name;
    for (int i = 2; m_store.idByName(n) || m_names.contains(n.toLower()); ++i)
        n = QStringLiteral("%1 (2013%2)").arg(name, i == 2 ? QString() : QStringLiteral(" %1").arg(i));
    m_names.insert(n.toLower());
    return n;
}

QList<const Rule*> Planner::rulesOf(const Sequence& s) const
{
    QList<const Rule*> out;
    for (const Rule& r : m_ctx.data.rules)
        if (r.house == s.house && r.sequence == s.name)
            out << &r;
    return out;
}

void Planner::planSemantic()
{
    QHash<int, QStringList> values;
    QHash<int, QStringList> tested;
    for (const Sequence& s : m_ctx.data.sequences)
        for (const Rule* r : rulesOf(s)) {
            collectSemanticValues(*r, values);
            if (r->type == QLatin1Char('R'))
                collectSemanticValues(*r, tested);
        }
    QList<int> ids = values.keys();
    std::sort(ids.begin(), ids.end());
    for (int id : ids) {
        if (id < 500 || id > 899 || m_ctx.physical(id))
            continue;
        Semantic s;
        s.original = id;
        s.name = m_ctx.originalName(id);
        if (id == 500 || id == 501) {
            // The robot's tray: ours reports it itself (sensors 102 and 103).
            s.shape = Semantic::Shape::Tray;
            m_ctx.semantic.insert(id, s);
            m_out.sensorMap << qMakePair(QStringLiteral("%1 %2").arg(id).arg(s.name),
                                         id == 500 ? QStringLiteral("the robot's tray: full or empty")
                                                   : QStringLiteral("the robot's tray: raised or lowered"));
            continue;
        }
        // The values it takes, spelt as first seen (MySQL compared them without regard to case).
        QStringList words;
        QSet<QString> seen;
        const SensorRow* row = m_ctx.original.value(id);
        QStringList all = values.value(id);
        if (row && !row->value.isEmpty() && !row->value.at(0).isDigit())
            all << row->value;
        for (const QString& w : all)
            if (!seen.contains(w.toLower())) {
                seen.insert(w.toLower());
                words << w;
            }
        const bool boolean = std::all_of(seen.cbegin(), seen.cend(), [](const QString& w) {
            return w == QLatin1String("true") || w == QLatin1String("false");
        });
        const bool teachMe = id >= 700;
        SensorDef d;
        d.kind = SensorKind::Semantic;
        d.type = QStringLiteral("state");
        if (boolean || words.size() <= 2) {
            s.shape = boolean ? Semantic::Shape::Bool : Semantic::Shape::Two;
            if (!boolean) {
                const QString a = words.value(0), b = words.value(1);
                const bool aOff =
                    negativeWord(a) || (!negativeWord(b) && !b.isEmpty() && a.toLower() > b.toLower());
                s.active = aOff ? b : a;
                s.inactive = aOff ? a : (b.isEmpty() ? QStringLiteral("not ") + a : b);
            }
            s.id = freeId(id);
            d.id = s.id;
            d.name = freeName(s.name);
            d.activeWord = boolean ? QStringLiteral("True") : s.active;
            d.inactiveWord = boolean ? QStringLiteral("False") : s.inactive;
            const QString now = row ? row->value.toLower() : QString();
            // Teach Me's own flags (700-899) start as Teach Me made them: armed (decision 92).
            d.initialValue =
                teachMe ? 1 : (boolean ? now == QLatin1String("true") : now == s.active.toLower());
            m_out.sensors << d;
            m_out.sensorMap << qMakePair(QStringLiteral("%1 %2").arg(id).arg(s.name), quoted(d.name));
        } else {
            s.shape = Semantic::Shape::Split;
            QStringList split;
            for (const QString& w : words)
                if (tested.value(id).contains(w, Qt::CaseInsensitive))
                    split << w;
            if (split.isEmpty())
                split = words;
            QStringList made;
            for (const QString& w : split) {
                SensorDef v = d;
                v.id = freeId(id);
                v.name = freeName(QStringLiteral("%1: %2").arg(s.name, w));
                v.activeWord = QStringLiteral("True");
                v.inactiveWord = QStringLiteral("False");
                v.initialValue = row && row->value.compare(w, Qt::CaseInsensitive) == 0 ? 1 : 0;
                s.split.insert(w.toLower(), v.id);
                m_out.sensors << v;
                made << quoted(v.name);
            }
            m_out.sensorMap << qMakePair(QStringLiteral("%1 %2").arg(id).arg(s.name),
                                         made.join(QStringLiteral(", ")));
        }
        m_ctx.semantic.insert(id, s);
    }
}

void Planner::planGui()
{
    for (const Sequence& s : m_ctx.data.sequences)
        for (const Rule* r : rulesOf(s)) {
            if (r->type != QLatin1Char('A') ||
                !r->action.startsWith(QLatin1String("GUI,"), Qt::CaseInsensitive))
                continue;
            GuiPlan g;
            for (const QString& t : r->action.section(QLatin1Char(','), 2).split(QLatin1Char('@')))
                if (!t.trimmed().isEmpty())
                    g.targets << t.trimmed();
            auto def = [&](const QString& name) {
                SensorDef d;
                d.id = freeId(500);
                d.name = freeName(name);
                d.kind = SensorKind::Semantic;
                d.type = QStringLiteral("state");
                d.activeWord = QStringLiteral("True");
                d.inactiveWord = QStringLiteral("False");
                m_out.sensors << d;
                return d.id;
            };
            g.asking = def(QStringLiteral("%1: asking").arg(s.name));
            for (const QString& t : g.targets)
                g.chose << def(QStringLiteral("%1: chose %2").arg(s.name, t));
            m_gui.insert(QStringLiteral("%1/%2/%3").arg(s.house).arg(s.name).arg(r->order), g);
        }
}

MappedSequence Planner::mapSequence(const Sequence& s) const
{
    MappedSequence m;
    m.original = s;
    const QString name = m_ctx.sequenceNames.value(key(s.house, s.name));
    QJsonArray conditions, actions;
    QList<Planned> companions;
    bool latched = false;
    int actionRules = 0, actionsMapped = 0;
    for (const Rule* r : rulesOf(s)) {
        const QString label =
            QStringLiteral("%1 %2 (%3)")
                .arg(r->type == QLatin1Char('R') ? QStringLiteral("rule") : QStringLiteral("action"))
                .arg(r->order)
                .arg(quoted(r->text.simplified()));
        m.originalText << QStringLiteral("%1: %2").arg(
            r->type == QLatin1Char('R') ? QStringLiteral("if") : QStringLiteral("do"), r->text.simplified());
        Mapped got;
        if (r->type == QLatin1Char('R')) {
            got = mapRule(*r, m_ctx);
            for (const QJsonObject& c : got.items) {
                if (r->connector == 2 && !conditions.isEmpty()) {
                    const QJsonObject before = conditions.takeAt(conditions.size() - 1).toObject();
                    conditions.append(conditionjson::any(QJsonArray{before, c}));
                } else {
                    conditions.append(c);
                }
            }
        } else if (r->type == QLatin1Char('A')) {
            ++actionRules;
            const QString callee = calledSequence(*r);
            const Sequence* target = callee.isEmpty() ? nullptr : m_ctx.sequence(s.house, callee);
            if (target && m_refused.contains(key(target->house, target->name))) {
                got.problem = QStringLiteral("the sequence %1 it runs was refused").arg(quoted(callee));
            } else if (r->action.startsWith(QLatin1String("GUI,"), Qt::CaseInsensitive)) {
                const GuiPlan g =
                    m_gui.value(QStringLiteral("%1/%2/%3").arg(s.house).arg(s.name).arg(r->order));
                QJsonArray answers;
                for (int i = 0; i < g.targets.size(); ++i) {
                    const Sequence* t = m_ctx.sequence(s.house, g.targets.at(i));
                    if (!t || m_refused.contains(key(t->house, t->name))) {
                        got.problem =
                            QStringLiteral("the answer %1 runs a sequence that %2")
                                .arg(quoted(g.targets.at(i)), t ? QStringLiteral("was refused")
                                                                : QStringLiteral("is not in the dump"));
                        break;
                    }
                    answers.append(QJsonObject{{QStringLiteral("text"), g.targets.at(i)},
                                               {QStringLiteral("sensor"), g.chose.at(i)}});
                    Planned a;
                    a.name = QStringLiteral("%1: answered %2").arg(name, g.targets.at(i));
                    a.priority = int(s.priority);
                    a.interruptible = s.interruptible;
                    a.description =
                        QStringLiteral("The person chose %1 on the robot's screen (imported from %2).")
                            .arg(quoted(g.targets.at(i)), quoted(s.name));
                    a.conditions.append(conditionjson::semantic(g.chose.at(i), 1));
                    a.actions.append(QJsonObject{{QStringLiteral("do"), QStringLiteral("set")},
                                                 {QStringLiteral("sensor"), g.chose.at(i)},
                                                 {QStringLiteral("value"), 0}});
                    a.actions.append(QJsonObject{
                        {QStringLiteral("do"), QStringLiteral("skill")},
                        {QStringLiteral("skill"), m_ctx.sequenceNames.value(key(t->house, t->name))}});
                    companions << a;
                }
                if (got.problem.isEmpty()) {
                    QString question = s.description.simplified();
                    if (question.isEmpty())
                        question = s.name;
                    got.items << QJsonObject{{QStringLiteral("do"), QStringLiteral("ask")},
                                             {QStringLiteral("wait"), false},
                                             {QStringLiteral("question"), question},
                                             {QStringLiteral("answers"), answers},
                                             {QStringLiteral("asking"), g.asking}};
                    got.note = QStringLiteral(
                        "asked again once answered (while it is on the screen it is not asked again); "
                        "the answers are the sequences' names, as the original's tablet showed them");
                    if (!latched)
                        conditions.prepend(conditionjson::semantic(g.asking, 0));
                    latched = true;
                }
            } else {
                got = mapAction(*r, m_ctx);
            }
            for (const QJsonObject& a : got.items)
                actions.append(a);
            if (got.problem.isEmpty())
                ++actionsMapped;
        } else {
            got.problem = QStringLiteral("it is neither a rule (R) nor an action (A)");
        }
        if (!got.problem.isEmpty())
            m.problems << QStringLiteral("%1: %2").arg(label, got.problem);
        if (!got.note.isEmpty())
            m.notes << QStringLiteral("%1: %2").arg(label, got.note);
    }
    if (actionRules == 0) {
        m.result = MappedSequence::Result::Refused;
        m.faithful = false;
        m.problems << QStringLiteral("it has no actions in the dump");
        return m;
    }
    if (actionsMapped == 0 || actions.isEmpty()) {
        m.result = MappedSequence::Result::Refused;
        m.faithful = false;
        m.problems << QStringLiteral("none of its actions can be done here");
        return m;
    }
    m.faithful = m.problems.isEmpty();
    if (s.schedulable && conditions.isEmpty())
        m.problems << QStringLiteral(
            "it has no preconditions: scheduled, it would start again as soon as it ends, for ever");
    m.result = m.problems.isEmpty() ? MappedSequence::Result::Full : MappedSequence::Result::Off;
    const bool skill = !s.schedulable || m_called.contains(key(s.house, s.name));
    QString description = s.description.simplified();
    description +=
        (description.isEmpty() ? QString() : QStringLiteral(" ")) +
        QStringLiteral("(Imported from the UH robot house database, 2013: %1.)").arg(quoted(s.name));
    if (!m.problems.isEmpty())
        description +=
            QStringLiteral(" Switched off on import: %1.").arg(m.problems.join(QStringLiteral("; ")));
    auto planned = [&](const QString& n, bool isSkill) {
        Planned p;
        p.name = n;
        p.skill = isSkill;
        p.priority = int(s.priority);
        p.interruptible = s.interruptible;
        p.enabled = isSkill || m.result == MappedSequence::Result::Full;
        p.description = description;
        p.conditions = conditions;
        p.actions = actions;
        return p;
    };
    if (skill)
        m.behaviours << planned(name, true);
    if (s.schedulable)
        m.behaviours << planned(skill ? name + QStringLiteral(" (scheduled)") : name, false);
    for (Planned& c : companions) {
        c.enabled = m.result == MappedSequence::Result::Full;
        m.behaviours << c;
    }
    return m;
}

Mapping Planner::run()
{
    for (const SensorRow& r : m_ctx.data.sensors)
        m_ctx.original.insert(r.id, &r);
    for (const LocationRow& l : m_ctx.data.locations)
        m_ctx.places.insert(l.id, &l);
    QHash<QString, int> houses;
    for (const Sequence& s : m_ctx.data.sequences) {
        m_ctx.sequences.insert(key(s.house, s.name), &s);
        houses[s.name.toLower()] += 1;
    }
    for (const Sequence& s : m_ctx.data.sequences) {
        // The same name in two houses: the other house's gets its name after it.
        const QString n =
            houses.value(s.name.toLower()) > 1 && s.house != 1
                ? QStringLiteral("%1 (%2)").arg(
                      s.name, s.house == 2 ? QStringLiteral("ZUYD") : QStringLiteral("house %1").arg(s.house))
                : s.name;
        m_ctx.sequenceNames.insert(key(s.house, s.name), n);
        for (const Rule& r : m_ctx.data.rules)
            if (r.house == s.house && r.sequence == s.name && r.type == QLatin1Char('A'))
                for (const QString& callee :
                     r.action.startsWith(QLatin1String("GUI,"), Qt::CaseInsensitive)
                         ? r.action.section(QLatin1Char(','), 2).split(QLatin1Char('@'))
                         : QStringList{calledSequence(r)})
                    if (const Sequence* t =
                            callee.trimmed().isEmpty() ? nullptr : m_ctx.sequence(s.house, callee.trimmed()))
                        m_called.insert(key(t->house, t->name));
    }
    for (const Rule& r : m_ctx.data.rules)
        if (!m_ctx.sequences.contains(key(r.house, r.sequence)))
            m_out.ignored << QStringLiteral("%1 %2 of %3 (%4)")
                                 .arg(r.type == QLatin1Char('R') ? QStringLiteral("rule")
                                                                 : QStringLiteral("action"))
                                 .arg(r.order)
                                 .arg(quoted(r.sequence), quoted(r.text.simplified()));
    planSemantic();
    planGui();
    // A refused sequence cannot be run by others: map until the refusals settle.
    QList<MappedSequence> mapped;
    for (int round = 0; round < 100; ++round) {
        mapped.clear();
        bool more = false;
        for (const Sequence& s : m_ctx.data.sequences) {
            mapped << mapSequence(s);
            if (mapped.last().result == MappedSequence::Result::Refused &&
                !m_refused.contains(key(s.house, s.name))) {
                m_refused.insert(key(s.house, s.name));
                more = true;
            }
        }
        if (!more)
            break;
    }
    // A behaviour that runs a sequence with something left out is not faithful either.
    QHash<QString, int> index;
    for (int i = 0; i < mapped.size(); ++i)
        index.insert(key(mapped.at(i).original.house, mapped.at(i).original.name), i);
    for (bool changed = true; changed;) {
        changed = false;
        for (MappedSequence& m : mapped) {
            if (!m.faithful || m.result == MappedSequence::Result::Refused)
                continue;
            for (const Rule* r : rulesOf(m.original)) {
                const Sequence* t = m_ctx.sequence(m.original.house, calledSequence(*r));
                const int at = t ? index.value(key(t->house, t->name), -1) : -1;
                if (at < 0 || mapped.at(at).faithful)
                    continue;
                m.result = MappedSequence::Result::Off;
                m.faithful = false;
                m.problems << QStringLiteral(
                                  "action %1 (%2): the sequence %3 it runs is not imported faithfully")
                                  .arg(r->order)
                                  .arg(quoted(r->text.simplified()), quoted(t->name));
                for (Planned& p : m.behaviours) {
                    p.enabled = p.skill;
                    p.description += QStringLiteral(" Switched off on import: %1.").arg(m.problems.last());
                }
                changed = true;
                break;
            }
        }
    }
    m_out.sequences = mapped;
    return m_out;
}

} // namespace

Mapping mapDump(const Data& data, const HouseIndex& house, const SensorStore& sensors)
{
    return Planner(data, house, sensors).run();
}

} // namespace ts::uh
