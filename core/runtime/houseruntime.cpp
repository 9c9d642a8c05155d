#include "core/runtime/houseruntime.h"

#include "core/behaviour/planbridge.h"
#include "core/clock/clock.h"
#include "core/runtime/savedtime.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"
#include "core/util/faults.h"
#include "core/util/words.h"

#include <QMetaMethod>
#include <algorithm>
#include <limits>

namespace ts {

HouseRuntimeOptions defaultRuntimeOptions()
{
    return HouseRuntimeOptions{};
}

HouseRuntime::HouseRuntime(Database& db, SensorStore& store, Clock& clock, World& source,
                           const HouseRuntimeOptions& options, QObject* parent)
    : QObject(parent), m_db(db), m_store(store), m_clock(clock), m_source(source), m_options(options)
{
    // Every part exists from here on, so the accessors are always safe; open() does what can fail.
    m_index.reset(new HouseIndex(m_db, m_store)); // read in open()
    m_service = std::make_unique<BehaviourService>(m_db, m_store, *m_index);
    m_history = std::make_unique<ActionHistory>(m_db);
    m_outbox = std::make_unique<Outbox>(m_db);
    m_outbox->setChannel(m_options.delivery);
    m_activities = std::make_unique<learn::ActivityStore>(m_db, m_store);
    m_recogniser = std::make_unique<learn::Recogniser>(*m_activities);
    m_retention = std::make_unique<LogRetention>(m_db, m_store);
    m_scheduler = std::make_unique<Scheduler>(m_store, *m_index, m_source.robot(), m_options.seed);
    m_scheduler->setHistory(m_history.get());
    m_scheduler->setOutbox(m_outbox.get());
    m_scheduler->setEvaluation(m_options.evaluation);
    // What Teach Me, an import or the technical view changes runs from the next tick.
    connect(m_service.get(), &BehaviourService::changed, this, [this] {
        if (m_open)
            faults::check(words::Store::tr("loading the behaviours again"), m_scheduler->reload());
    });
    m_nextTick = m_clock.now();
}

HouseRuntime::~HouseRuntime()
{
    if (m_stepped)
        faults::check(words::Store::tr("saving the house's time"), saveTime());
}

Status HouseRuntime::open()
{
    resumeTime();
    if (Status s = m_index->refresh(); !s)
        return s;
    if (Status s = m_service->ensureBuiltInSkills(); !s)
        return s;
    checkDomains();
    if (m_options.recognise)
        if (Status s = m_recogniser->reload(); !s)
            return s;
    // The person's choice of how long the detailed log is kept, applied at every start.
    if (m_options.retention)
        if (auto thinned = m_retention->apply(); !thinned)
            return fail(thinned.error());
    if (Status s = m_scheduler->reload(); !s)
        return s;
    m_nextTick = m_clock.now();
    m_nextSave = m_clock.now() + m_options.saveTimeEvery;
    m_open = true;
    return {};
}

void HouseRuntime::checkDomains()
{
    m_index->setPlanningFolder(m_options.planningFolder.isEmpty() ? planbridge::folderBeside(m_db.path())
                                                                  : m_options.planningFolder);
    // A technician's domain that does not check is left out, and said so; the shipped ones still plan.
    auto d = planbridge::domains(planbridge::world(*m_index), m_index->planningFolder());
    if (!d) {
        m_notices << words::Actions::tr("I cannot fetch or carry anything: %1").arg(d.error());
        return;
    }
    for (const QString& why : d->refused)
        m_notices << words::Actions::tr("A planning file was left out: %1").arg(why);
}

void HouseRuntime::resumeTime()
{
    const std::optional<Millis> stored = savedtime::load(m_db);
    if (!stored)
        return;
    const Millis now = m_clock.now();
    if (m_options.resume) {
        if (*stored != now)
            m_clock.jumpTo(*stored);
        return;
    }
    if (*stored > now)
        m_notices << words::Time::tr("This house was last run until %1, later than the start, %2: time has "
                                     "moved backwards, so what happened after %2 is ignored.")
                         .arg(housetime::format(*stored), housetime::format(now));
}

Status HouseRuntime::saveTime()
{
    return savedtime::save(m_db, m_clock.now());
}

void HouseRuntime::setEvents(const QList<ScriptEvent>& events)
{
    setEvents(ScriptStream(events));
}

void HouseRuntime::setEvents(ScriptStream events)
{
    m_events = std::move(events);
    const Millis now = m_clock.now();
    while (const ScriptEvent* e = m_events.peek()) {
        if (e->at >= now)
            break;
        m_events.pop();
    }
}

void HouseRuntime::applyDue(Millis now)
{
    while (const ScriptEvent* next = m_events.peek()) {
        if (next->at > now)
            break;
        const ScriptEvent e = *next;
        m_events.pop();
        const Status s = m_source.apply(e);
        if (!s)
            m_problems << s.error();
        if (m_onEvent)
            m_onEvent(e, s);
    }
}

void HouseRuntime::tickDue(Millis now)
{
    if (now < m_nextTick)
        return;
    tick(now);
    // Ticks stay on the grid start + k * 500 ms, whatever the steps were.
    m_nextTick += ((now - m_nextTick) / Scheduler::kTickPeriod + 1) * Scheduler::kTickPeriod;
}

void HouseRuntime::tick(Millis now)
{
    ++m_ticks;
    m_lastTick = now;
    const quint64 revision = m_store.revision();
    emit ticking(now);
    if (m_options.recognise && m_recogniser->modelCount() > 0) {
        faults::check(words::Store::tr("recognising the activities"), m_recogniser->onTick(now));
        emit recognised();
    }
    if (m_options.retention)
        m_retention->onTick(now);
    const bool tryingOut = m_tryOut != nullptr;
    if (tryingOut) {
        const Executor::State state = m_tryOut->poll(now);
        if (state == Executor::State::Completed || state == Executor::State::Failed)
            m_tryOut.reset();
    } else {
        m_scheduler->tick();
    }
    if (m_options.saveTimeEvery > 0 && now >= m_nextSave && m_open) {
        faults::check(words::Store::tr("saving the house's time"), saveTime());
        m_nextSave = now + m_options.saveTimeEvery;
    }
    // The scheduler's next wake speaks for this tick only when it ticked in it.
    m_tickChanged = tryingOut || m_store.revision() != revision;
    emit ticked(now);
}

Millis HouseRuntime::nextStepTime(Millis now, Millis end) const
{
    const Millis step = std::max<Millis>(1, m_source.stepSize());
    Millis next = std::min({now + step, m_nextTick, end});
    if (const ScriptEvent* e = m_events.peek())
        next = std::min(next, std::max(now + 1, e->at));
    return next;
}

bool HouseRuntime::ticksWatched() const
{
    return isSignalConnected(QMetaMethod::fromSignal(&HouseRuntime::ticking)) ||
           isSignalConnected(QMetaMethod::fromSignal(&HouseRuntime::ticked)) ||
           (m_options.recognise && m_recogniser->modelCount() > 0 &&
            isSignalConnected(QMetaMethod::fromSignal(&HouseRuntime::recognised)));
}

Millis HouseRuntime::jumpTarget(Millis end) const
{
    const Millis now = m_clock.now();
    // Only from a tick that changed nothing: the next one, seeing the same house, repeats it.
    if (!m_options.jumping || m_lastTick != now || m_tickChanged || m_tryOut || ticksWatched())
        return now;
    constexpr Millis period = Scheduler::kTickPeriod;
    // m_nextTick is the first grid tick after now; this is the first at or after t.
    const auto gridAtOrAfter = [&](Millis t) {
        return t <= m_nextTick ? m_nextTick : m_nextTick + (t - m_nextTick + period - 1) / period * period;
    };
    Millis wake = m_scheduler->nextWake();
    if (m_options.retention)
        wake = std::min(wake, m_retention->nextDue());
    if (m_options.recognise && m_recogniser->modelCount() > 0)
        wake = std::min(wake, m_recogniser->nextChange());
    Millis target = wake < end ? std::min(end, gridAtOrAfter(wake)) : end;
    if (const ScriptEvent* e = m_events.peek())
        target = std::min(target, e->at);
    // The source's own change must happen in real steps: stop at the last grid tick before it.
    if (const Millis change = m_source.nextChange(); change <= target) {
        if (change <= m_nextTick)
            return now;
        target = std::min(target, m_nextTick + (change - m_nextTick - 1) / period * period);
    }
    return target;
}

void HouseRuntime::advanceTo(Millis next)
{
    const Millis now = m_clock.now();
    m_clock.advance(next - now);
    m_stepped = true;
    ++m_steps;
    m_source.step(next - now);
    applyDue(next);
    tickDue(next);
}

void HouseRuntime::skipTo(Millis target)
{
    const Millis now = m_clock.now();
    m_clock.advance(target - now);
    m_stepped = true;
    ++m_jumps;
    m_source.skip(target - now);
    // The grid ticks before target are left out; one at target is done by tickDue.
    constexpr Millis period = Scheduler::kTickPeriod;
    if (target > m_nextTick) {
        const Millis left = (target - m_nextTick - 1) / period + 1;
        m_skippedTicks += left;
        m_nextTick += left * period;
    }
    applyDue(target);
    tickDue(target);
}

void HouseRuntime::runUntil(Millis end)
{
    applyDue(m_clock.now());
    tickDue(m_clock.now());
    while (m_clock.now() < end) {
        const Millis target = jumpTarget(end);
        if (target > m_clock.now())
            skipTo(target);
        else
            advanceTo(nextStepTime(m_clock.now(), end));
    }
}

void HouseRuntime::step()
{
    applyDue(m_clock.now());
    tickDue(m_clock.now());
    advanceTo(nextStepTime(m_clock.now(), std::numeric_limits<Millis>::max()));
}

bool HouseRuntime::jumpTo(Millis t)
{
    if (t <= m_clock.now())
        return false;
    m_clock.jumpTo(t);
    m_stepped = true;
    m_nextTick = t;
    step();
    return true;
}

void HouseRuntime::tryOut(const Behaviour& b, const QString& reason)
{
    m_scheduler->stop(words::Behaviours::tr("“%1” is being tested").arg(b.name));
    m_tryOutBehaviour = b;
    ActionContext ctx{m_source.robot(), m_store, *m_index, m_outbox.get(), b.name, m_clock.now()};
    auto skills = [this](const QString& name) { return m_scheduler->skill(name); };
    auto record = [this, reason](HistoryEntry::Event event, const QString& detail, const QString& why) {
        HistoryEntry e;
        e.at = m_clock.now();
        e.behaviourName = m_tryOutBehaviour.name;
        e.userBehaviourId = m_tryOutBehaviour.userBehaviourId;
        e.event = event;
        e.detail = detail;
        e.reason = why.isEmpty() ? reason : why;
        faults::check(words::Store::tr("writing the history"), m_history->record(e));
    };
    m_tryOut = std::make_unique<Executor>(ctx, skills, record);
    m_tryOut->start(m_tryOutBehaviour);
}

} // namespace ts
