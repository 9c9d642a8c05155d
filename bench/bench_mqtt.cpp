// bench_mqtt: the MQTT bridge under load (issue 14). A broker of its own on 127.0.0.1, the robot house
// with every behaviour of tests/data/behaviours taught, the bridge as its sensor source, and a device
// publishing --rate sensor changes a second for --seconds (each message flips one of 47 house sensors,
// so every message is a change). The house runs as `teachshow run --mqtt` runs it: one HouseRuntime
// over the bridge's world, its clock moved with real time every 20 ms, ticking at every 500 ms of house
// time. Checks that every change reached the sensor log and that the scheduler kept ticking,
// and reports the delay from a message's arrival to its row in the store (median, 99th percentile)
// beside a baseline measured in the same run: one change stored directly, one transaction each.
// Exit code 1 when a check fails (ctest runs a 10 s variant; scripts/bench.sh the full 60 s).
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
#include "core/runtime/houseruntime.h"
#include "core/store/database.h"
#include "core/store/sensorstore.h"
#include "mqtt/mqttbridge.h"
#include "mqtt/mqttworld.h"
#include "support/testbroker.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

using namespace ts;
using namespace ts::mqtt;

namespace {

double percentile(std::vector<double> v, double p)
{
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, size_t(p * double(v.size() - 1) + 0.5))];
}

