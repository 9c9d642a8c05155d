#include "core/behaviour/explainer.h"

#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/houseindex.h"
#include "core/clock/clock.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"
#include "core/util/words.h"

#include <QSet>
#include <QVariant>

namespace ts {

namespace {

QString clockText(Millis t)
{
    return housetime::formatTimeOfDay(t).left(5);
}

bool readsOnly(const ConditionPtr& c, const QSet<int>& own)
{
    const QList<int> ids = c->sensorIds();
    if (ids.isEmpty())
        return false;
    for (int id : ids)
        if (!own.contains(id))
            return false;
    return true;
}

// The sensors as they were at `at`: one in-memory database with the sensors' rows rebuilt from the log
// (what SensorStore::applyChange would have written) and their log up to `at`, read by a SensorStore
// whose clock stands at `at`. The live store and database are only read.
struct PastHouse
{
    std::unique_ptr<Database> db;
    Clock clock = Clock::stepped(0);
    std::unique_ptr<SensorStore> store;
};

Result<std::unique_ptr<PastHouse>> pastHouse(const SensorStore& live, const QList<int>& ids, Millis at)
{
    auto past = std::make_unique<PastHouse>();
    auto db = Database::open(QStringLiteral(":memory:"));
    if (!db)
        return fail(db.error());
    past->db = std::move(db).value();
    past->clock = Clock::stepped(at);
    Database& src = live.database();
    for (int id : ids) {
        const SensorState* s = live.find(id);
        if (!s)
            continue;
        auto q = src.run(QStringLiteral("SELECT at, value FROM sensor_log WHERE sensor_id = ? AND at <= ?"
                                        " ORDER BY at, id"),
                         {id, at});
        if (!q)
            return fail(q.error());
        SensorState p = *s;
        bool first = true;
        p.lastActiveValue.reset();
        p.lastActiveAt.reset();
        while (q->next()) {
            const Millis t = q->value(0).toLongLong();
            const double v = q->value(1).toDouble();
            if (first) {
                p.value = p.previousValue = v;
                p.changedAt = t;
                first = false;
            } else {
                p = SensorStore::applyChange(p, v, t);
            }
            auto l = past->db->run(
                QStringLiteral("INSERT INTO sensor_log (sensor_id, at, value) VALUES (?, ?, ?)"), {id, t, v});
            if (!l)
                return fail(l.error());
        }
        if (first)
            continue; // no record of it at that time: it is left out, as a sensor that did not exist
        auto w = past->db->run(
            QStringLiteral("INSERT INTO sensors (id, name, kind, type, value, previous_value, changed_at,"
                           " last_active_value, last_active_at, active_word, inactive_word, momentary)"
                           " VALUES (?,?,?,?,?,?,?,?,?,?,?,?)"),
            {p.id, p.name, sensorKindName(p.kind), p.type, p.value, p.previousValue, p.changedAt,
             p.lastActiveValue ? QVariant(*p.lastActiveValue) : QVariant(QMetaType(QMetaType::Double)),
             p.lastActiveAt ? QVariant(*p.lastActiveAt) : QVariant(QMetaType(QMetaType::LongLong)),
             p.activeWord, p.inactiveWord, p.momentary ? 1 : 0});
        if (!w)
            return fail(w.error());
    }
    auto store = SensorStore::open(*past->db, past->clock);
    if (!store)
        return fail(store.error());
    past->store = std::move(store).value();
    return past;
}

} // namespace

Explainer::Explainer(BehaviourService& service, const SensorStore& sensors, const HouseIndex& house)
    : m_service(service), m_sensors(sensors), m_house(house)
{
}

Result<QList<bool>> Explainer::heldAt(const QList<ConditionPtr>& conditions, Millis at) const
{
    QList<int> ids;
    for (const ConditionPtr& c : conditions)
        ids << c->sensorIds();
    for (int id : ids)
        if (m_sensors.contains(id) && !m_sensors.valueAt(id, at))
            return fail(words::Behaviours::tr("I do not remember the house as far back as %1.")
                            .arg(housetime::format(at)));
    auto past = pastHouse(m_sensors, ids, at);
    if (!past)
        return fail(past.error());
    const EvalContext ctx = EvalContext::at(*(*past)->store, at);
    QList<bool> out;
    for (const ConditionPtr& c : conditions)
        out << c->evaluate(ctx);
    return out;
}

Result<Explanation> Explainer::explainBehaviour(const Behaviour& b, Millis at,
                                                const QList<int>& ownSensors) const
{
    if (at > m_sensors.clock().now())
        return fail(words::Behaviours::tr("%1 has not come yet: choose a time before now (%2).")
                        .arg(housetime::format(at), housetime::format(m_sensors.clock().now())));
    auto held = heldAt(b.preconditions, at);
    if (!held)
        return fail(held.error());
    const QSet<int> own(ownSensors.cbegin(), ownSensors.cend());
    Explanation e;
    e.at = at;
    e.behaviourName = b.name;
    e.allHeld = true;
    QStringList failed;
    for (int i = 0; i < b.preconditions.size(); ++i) {
        const ConditionPtr& c = b.preconditions.at(i);
        ConditionCheck check;
        check.held = held->at(i);
        check.bookkeeping = readsOnly(c, own);
        if (check.bookkeeping)
            check.text = check.held
                             ? words::Behaviours::tr("it had not done it yet for this occasion")
                             : words::Behaviours::tr("it had already done it for this occasion (it does it "
                                                     "again once the occasion is over)");
        else
            check.text = c->text(m_house);
        if (!check.held) {
            e.allHeld = false;
            failed << (check.bookkeeping ? words::Behaviours::tr("it had already done it for this occasion")
                                         : notHeldSentence(check.text));
        }
        e.checks << check;
    }
    const QString when = clockText(at);
    if (e.allHeld)
        e.verdict =
            words::Behaviours::tr("At %1 everything it waits for was true, so it could run.").arg(when);
    else {
        const QString last = failed.takeLast();
        const QString list = failed.isEmpty() ? last
                                              : failed.join(words::Behaviours::tr(", ")) +
                                                    words::Behaviours::tr(" and ") + last;
        e.verdict = words::Behaviours::tr("At %1 it did not run because: %2.").arg(when, list);
    }
    return e;
}

Result<Explanation> Explainer::explain(int userBehaviourId, Millis at) const
{
    auto ub = m_service.userBehaviour(userBehaviourId);
    if (!ub)
        return fail(ub.error());
    if (ub->createdAt > at)
        return fail(words::Behaviours::tr("At %1 you had not taught me %2 yet.")
                        .arg(housetime::format(at), quoted(ub->name)));
    auto group = m_service.generatedBehaviours(userBehaviourId);
    if (!group)
        return fail(group.error());
    const QSet<int> own(ub->sensorIds.cbegin(), ub->sensorIds.cend());
    // The behaviour that decides: the one called as the person called it; for a "whenever" group
    // that is "X-noticed", which sees the event (X itself only runs on the latch it sets).
    const Behaviour* main = nullptr;
    const Behaviour* noticed = nullptr;
    for (const Behaviour& b : *group) {
        if (b.name == ub->name)
            main = &b;
        else if (b.name == ub->name + QStringLiteral("-noticed"))
            noticed = &b;
    }
    if (!main)
        return fail(
            words::Behaviours::tr("%1 has no behaviour of its own to look at.").arg(quoted(ub->name)));
    bool taught = false;
    for (const ConditionPtr& c : main->preconditions)
        taught = taught || !readsOnly(c, own);
    const Behaviour& deciding = (!taught && noticed) ? *noticed : *main;
    auto e = explainBehaviour(deciding, at, ub->sensorIds);
    if (e)
        e->behaviourName = ub->name;
    return e;
}

QString Explainer::notHeldSentence(const QString& text)
{
    // The English sentences are turned round word by word; a translation says it its own way.
    const QString notSo = words::Behaviours::tr("it was not so that %1");
    if (notSo != QLatin1String("it was not so that %1"))
        return notSo.arg(text);
    if (text.startsWith(QLatin1String("either ")))
        return QStringLiteral("none of these was so: ") + text.mid(7);
    struct Swap
    {
        QLatin1String from, to;
    };
    static const Swap swaps[] = {{QLatin1String(" is not "), QLatin1String(" was ")},
                                 {QLatin1String(" has been "), QLatin1String(" had not been ")},
                                 {QLatin1String(" was "), QLatin1String(" was not ")},
                                 {QLatin1String(" is "), QLatin1String(" was not ")}};
    bool quotedPart = false;
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text.at(i);
        if (c == QChar(0x201C))
            quotedPart = true;
        else if (c == QChar(0x201D))
            quotedPart = false;
        if (quotedPart || c != QLatin1Char(' '))
            continue;
        for (const Swap& s : swaps)
            if (QStringView(text).mid(i).startsWith(s.from))
                return text.left(i) + s.to + text.mid(i + s.from.size());
    }
    return notSo.arg(text);
}

} // namespace ts
