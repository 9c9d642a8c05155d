#include "gui/session/session.h"

#include "core/behaviour/actionfactory.h"
#include "core/util/faults.h"
#include "gui/teach/draft.h"
#include "sim/houserenderer.h"

#include <QBuffer>
#include <cmath>

namespace ts::gui {

namespace {
constexpr int kTimerMs = 33;           // about 30 frames a second
constexpr int kMaxStepsPerTimer = 900; // at 600x, 20 s of house time per frame
constexpr int kPictureWidth = 480;     // the history's pictures: small, a few tens of kB each
} // namespace

Session::Session(Database& db, SensorStore& store, Clock& clock, const HouseModel& house,
                 SessionOptions options, QObject* parent)
    : QObject(parent), m_db(db), m_store(store), m_clock(clock), m_house(house), m_options(std::move(options))
{
    m_timer.setInterval(kTimerMs);
    connect(&m_timer, &QTimer::timeout, this, &Session::onTimer);
    // A write that failed where nobody waited for it (a history line, a sensor): said once, in the
    // status line, from whichever thread reported it.
    m_faultListener = faults::addListener([this](const QString& sentence) {
        QMetaObject::invokeMethod(
            this, [this, sentence] { emit notice(tr("Something could not be saved: %1").arg(sentence)); },
            Qt::QueuedConnection);
    });
}

Session::~Session()
{
    faults::removeListener(m_faultListener);
}

Status Session::open()
{
    sim::SimOptions drawn = m_options.sim;
    if (isRealHome()) {
        drawn.simulatePerson = false;
        drawn.simulateDevices = false;
    }
    m_world = std::make_unique<sim::SimWorld>(m_house, m_store, m_clock, drawn);
    World* source = m_world.get();
    HouseRuntimeOptions runtime = m_options.runtime;
    if (isRealHome()) {
        auto made = m_options.realHome(*m_world);
        if (!made)
            return fail(made.error());
        if (!made->source)
            return fail(tr("The real house gave no sensors."));
        source = made->source;
        if (made->carers)
            runtime.delivery = made->carers;
    }
    m_runtime = std::make_unique<HouseRuntime>(m_db, m_store, m_clock, *source, runtime);
    if (Status s = m_runtime->open(); !s)
        return s;
    m_runtime->history().setPictureProvider([this] { return picture(); });
    connect(m_runtime.get(), &HouseRuntime::ticking, this, &Session::ticked);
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
    if (isRealHome() && factor != 1.0) { // a real home lives in real time
        emit notice(tr("This is the real house: its time is the real time, it cannot go faster."));
        emit speedChanged(m_speed, m_paused);
        return;
    }
    m_speed = factor;
    m_paused = false;
    emit speedChanged(m_speed, m_paused);
}

void Session::setPaused(bool paused)
{
    if (isRealHome() && paused) {
        emit notice(tr("This is the real house: its time is the real time, it cannot be paused."));
        emit speedChanged(m_speed, m_paused);
        return;
    }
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
    if (isRealHome()) {
        emit notice(tr("This is the real house: its time is the real time, I cannot jump ahead."));
        return false;
    }
    if (!m_runtime->jumpTo(t))
        return false;
    emit advanced();
    return true;
}

void Session::onTimer()
{
    const qint64 real = m_real.restart();
    if (m_paused)
        return;
    m_owed += double(real) * m_speed;
    const Millis step = m_runtime->source().stepSize();
    int steps = int(std::floor(m_owed / double(step)));
    if (steps <= 0)
        return;
    m_owed -= double(steps) * double(step);
    if (steps > kMaxStepsPerTimer) { // the machine cannot keep up: let house time slip, not pile up
        steps = kMaxStepsPerTimer;
        m_owed = 0;
    }
    m_runtime->runUntil(m_clock.now() + Millis(steps) * step);
    emit advanced();
}

void Session::runFor(Millis d)
{
    m_runtime->runUntil(m_clock.now() + d);
    emit advanced();
}

bool Session::runUntil(const std::function<bool()>& done, Millis limit)
{
    const Millis end = m_clock.now() + limit;
    while (m_clock.now() < end) {
        m_runtime->step();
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
    auto ub = behaviours().userBehaviour(userBehaviourId);
    if (!ub)
        return fail(ub.error());
    auto draft = Draft::fromSpec(ub->spec, ub->id, houseIndex());
    if (!draft)
        return fail(draft.error());
    Behaviour b;
    b.name = tr("Test of “%1”").arg(ub->name);
    b.userBehaviourId = ub->id;
    b.actions = draft->steps;
    m_runtime->tryOut(b, tr("you asked me to try it"));
    return {};
}

Status Session::doSkillNow(const QString& skill)
{
    auto skills = behaviours().skills();
    if (!skills)
        return fail(skills.error());
    if (std::none_of(skills->begin(), skills->end(), [&](const Behaviour& b) { return b.name == skill; }))
        return fail(tr("I do not know anything called “%1” any more.").arg(skill));
    Behaviour b;
    b.name = tr("“%1”, as you asked").arg(skill);
    b.actions << makeSkill(skill);
    m_runtime->tryOut(b, tr("you asked me to do it now"));
    return {};
}

} // namespace ts::gui
