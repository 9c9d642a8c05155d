// Show Me's check after learning (issue 17 item 4): what it costs against "Learn it" itself, the
// baseline measured in the same run on the same stored moments. The moments are recorded through the
// Recorder in the robot house: three activities shown three times each and three recordings of what
// the person is NOT doing, twelve recordings in all, every sensor of the house switching now and then
// (about every two minutes) and each activity a rule over a few appliances. Two sizes: minutes-long
// demonstrations as a person makes them in the window, and bench_learner's 100,000 moments.
// CPU time; run: build/bench/bench_selfcheck [--large-only | --small-only]
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "core/learning/recorder.h"
#include "core/learning/selfcheck.h"
#include "core/learning/showmeconfig.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"

#include <QCoreApplication>
#include <cstdio>
#include <ctime>
#include <random>

using namespace ts;
using namespace ts::learn;

namespace {

double cpuSeconds()
{
    return double(std::clock()) / CLOCKS_PER_SEC;
}

struct Figures
{
    int moments = 0;
    double learn = 0, check = 0;
    int trainings = 0, folds = 0;
};

Figures run(int secondsPerRecording)
{
    auto db = std::move(Database::open(QStringLiteral(":memory:"))).value();
    Clock clock = Clock::stepped(0);
    auto storeOpened = std::move(SensorStore::open(*db, clock)).value();
    SensorStore& store = *storeOpened;
    if (Status s = houseinstaller::installFile(*db, store, housefile::builtInPath()); !s) {
        std::fprintf(stderr, "%s\n", qPrintable(s.error()));
        std::exit(1);
    }
    ActivityStore activities(*db, store);
    Recorder recorder(activities);
    QList<int> physical;
    for (const SensorState& s : store.all())
        if (s.kind == SensorKind::Physical && Recorder::isInput(s))
            physical << s.id;
    std::mt19937 rng(17);
    std::bernoulli_distribution toggle(1.0 / 120);
    const QStringList names{QStringLiteral("Cooking"), QStringLiteral("Watching TV"),
                            QStringLiteral("Washing up")};
    for (int r = 0; r < 12; ++r) {
        const int what = r % 4; // 0..2 an activity, 3 what the person is NOT doing
        // The activity's own appliances on for the recording: sensors 3a and 3a+1 of the list.
        for (int k = 0; k < physical.size(); ++k)
            (void)store.set(physical[k], 0);
        if (what < 3) {
            (void)store.set(physical[3 * what], 1);
            (void)store.set(physical[3 * what + 1], 1);
        }
        (void)(what < 3 ? recorder.start(names[what]) : recorder.startNegative());
        {
            Transaction tx(*db);
            for (int t = 0; t < secondsPerRecording; ++t) {
                for (int k = 9; k < physical.size(); ++k) // the rest of the house lives its own life
                    if (toggle(rng))
                        (void)store.set(physical[k], 1 - store.value(physical[k]).value_or(0));
                recorder.onTick(clock.now());
                clock.advance(kSecond);
            }
            (void)tx.commit();
        }
        (void)recorder.finishLevel();
    }
    Figures f;
    auto data = readTrainingData(activities);
    f.moments = static_cast<int>(data->moments.size());
    QList<int> ids;
    for (const QString& n : names)
        ids << activities.findByName(n)->id;
    // The baseline: what "Learn it" does, one model per activity on every moment.
    const double t0 = cpuSeconds();
    for (int id : ids)
        (void)makeJob(activities, *data, id)->run(showme::boostOptions());
    const double t1 = cpuSeconds();
    auto check = selfCheck(activities, *data, ids);
    const double t2 = cpuSeconds();
    f.learn = t1 - t0;
    f.check = t2 - t1;
    f.trainings = check->trainings;
    f.folds = check->folds;
    return f;
}

void report(const char* what, const Figures& f)
{
    std::printf("%-34s %8d moments  learn it %7.3f s  check %7.3f s (%d folds, %d trainings)  ratio %.1f\n",
                what, f.moments, f.learn, f.check, f.folds, f.trainings,
                f.learn > 0 ? f.check / f.learn : 0.0);
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    const QString only = argc > 1 ? QString::fromLatin1(argv[1]) : QString();
    if (only != QLatin1String("--large-only"))
        report("12 recordings of 5 minutes", run(300));
    if (only != QLatin1String("--small-only"))
        report("12 recordings, 100,000 moments", run(8334));
    return 0;
}