int giveUp(const QString& why)
{
    std::fprintf(stderr, "bench_mqtt: %s\n", qPrintable(why));
    return 1;
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    int seconds = 60;
    int rate = 1000;
    for (int i = 1; i + 1 < argc; ++i) {
        if (qstrcmp(argv[i], "--seconds") == 0)
            seconds = std::clamp(atoi(argv[i + 1]), 1, 600);
        if (qstrcmp(argv[i], "--rate") == 0)
            rate = std::clamp(atoi(argv[i + 1]), 1, 20000);
    }
    test::TestBroker broker;
    if (!broker.start())
        return giveUp(broker.why());
    QTemporaryDir dir;
    auto db = Database::open(dir.filePath(QStringLiteral("house.db")));
    auto house = housefile::load(housefile::builtInPath());
    if (!db || !house)
        return giveUp(db ? house.error() : db.error());
    Clock clock = Clock::stepped(housetime::fromDateTime(QDateTime::currentDateTime()));
    auto storeOpened = std::move(SensorStore::open(**db, clock)).value();
    SensorStore& store = *storeOpened;
    if (Status s = houseinstaller::install(**db, store, *house); !s)
        return giveUp(s.error());
    // Baseline, same database: one change at a time, each in its own transaction.
    std::vector<double> direct;
    for (int i = 0; i < 2000; ++i) {
        const qint64 t0 = arrivalClockNs();
        (void)store.set(64, i % 2 == 0 ? 1 : 0);
        direct.push_back(double(arrivalClockNs() - t0) / 1e6);
    }

    auto settings = parseBrokerAddress(broker.address());
    settings->clientId = QStringLiteral("bench-home");
    MqttClient client(*settings);
    MqttBridge bridge(client, store, *house);
    MqttWorld world(bridge, store, *house);
    HouseRuntimeOptions options = defaultRuntimeOptions();
    options.resume = false; // a real home's time is the wall clock's
    HouseRuntime runtime(**db, store, clock, world, options);
    if (Status s = runtime.open(); !s)
        return giveUp(s.error());
    const QString cases = QStringLiteral(TEACHSHOW_SOURCE_DIR "/tests/data/behaviours");
    int taught = 0;
    for (const QString& c : QDir(cases).entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        QFile f(cases + QLatin1Char('/') + c + QStringLiteral("/behaviours.json"));
        if (!f.open(QIODevice::ReadOnly))
            continue;
        auto n = runtime.behaviours().importJson(f.readAll(), c);
        if (!n)
            return giveUp(QStringLiteral("%1: %2").arg(c, n.error()));
        taught += *n;
    }
    std::fprintf(stderr, "bench_mqtt: %d behaviours taught\n", taught);
    std::vector<double> delays;
    delays.reserve(size_t(seconds) * size_t(rate));
    bridge.setDelayObserver([&](qint64 ns) { delays.push_back(double(ns) / 1e6); });
    QObject::connect(&bridge, &MqttBridge::logLine,
                     [](const QString& l) { std::fprintf(stderr, "%s\n", qPrintable(l)); });

    MqttSettings deviceSettings = *settings;
    deviceSettings.clientId = QStringLiteral("bench-devices");
    MqttClient devices(deviceSettings);
    if (Status s = client.start(); !s)
        return giveUp(s.error());
    if (Status s = devices.start(); !s)
        return giveUp(s.error());
    if (!test::waitUntil([&] {
            return client.state() == MqttClient::State::Connected &&
                   devices.state() == MqttClient::State::Connected;
        }))
        return giveUp(QStringLiteral("could not connect to the broker: ") + client.lastProblem());
    test::waitUntil([&] { return false; }, 500); // the first states and discovery go out

    QList<int> sensors;
    for (const HouseSensor& s : house->sensors)
        if (!s.momentary && s.id != 64 && sensors.size() < 47)
            sensors.append(s.id);
    const qint64 logBefore = store.logSize();
    const qint64 total = qint64(seconds) * rate;
    std::atomic<bool> published{false};
    std::thread publisher([&] {
        QHash<int, bool> on;
        const auto start = std::chrono::steady_clock::now();
        for (qint64 i = 0; i < total; ++i) {
            std::this_thread::sleep_until(start + std::chrono::nanoseconds(i * 1'000'000'000LL / rate));
            const int id = sensors[int(i % sensors.size())];
            on[id] = !on.value(id);
            (void)devices.publish(QStringLiteral("teachshow/house/%1/set").arg(id), on[id] ? "1" : "0", 1,
                                  false);
        }
        devices.flush(30 * kSecond);
        published = true;
    });

    // The house clock follows real time, as in `teachshow run`; the runtime ticks every 500 ms of it.
    QElapsedTimer wall;
    wall.start();
    const Millis houseStart = clock.now();
    std::vector<double> tickWall, lag;
    qint64 ticks = 0;
    QObject::connect(&runtime, &HouseRuntime::ticked, [&](Millis at) {
        ++ticks;
        tickWall.push_back(double(wall.nsecsElapsed()) / 1e6);
        lag.push_back(double(wall.elapsed() - (at - houseStart)));
    });
    QTimer timer;
    timer.setTimerType(Qt::PreciseTimer);
    QObject::connect(&timer, &QTimer::timeout, [&] { runtime.runUntil(houseStart + wall.elapsed()); });
    timer.start(20);
    QElapsedTimer grace;
    test::waitUntil(
        [&] {
            if (!published)
                return false;
            if (!grace.isValid())
                grace.start();
            return store.logSize() - logBefore >= total || grace.elapsed() > 15000;
        },
        (seconds + 120) * 1000);
    publisher.join();
    timer.stop();
    const double elapsed = double(wall.elapsed()) / 1000.0;

    const qint64 logged = store.logSize() - logBefore;
    std::vector<double> intervals;
    for (size_t i = 1; i < tickWall.size(); ++i)
        intervals.push_back(tickWall[i] - tickWall[i - 1]);
    const double maxInterval = intervals.empty() ? 0 : *std::max_element(intervals.begin(), intervals.end());
    const qint64 expectedTicks = qint64(elapsed * 2);
    const double med = percentile(delays, 0.5), p99 = percentile(delays, 0.99);
    const double base = percentile(direct, 0.5);
    std::printf("MQTT load: %lld changes at %d/s for %d s (ran %.1f s)\n", (long long)total, rate, seconds,
                elapsed);
    std::printf("| sensor changes published | reached the sensor log | malformed | unknown "
                "|\n|---:|---:|---:|---:|\n");
    std::printf("| %lld | %lld | %lld | %lld |\n\n", (long long)total, (long long)logged,
                (long long)bridge.counts().malformed, (long long)bridge.counts().unknown);
    std::printf("| arrival to store | median | 99th percentile | max |\n|---|---:|---:|---:|\n");
    std::printf("| through the bridge (batched each 20 ms step) | %.2f ms | %.2f ms | %.2f ms |\n", med, p99,
                percentile(delays, 1.0));
    std::printf(
        "| baseline: one change stored directly (its own transaction) | %.3f ms | %.3f ms | %.3f ms |\n",
        base, percentile(direct, 0.99), percentile(direct, 1.0));
    std::printf("| ratio (median) | %.0fx | | |\n\n", base > 0 ? med / base : 0);
    std::printf("| scheduler ticks | expected | wall time between ticks: median | p99 | max | house clock "
                "behind real time: max |\n");
    std::printf("|---:|---:|---:|---:|---:|---:|\n| %lld | %lld | %.1f ms | %.1f ms | %.1f ms | %.0f ms |\n",
                (long long)ticks, (long long)expectedTicks, percentile(intervals, 0.5),
                percentile(intervals, 0.99), maxInterval, percentile(lag, 1.0));

    bool ok = true;
    if (logged != total) {
        std::fprintf(stderr, "bench_mqtt: FAILED: %lld of %lld changes reached the sensor log\n",
                     (long long)logged, (long long)total);
        ok = false;
    }
    if (ticks + 2 < expectedTicks || maxInterval > 1500) {
        std::fprintf(
            stderr,
            "bench_mqtt: FAILED: the scheduler did not keep ticking every 500 ms (%lld ticks of %lld, "
            "longest gap %.0f ms)\n",
            (long long)ticks, (long long)expectedTicks, maxInterval);
        ok = false;
    }
    client.stop();
    devices.stop();
    return ok ? 0 : 1;
}
