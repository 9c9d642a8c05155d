#include "core/behaviour/scheduler.h"

#include "core/behaviour/behaviourstore.h"
#include "core/behaviour/houseindex.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"
#include "core/util/faults.h"
#include "core/util/words.h"

#include <QHash>
#include <QSqlQuery>
#include <algorithm>
#include <limits>

namespace ts {

namespace {

// The paper's method: run the condition's SQL; a row means true. Statements are prepared once.
class SqlEvaluator
{
public:
    explicit SqlEvaluator(Database& db) : m_db(db) {}
    bool holds(const Condition& c, Millis now)
    {
        std::shared_ptr<Entry>& e = m_queries[&c];
        if (!e) {
            e = std::make_shared<Entry>(Entry{c.sql(), m_db.query()});
            e->query.prepare(e->sql.statement);
        }
        const QVariantList params = e->sql.bind(now);
        for (int i = 0; i < params.size(); ++i)
            e->query.bindValue(i, params.at(i));
        const bool row = e->query.exec() && e->query.next();
        e->query.finish();
        return row;
    }
    void clear() { m_queries.clear(); }

private:
    struct Entry
    {
        CompiledSql sql;
        QSqlQuery query;
    };
    Database& m_db;
    QHash<const Condition*, std::shared_ptr<Entry>> m_queries;
};

} // namespace

struct SchedulerSql : SqlEvaluator
{
    using SqlEvaluator::SqlEvaluator;
};

Scheduler::Scheduler(SensorStore& sensors, const HouseIndex& house, Robot& robot, quint64 seed,
                     QObject* parent)
    : QObject(parent), m_sensors(sensors), m_house(house), m_robot(robot), m_rng(seed),
      m_sql(std::make_unique<SchedulerSql>(sensors.database()))
{
}

Scheduler::~Scheduler() = default;

void Scheduler::setBehaviours(const QList<Behaviour>& behaviours)
{
    const int runningId = m_running >= 0 ? m_behaviours.at(m_running).id : 0;
    int found = -1;
    for (int i = 0; i < behaviours.size(); ++i)
        if (runningId && behaviours.at(i).id == runningId && behaviours.at(i).enabled)
            found = i;
    if (runningId && found < 0)
        stop(words::Behaviours::tr("it was changed, disabled or deleted"));
    m_sql->clear();
    // The executor points into the running behaviour's actions: keep that one's copy alive.
    if (found >= 0) {
        QList<Behaviour> copy = behaviours;
        copy[found] = m_behaviours.at(m_running);
        copy[found].priority = behaviours.at(found).priority;
        copy[found].interruptible = behaviours.at(found).interruptible;
        m_behaviours = copy;
        m_running = found;
    } else {
        m_behaviours = behaviours;
    }
    m_ticked = false; // the new behaviours have not been looked at yet
    m_skillIndex.clear();
    QSet<int> latched;
    for (int i = 0; i < m_behaviours.size(); ++i) {
        if (m_behaviours.at(i).isSkill)
            m_skillIndex.insert(skillKey(m_behaviours.at(i).name), i);
        if (m_behaviours.at(i).oncePerOccasion && m_doneThisOccasion.contains(m_behaviours.at(i).id))
            latched.insert(m_behaviours.at(i).id);
    }
    m_doneThisOccasion = latched;
}

Status Scheduler::reload()
{
    BehaviourStore store(m_sensors.database(), m_house);
    auto all = store.loadAll();
    if (!all)
        return fail(all.error());
    setBehaviours(*all);
    return {};
}

const Behaviour* Scheduler::running() const
{
    return m_running >= 0 ? &m_behaviours.at(m_running) : nullptr;
}

const Behaviour* Scheduler::skill(const QString& name) const
{
    auto it = m_skillIndex.constFind(skillKey(name));
    return it == m_skillIndex.constEnd() ? nullptr : &m_behaviours.at(*it);
}

bool Scheduler::holds(const Condition& c, const EvalContext& ctx) const
{
    if (m_evaluation == Evaluation::Sql)
        return m_sql->holds(c, ctx.now);
    return c.evaluate(ctx);
}

bool Scheduler::isEligible(const Behaviour& b) const
{
    return eligibleAt(b, EvalContext::at(m_sensors, m_sensors.clock().now()));
}

bool Scheduler::eligibleAt(const Behaviour& b, const EvalContext& ctx) const
{
    if (m_evaluation == Evaluation::Sql) {
        // The paper's method: every precondition's query, every tick.
        bool all = true;
        for (const ConditionPtr& c : b.preconditions)
            all = m_sql->holds(*c, ctx.now) && all;
        return all;
    }
    for (const ConditionPtr& c : b.preconditions)
        if (!c->evaluate(ctx))
            return false;
    return true;
}

// A running behaviour goes on while its preconditions hold, except the ones it changed itself.
const Condition* Scheduler::failing(const Behaviour& b, const EvalContext& ctx) const
{
    const QSet<int>& written = m_executor ? m_executor->written() : QSet<int>();
    for (const ConditionPtr& c : b.preconditions) {
        bool own = false;
        for (int id : c->sensorIds())
            own = own || written.contains(id);
        if (!own && !holds(*c, ctx))
            return c.get();
    }
    return nullptr;
}

void Scheduler::record(const Behaviour& b, HistoryEntry::Event event, const QString& detail,
                       const QString& reason)
{
    ++m_records;
    HistoryEntry e{m_now, b.id, b.name, b.userBehaviourId, event, detail, reason};
    if (m_history)
        faults::check(words::Store::tr("writing the history"), m_history->record(e));
    emit recorded(e);
}

void Scheduler::stop(const QString& reason)
{
    if (m_running >= 0)
        endRunning(HistoryEntry::Event::Stopped, reason);
}

void Scheduler::endRunning(HistoryEntry::Event event, const QString& reason)
{
    const Behaviour& b = m_behaviours.at(m_running);
    if (m_executor)
        m_executor->cancel();
    record(b, event, {}, reason);
    m_executor.reset();
    m_running = -1;
}

void Scheduler::startBehaviour(int index)
{
    m_running = index;
    const Behaviour& b = m_behaviours.at(index);
    record(b, HistoryEntry::Event::Started, {}, b.holdingText(m_house, m_sensors, m_now));
    ActionContext ctx{m_robot, m_sensors, m_house, m_outbox, b.name, m_now};
    m_executor = std::make_unique<Executor>(
        ctx, [this](const QString& name) { return skill(name); },
        [this](HistoryEntry::Event ev, const QString& detail, const QString& reason) {
            if (m_running >= 0)
                record(m_behaviours.at(m_running), ev, detail, reason);
        });
    m_executor->start(b);
}

void Scheduler::tick()
{
    m_now = m_sensors.clock().now();
    m_ticked = true;
    m_recordsAtTick = m_records;
    m_revisionAtTick = m_sensors.revision();
    const EvalContext ctx = EvalContext::at(m_sensors, m_now);
    m_eligible.clear();
    int best = std::numeric_limits<int>::min();
    QList<int> top;
    for (int i = 0; i < m_behaviours.size(); ++i) {
        const Behaviour& b = m_behaviours.at(i);
        if (!b.enabled || b.isSkill || i == m_running)
            continue;
        if (auto r = m_retry.constFind(b.id); r != m_retry.constEnd() && m_now < r->notBefore)
            continue;
        if (!eligibleAt(b, ctx)) {
            m_doneThisOccasion.remove(b.id); // the occasion is over: it may act on the next one
            continue;
        }
        if (m_doneThisOccasion.contains(b.id))
            continue;
        m_eligible.append(b.id);
        if (b.priority > best) {
            best = b.priority;
            top.clear();
        }
        if (b.priority == best)
            top.append(i);
    }

    if (m_running >= 0) {
        const Behaviour& r = m_behaviours.at(m_running);
        if (const Condition* c = failing(r, ctx)) {
            endRunning(HistoryEntry::Event::Stopped,
                       words::Behaviours::tr("%1 no longer holds").arg(c->text(m_house)));
        } else if (r.interruptible && !top.isEmpty() && best > r.priority) {
            const Behaviour& winner = m_behaviours.at(top.first());
            endRunning(HistoryEntry::Event::Preempted,
                       words::Behaviours::tr("%1 (priority %2) has a higher priority")
                           .arg(quoted(winner.name), QString::number(winner.priority)));
        } else {
            m_eligible.append(r.id);
        }
    }

    if (m_running < 0 && !top.isEmpty()) {
        std::uniform_int_distribution<int> pick(0, int(top.size()) - 1);
        startBehaviour(top.at(top.size() == 1 ? 0 : pick(m_rng)));
    }

    if (m_running >= 0 && m_executor) {
        const Executor::State st = m_executor->poll(m_now);
        if (st == Executor::State::Completed) {
            record(m_behaviours.at(m_running), HistoryEntry::Event::Completed, {},
                   words::Behaviours::tr("all its actions are done"));
            m_retry.remove(m_behaviours.at(m_running).id);
            if (m_behaviours.at(m_running).oncePerOccasion)
                m_doneThisOccasion.insert(m_behaviours.at(m_running).id);
            m_executor.reset();
            m_running = -1;
        } else if (st == Executor::State::Failed) {
            const Behaviour& failed = m_behaviours.at(m_running);
            Retry& retry = m_retry[failed.id];
            retry.failures = std::min(retry.failures + 1, 6);
            const Millis wait = std::min<Millis>(kMinute << (retry.failures - 1), 30 * kMinute);
            retry.notBefore = m_now + wait;
            record(failed, HistoryEntry::Event::Failed,
                   words::Behaviours::tr("it will try again after %1, at %2 at the earliest")
                       .arg(housetime::formatDuration(wait),
                            housetime::formatTimeOfDay(retry.notBefore).left(5)),
                   m_executor->failure());
            m_executor.reset();
            m_running = -1;
        }
    }
}

} // namespace ts

namespace ts {

// A tick that recorded nothing and changed no sensor left everything as it found it; the next one,
// seeing the same sensors, does the same, until time alone changes an answer.
Millis Scheduler::nextWake() const
{
    const Millis soon = m_now + 1;
    if (!m_ticked || m_records != m_recordsAtTick || m_sensors.revision() != m_revisionAtTick)
        return soon;
    const EvalContext ctx = EvalContext::at(m_sensors, m_now);
    Millis next = kNever;
    for (const Behaviour& b : m_behaviours) {
        if (!b.enabled || b.isSkill)
            continue;
        if (auto r = m_retry.constFind(b.id); r != m_retry.constEnd() && m_now < r->notBefore)
            next = std::min(next, r->notBefore);
        for (const ConditionPtr& c : b.preconditions)
            next = std::min(next, c->nextChange(ctx));
    }
    if (m_executor)
        next = std::min(next, m_executor->nextWake(m_now));
    return std::max(next, soon);
}

} // namespace ts
