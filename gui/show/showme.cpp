#include "gui/show/showme.h"

#include "core/learning/trainingdata.h"
#include "gui/session/session.h"

#include <QCoreApplication>
#include <QLocale>

namespace ts::gui {

ShowMe::ShowMe(Session& session, QObject* parent)
    : QObject(parent), m_session(session), m_activities(session.runtime().activities()),
      m_recogniser(session.runtime().recogniser())
{
    m_recorder = std::make_unique<learn::Recorder>(m_activities);
    connect(&session, &Session::ticked, this, [this](Millis now) { m_recorder->onTick(now); });
    connect(&session.runtime(), &HouseRuntime::recognised, this, &ShowMe::recognised);
    connect(&session.sensors(), &SensorStore::sensorChanged, this,
            [this](int id, double, double, Millis) { m_recorder->onSensorChanged(id); });
}

ShowMe::~ShowMe() = default;

Result<int> ShowMe::start(const QString& label)
{
    auto id = m_recorder->start(label);
    if (id) {
        m_levelStarts = {m_session.clock().now()};
        emit recordingsChanged();
        emit recordingStateChanged();
    }
    return id;
}

Result<int> ShowMe::startNegative()
{
    auto id = m_recorder->startNegative();
    if (id) {
        m_levelStarts = {m_session.clock().now()};
        emit recordingsChanged();
        emit recordingStateChanged();
    }
    return id;
}

Status ShowMe::nest(const QString& label)
{
    Status s = m_recorder->nest(label);
    if (s) {
        m_levelStarts << m_session.clock().now();
        emit recordingsChanged();
        emit recordingStateChanged();
    }
    return s;
}

Status ShowMe::finishLevel()
{
    Status s = m_recorder->finishLevel();
    // A refused (empty) recording has ended too, undone; either way the levels follow the recorder.
    while (m_levelStarts.size() >
           qMax<qsizetype>(m_recorder->labels().size(), m_recorder->isRecording() ? 1 : 0))
        m_levelStarts.removeLast();
    emit recordingsChanged();
    emit recordingStateChanged();
    return s;
}

QList<learn::Activity> ShowMe::recordedActivities() const
{
    QList<learn::Activity> out;
    auto q = m_session.database().run(QStringLiteral("SELECT DISTINCT activity_id FROM sample_labels"));
    if (!q)
        return out;
    QList<int> ids;
    while (q->next())
        ids << q->value(0).toInt();
    for (const learn::Activity& a : m_activities.all())
        if (ids.contains(a.id))
            out << a;
    return out;
}

Status ShowMe::learnAll()
{
    if (m_learning)
        return fail(tr("I am already learning."));
    if (m_recorder->isRecording())
        return fail(tr("Please press “I have finished” first; then I can learn what you showed me."));
    const QList<learn::Activity> todo = recordedActivities();
    if (todo.isEmpty()) {
        const QString why = tr("There is nothing to learn yet: please show me an activity first.");
        emit learningFinished(false, why);
        return fail(why);
    }
    m_learning = true;
    m_cancel.store(false);
    const bool wasPaused = m_session.isPaused();
    m_session.setPaused(true);

    QStringList learnt, problems;
    QList<int> learntIds;
    bool cancelled = false;
    learn::ActivityTrainer trainer(m_activities);
    // The check after learning costs one training per activity per fold: the bar counts them all.
    auto data = learn::readTrainingData(m_activities);
    const int folds = data ? learn::foldCount(*data) : 0;
    const double share = 1.0 / (1.0 + (folds >= 2 ? folds : 0));
    for (qsizetype i = 0; i < todo.size() && !cancelled; ++i) {
        const learn::Activity& a = todo[i];
        learn::TrainControl control;
        control.cancel = &m_cancel;
        control.progress = [this, i, n = todo.size(), name = a.name, share](double d) {
            emit learningProgress(share * (double(i) + d) / double(n), name);
            // The event loop's turn: the window repaints and "Stop learning" can be pressed.
            QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        };
        emit learningProgress(share * double(i) / double(todo.size()), a.name);
        auto model = trainer.train(a.id, learn::showme::boostOptions(), &control);
        if (m_cancel.load()) {
            cancelled = true;
            break;
        }
        if (!model) {
            problems << model.error();
            continue;
        }
        m_recogniser.setModel(std::move(model).value());
        learnt << a.name;
        learntIds << a.id;
    }
    bool checkStopped = false;
    if (!cancelled && !learntIds.isEmpty() && data) {
        learn::TrainControl control;
        control.cancel = &m_cancel;
        control.progress = [this, share](double d) {
            emit learningProgress(share + (1.0 - share) * d, {});
            QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        };
        auto check = learn::selfCheck(m_activities, *data, learntIds, &control);
        checkStopped = !check;
        m_check.reset();
        if (check)
            m_check = std::move(check).value();
    }
    m_session.setPaused(wasPaused);
    m_learning = false;

    QString message;
    bool ok = false;
    if (cancelled) {
        message = tr("Learning was stopped. What I knew before is kept.");
    } else if (learnt.isEmpty()) {
        message = problems.join(QLatin1Char(' '));
    } else {
        ok = true;
        message = tr("I have learnt: %1. Press “Test me” and do it again to see whether I recognise it.")
                      .arg(QLocale().createSeparatedList(learnt));
        if (!problems.isEmpty())
            message += QLatin1Char(' ') + problems.join(QLatin1Char(' '));
        if (checkStopped)
            message += QLatin1Char(' ') + tr("I stopped before checking how well I recognise it.");
    }
    emit learningProgress(1.0, {});
    emit learningFinished(ok, message);
    emit recordingsChanged();
    if (ok)
        return {};
    return fail(message);
}

QStringList ShowMe::selfCheckWords() const
{
    QStringList out;
    if (m_check)
        for (const learn::ActivityCheck& c : m_check->activities)
            out << learn::describe(c);
    return out;
}

Status ShowMe::forget(int activityId)
{
    if (m_recorder->isRecording() && (m_recorder->labels().contains(activityId)))
        return fail(tr("This activity is being recorded; please finish first."));
    const QList<int> family = m_activities.withDescendants(activityId);
    Status s = m_activities.remove(activityId);
    if (!s)
        return s;
    for (int id : family)
        m_recogniser.removeModel(id);
    m_check.reset(); // it spoke of what is now forgotten
    emit recordingsChanged();
    return {};
}

} // namespace ts::gui
