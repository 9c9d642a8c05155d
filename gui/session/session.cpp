#include "session/session.h"

#include "sim/houserenderer.h"
#include "teach/draft.h"

#include <QBuffer>

#include <cmath>

namespace ts::gui {

namespace {
constexpr int kTimerMs = 33;           // about 30 frames a second
constexpr int kMaxStepsPerTimer = 900; // at 600x, 20 s of house time per frame
constexpr int kPictureWidth = 480;     // the history's pictures: small, a few tens of kB each
} // namespace

Session::Session(Database& db, SensorStore& store, Clock& clock, const HouseModel& house, QObject* parent)
    : QObject(parent), m_db(db), m_store(store), m_clock(clock), m_house(house)
{
    m_timer.setInterval(kTimerMs);
    connect(&m_timer, &QTimer::timeout, this, &Session::onTimer);
}

Session::~Session() = default;

Status Session::open()
{
    m_index = std::make_unique<HouseIndex>(m_db, m_store);
    if (Status s = m_index->refresh(); !s)
        return s;
    m_service = std::make_unique<BehaviourService>(m_db, m_store, *m_index);
    if (Status s = m_service->ensureBuiltInSkills(); !s)
        return s;
    m_history = std::make_unique<ActionHistory>(m_db);
    // The person's choice of how long the detailed log is kept, applied at every start.
    m_retention = std::make_unique<LogRetention>(m_db, m_store);
    if (auto thinned = m_retention->apply(); !thinned)
        return fail(thinned.error());
    m_world = std::make_unique<sim::SimWorld>(m_house, m_store, m_clock);
    m_scheduler = std::make_unique<Scheduler>(m_store, *m_index, m_world->robot());
    m_scheduler->setHistory(m_history.get());
    m_history->setPictureProvider([this] { return picture(); });
    if (Status s = m_scheduler->reload(); !s)
        return s;
    connect(m_service.get(), &BehaviourService::changed, this, &Session::reloadBehaviours);
    connect(&m_store, &SensorStore::sensorChanged, this, [this](int id, double value, double, Millis) {
        if (id != sensorid::kRobotSpeaking || value == 0)
            return;
        if (const SensorState* s = m_store.find(id); s && !s->text.isEmpty()) {
            m_lastSaid = s->text;
            emit said(s->text);
        }
    });
    return {};
}

QByteArray Session::picture() const
{
    if (!m_world)
        return {};
    sim::RenderOptions options;
    options.showSensorLabels = false; // too small to read at this size
    const QImage image = sim::HouseRenderer(options).render(*m_world, kPictureWidth);
    QByteArray png;
    QBuffer buffer(&png);
    if (!buffer.open(QIODevice::WriteOnly) || !image.save(&buffer, "PNG"))
        return {};
    return png;
}

void Session::reloadBehaviours()
{
    (void)m_scheduler->reload();
}

void Session::start()
{
    m_real.start();
    m_owed = 0;
    m_timer.start();
}

void Session::stop()
{
    m_timer.stop();
}

void Session::setSpeed(double factor)
{
    if (factor <= 0)
        return;
    m_speed = factor;
    m_paused = false;
    emit speedChanged(m_speed, m_paused);
}

void Session::setPaused(bool paused)
{
    m_paused = paused;
    m_owed = 0;
    emit speedChanged(m_speed, m_paused);
}

void Session::jumpToTimeOfDay(Millis timeOfDay)
{
    const Millis now = m_clock.now();
    Millis target = housetime::startOfDay(now) + timeOfDay;
    if (target <= now)
        target += kDay;
    jumpTo(target);
}

bool Session::jumpTo(Millis t)
{
    if (t <= m_clock.now())
        return false;
    m_clock.jumpTo(t);
    stepOnce();
    emit advanced();
    return true;
}

void Session::onTimer()
{
    const qint64 real = m_real.restart();
    if (m_paused)
        return;
    m_owed += double(real) * m_speed;
    const Millis step = m_world->stepSize();
    int steps = int(std::floor(m_owed / double(step)));
    if (steps <= 0)
        return;
    m_owed -= double(steps) * double(step);
    if (steps > kMaxStepsPerTimer) { // the machine cannot keep up: let house time slip, not pile up
        steps = kMaxStepsPerTimer;
        m_owed = 0;
    }
    for (int i = 0; i < steps; ++i)
        stepOnce();
    emit advanced();
}

void Session::stepOnce()
{
    const Millis step = m_world->stepSize();
    m_clock.advance(step);
    m_world->step(step);
    m_sinceTick += step;
    if (m_sinceTick < Scheduler::kTickPeriod)
        return;
    m_sinceTick = 0;
    emit ticked(m_clock.now());
    m_retention->onTick(m_clock.now());
    if (m_test) {
        const auto state = m_test->poll(m_clock.now());
        if (state == Executor::State::Completed || state == Executor::State::Failed)
            m_test.reset();
        return;
    }
    m_scheduler->tick();
}

void Session::runFor(Millis d)
{
    const Millis end = m_clock.now() + d;
    while (m_clock.now() < end)
        stepOnce();
    emit advanced();
}

bool Session::runUntil(const std::function<bool()>& done, Millis limit)
{
    const Millis end = m_clock.now() + limit;
    while (m_clock.now() < end) {
        stepOnce();
        if (done()) {
            emit advanced();
            return true;
        }
    }
    emit advanced();
    return false;
}

Status Session::testNow(int userBehaviourId)
{
    auto ub = m_service->userBehaviour(userBehaviourId);
    if (!ub)
        return fail(ub.error());
    auto draft = Draft::fromSpec(ub->spec, ub->id, *m_index);
    if (!draft)
        return fail(draft.error());
    m_scheduler->stop(tr("“%1” is being tested").arg(ub->name));
    m_testBehaviour = Behaviour{};
    m_testBehaviour.name = tr("Test of “%1”").arg(ub->name);
    m_testBehaviour.userBehaviourId = ub->id;
    m_testBehaviour.actions = draft->steps;
    const QString reason = tr("you asked me to try it");
    ActionContext ctx{m_world->robot(), m_store, *m_index, nullptr, m_testBehaviour.name, m_clock.now()};
    auto skills = [this](const QString& name) -> const Behaviour* {
        for (const Behaviour& b : m_scheduler->behaviours())
            if (b.isSkill && b.name == name)
                return &b;
        return nullptr;
    };
    auto record = [this, reason](HistoryEntry::Event event, const QString& detail, const QString& why) {
        HistoryEntry e;
        e.at = m_clock.now();
        e.behaviourName = m_testBehaviour.name;
        e.userBehaviourId = m_testBehaviour.userBehaviourId;
        e.event = event;
        e.detail = detail;
        e.reason = why.isEmpty() ? reason : why;
        (void)m_history->record(e);
    };
    m_test = std::make_unique<Executor>(ctx, skills, record);
    m_test->start(m_testBehaviour);
    return {};
}

} // namespace ts::gui
