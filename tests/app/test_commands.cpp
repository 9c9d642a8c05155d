// The `teachshow` program as a person or a service manager starts it: `run` (the background service:
// started, seen acting, stopped with SIGTERM, the database intact), `simulate` on activities learnt in
// its database, its line-by-line output, its progress on a terminal, jumping over idle time with the
// same lines as stepping every frame, its refusal of an absurd --span; the window closed by SIGTERM, and
// words on the command line that nothing takes.
#include "core/house/houseinstaller.h"
#include "core/learning/recorder.h"
#include "core/runtime/houseruntime.h"
#include "core/runtime/savedtime.h"
#include "core/scenario/scriptedworld.h"
#include "support/testdb.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <cerrno>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <unistd.h>

namespace ts {
namespace {

constexpr int kMicrowave = 54;
const QString kProgram = QStringLiteral(TEACHSHOW_EXE);

void write(const QString& path, const QByteArray& text)
{
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
}

/// Reads the process's stdout until `needle` shows or `ms` pass; returns all read.
QByteArray readUntil(QProcess& p, const QByteArray& needle, int ms)
{
    QByteArray out;
    QElapsedTimer t;
    t.start();
    while (!out.contains(needle) && t.elapsed() < ms && p.state() != QProcess::NotRunning) {
        p.waitForReadyRead(200);
        out += p.readAllStandardOutput();
    }
    return out;
}

TEST(RunCommandTest, RunsUntilSigtermThenExitsZeroWithTheDatabaseIntact)
{
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("home.db"));
    const QString file = dir.filePath(QStringLiteral("b.json"));
    write(file,
          R"({"format":"teachshow-behaviours","version":1,"behaviours":[{"name":"Greeting","priority":30,
        "conditions":[{"kind":"sensor","sensor":"TV","value":"Off"}],
        "actions":[{"do":"say","text":"Good morning from the service"},{"do":"wait","for":"1m"}]}]})");
    QProcess p;
    p.start(kProgram,
            {QStringLiteral("run"), QStringLiteral("--db"), db, QStringLiteral("--behaviours"), file});
    ASSERT_TRUE(p.waitForStarted());
    const QByteArray out = readUntil(p, "Good morning from the service", 60000);
    EXPECT_TRUE(out.contains("Greeting: say")) << out.toStdString() << p.readAllStandardError().toStdString();
    ASSERT_EQ(p.state(), QProcess::Running) << "it runs until it is stopped";
    p.terminate(); // SIGTERM, as systemd stops it
    ASSERT_TRUE(p.waitForFinished(30000));
    EXPECT_EQ(p.exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();

    auto opened = Database::open(db);
    ASSERT_TRUE(opened.ok()) << opened.error().toStdString();
    auto check = (*opened)->run(QStringLiteral("PRAGMA integrity_check"));
    ASSERT_TRUE(check.ok() && check->next());
    EXPECT_EQ(check->value(0).toString(), QStringLiteral("ok"));
    auto said = (*opened)->run(QStringLiteral("SELECT COUNT(*) FROM action_history WHERE detail LIKE ?"),
                               {QStringLiteral("%Good morning from the service%")});
    ASSERT_TRUE(said.ok() && said->next());
    EXPECT_GE(said->value(0).toInt(), 1) << "what it did is in the history";
    EXPECT_TRUE(savedtime::load(**opened).has_value()) << "it kept its house time";
}

TEST(SimulateCommandTest, RefusesASpanPastAYearWithoutOverflowing)
{
    QProcess p;
    p.start(kProgram,
            {QStringLiteral("simulate"), QStringLiteral("--span"), QStringLiteral("213503982335d")});
    ASSERT_TRUE(p.waitForFinished(30000));
    EXPECT_EQ(p.exitCode(), 2);
    const QString err = QString::fromUtf8(p.readAllStandardError());
    EXPECT_TRUE(err.contains(QStringLiteral("--span")) && err.contains(QStringLiteral("at most a year")))
        << err.toStdString();
    EXPECT_TRUE(p.readAllStandardOutput().isEmpty()) << "nothing ran";
}

// Issue 18 item 3: --span is read by the one duration parser of the behaviour files, so "1h30m" means
// what it means in a file; what is no duration is still refused in plain words.
TEST(SimulateCommandTest, SpanIsReadAsTheBehaviourFilesReadADuration)
{
    QTemporaryDir dir;
    QProcess p;
    p.start(kProgram,
            {QStringLiteral("simulate"), QStringLiteral("--db"), dir.filePath(QStringLiteral("t.db")),
             QStringLiteral("--world"), QStringLiteral("scripted"), QStringLiteral("--start"),
             QStringLiteral("2026-12-14 11:00"), QStringLiteral("--span"), QStringLiteral("1h30m")});
    ASSERT_TRUE(p.waitForFinished(60000));
    EXPECT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
    const QString out = QString::fromUtf8(p.readAllStandardOutput());
    EXPECT_TRUE(out.contains(QStringLiteral("for 90 minutes"))) << out.toStdString();

    QProcess bad;
    bad.start(kProgram,
              {QStringLiteral("simulate"), QStringLiteral("--span"), QStringLiteral("90 furlongs")});
    ASSERT_TRUE(bad.waitForFinished(30000));
    EXPECT_EQ(bad.exitCode(), 2);
    const QString err = QString::fromUtf8(bad.readAllStandardError());
    EXPECT_TRUE(err.contains(QStringLiteral("is not a span of time"))) << err.toStdString();
}

/// Every behaviour case of tests/data taught at once, as one file.
void writeAllCases(const QString& path)
{
    const QString cases = QStringLiteral(TEACHSHOW_TEST_DATA "/behaviours");
    QJsonArray all;
    for (const QString& c : QDir(cases).entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        QFile f(cases + QLatin1Char('/') + c + QStringLiteral("/behaviours.json"));
        ASSERT_TRUE(f.open(QIODevice::ReadOnly));
        for (const QJsonValue& b :
             QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("user_behaviours")).toArray())
            all.append(b);
    }
    ASSERT_GT(all.size(), 10);
    write(path, QJsonDocument(QJsonObject{{QStringLiteral("format"), QStringLiteral("teachshow-behaviours")},
                                          {QStringLiteral("version"), 1},
                                          {QStringLiteral("user_behaviours"), all}})
                    .toJson());
}

const QString kBusyDay =
    QStringLiteral(TEACHSHOW_SOURCE_DIR "/resources/scenarios/soak/busy-day.script.json");

TEST(SimulateCommandTest, PrintsEachLineAsItHappens)
{
    // A year of the busy resident with every behaviour: the first robot action is read long before
    // the year is over, even though idle time is jumped over.
    QTemporaryDir dir;
    const QString behaviours = dir.filePath(QStringLiteral("all.json"));
    writeAllCases(behaviours);
    QProcess p;
    p.start(kProgram, {QStringLiteral("simulate"), QStringLiteral("--world"), QStringLiteral("scripted"),
                       QStringLiteral("--behaviours"), behaviours, QStringLiteral("--script"), kBusyDay,
                       QStringLiteral("--span"), QStringLiteral("366d")});
    ASSERT_TRUE(p.waitForStarted());
    const QByteArray out = readUntil(p, "  start ", 60000);
    EXPECT_TRUE(out.startsWith("UH Robot House")) << out.toStdString();
    EXPECT_TRUE(out.contains("  start ")) << out.toStdString();
    EXPECT_EQ(p.state(), QProcess::Running) << "the first lines came while the year was still running";
    p.kill();
    p.waitForFinished(10000);
}

// Item 4's year: with stderr a terminal, simulate shows how far it is there (and wipes the line at the
// end); with stderr a pipe, nothing but messages goes there.
TEST(SimulateCommandTest, ShowsProgressOnlyWhenStderrIsATerminal)
{
    int master = -1, slave = -1;
    ASSERT_EQ(openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
    QProcess p;
    p.setChildProcessModifier([slave] { ::dup2(slave, STDERR_FILENO); });
    p.start(kProgram, {QStringLiteral("simulate"), QStringLiteral("--world"), QStringLiteral("scripted"),
                       QStringLiteral("--span"), QStringLiteral("365d")});
    ASSERT_TRUE(p.waitForStarted());
    ::close(slave);
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    QByteArray terminal;
    QElapsedTimer t;
    t.start();
    // Read until every copy of the terminal's other end is closed (the program has gone): EIO.
    while (t.elapsed() < 120000) {
        pollfd fd{master, POLLIN, 0};
        if (::poll(&fd, 1, 200) <= 0)
            continue;
        char buf[4096];
        const ssize_t n = ::read(master, buf, sizeof buf);
        if (n > 0)
            terminal.append(buf, n);
        else if (n == 0 || errno != EAGAIN)
            break;
    }
    ::close(master);
    ASSERT_TRUE(p.waitForFinished(30000));
    EXPECT_EQ(p.exitCode(), 0);
    EXPECT_TRUE(terminal.contains("simulated ") && terminal.contains("(100.0 %)")) << terminal.toStdString();
    EXPECT_TRUE(terminal.endsWith("\r\x1b[K")) << "the progress line is wiped at the end";
    EXPECT_TRUE(p.readAllStandardOutput().contains("behaviour starts"));

    QProcess piped;
    piped.start(kProgram, {QStringLiteral("simulate"), QStringLiteral("--world"), QStringLiteral("scripted"),
                           QStringLiteral("--span"), QStringLiteral("30d")});
    ASSERT_TRUE(piped.waitForFinished(120000));
    EXPECT_EQ(piped.exitCode(), 0);
    EXPECT_FALSE(piped.readAllStandardError().contains("simulated "));
}

// Item 4: simulate jumps over the time in which nothing can change by default, and prints exactly
// the lines of stepping every frame (--step-every-frame), every time included.
TEST(SimulateCommandTest, JumpingPrintsWhatSteppingEveryFramePrints)
{
    QTemporaryDir dir;
    const QString behaviours = dir.filePath(QStringLiteral("all.json"));
    writeAllCases(behaviours);
    QByteArray outs[2];
    for (int stepping = 0; stepping < 2; ++stepping) {
        QStringList args{QStringLiteral("simulate"),
                         QStringLiteral("--world"),
                         QStringLiteral("scripted"),
                         QStringLiteral("--behaviours"),
                         behaviours,
                         QStringLiteral("--script"),
                         kBusyDay,
                         QStringLiteral("--start"),
                         QStringLiteral("2026-12-14 06:00"),
                         QStringLiteral("--span"),
                         QStringLiteral("2d"),
                         QStringLiteral("--json")};
        if (stepping)
            args << QStringLiteral("--step-every-frame");
        QProcess p;
        p.start(kProgram, args);
        ASSERT_TRUE(p.waitForFinished(300000));
        EXPECT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
        outs[stepping] = p.readAllStandardOutput();
    }
    const QList<QByteArray> jumped = outs[0].split('\n'), stepped = outs[1].split('\n');
    EXPECT_GT(stepped.size(), 100);
    ASSERT_EQ(jumped.size(), stepped.size());
    for (qsizetype i = 0; i < stepped.size(); ++i)
        ASSERT_EQ(jumped.at(i), stepped.at(i)) << "line " << i;
}

// Issue 13 item 2: an activity taught in Show Me (recorded, learnt, in the database) is recognised
// in `teachshow simulate`, and the behaviour on it fires.
TEST(SimulateCommandTest, ABehaviourOnALearntActivityFires)
{
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("home.db"));
    {
        test::HouseFixture fx(test::at("2026-12-10 09:00"));
        auto file = Database::open(db);
        ASSERT_TRUE(file.ok());
        auto storeOpened = ts::test::openStore(**file, fx.clock);
        SensorStore& store = *storeOpened;
        ASSERT_TRUE(houseinstaller::install(**file, store, fx.house).ok());
        ScriptedWorld world(store, fx.house, fx.clock);
        HouseRuntime runtime(**file, store, fx.clock, world);
        ASSERT_TRUE(runtime.open().ok());
        learn::Recorder recorder(runtime.activities());
        QObject::connect(&runtime, &HouseRuntime::ticking, [&](Millis now) { recorder.onTick(now); });
        ASSERT_TRUE(store.set(kMicrowave, 1).ok());
        ASSERT_TRUE(recorder.start(QStringLiteral("Preparing food")).ok());
        runtime.runUntil(fx.clock.now() + 2 * kMinute);
        ASSERT_TRUE(recorder.finishLevel().ok());
        ASSERT_TRUE(store.set(kMicrowave, 0).ok());
        ASSERT_TRUE(recorder.startNegative().ok());
        runtime.runUntil(fx.clock.now() + 2 * kMinute);
        ASSERT_TRUE(recorder.finishLevel().ok());
        auto food = runtime.activities().findByName(QStringLiteral("Preparing food"));
        ASSERT_TRUE(food.has_value());
        auto model = learn::ActivityTrainer(runtime.activities()).train(food->id);
        ASSERT_TRUE(model.ok()) << model.error().toStdString();
    }
    const QString behaviours = dir.filePath(QStringLiteral("b.json"));
    write(behaviours,
          R"({"format":"teachshow-behaviours","version":1,"user_behaviours":[{"template":"whenever",
        "name":"Meal","trigger":{"kind":"activity","activity":"Preparing food"},
        "actions":[{"do":"say","text":"Shall I carry your meal?"}]}]})");
    const QString script = dir.filePath(QStringLiteral("s.json"));
    write(script, R"({"format":"teachshow-script","version":1,"events":[
        {"at":"12:00","do":"set","sensor":"Microwave","value":"On"}]})");
    QProcess p;
    p.start(kProgram, {QStringLiteral("simulate"), QStringLiteral("--db"), db, QStringLiteral("--world"),
                       QStringLiteral("scripted"), QStringLiteral("--behaviours"), behaviours,
                       QStringLiteral("--script"), script, QStringLiteral("--start"),
                       QStringLiteral("2026-12-14 11:00"), QStringLiteral("--span"), QStringLiteral("2h")});
    ASSERT_TRUE(p.waitForFinished(120000));
    const QString out = QString::fromUtf8(p.readAllStandardOutput());
    EXPECT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
    EXPECT_EQ(out.count(QStringLiteral("Shall I carry your meal?")), 1) << out.toStdString();
    const qsizetype at = out.indexOf(QStringLiteral("Shall I carry your meal?"));
    ASSERT_GT(at, 0);
    EXPECT_TRUE(out.lastIndexOf(QStringLiteral("2026-12-14 12:0"), at) >= 0)
        << "said after the microwave went on";
}

// Issue 15 item 7: a fetch can be checked headless: the plan, each planned step with why, and the
// objects' moves are lines of `simulate --json`.
TEST(SimulateCommandTest, JsonLinesShowThePlanItsStepsAndTheObjectsMoves)
{
    QTemporaryDir dir;
    const QString behaviours = dir.filePath(QStringLiteral("b.json"));
    write(behaviours, R"({"format":"teachshow-behaviours","version":1,"behaviours":[{"name":"Pills",
        "priority":30,"conditions":[{"kind":"sensor","sensor":"Microwave door","value":"Open"}],
        "actions":[{"do":"bring","object":"pills box"}]}]})");
    const QString script = dir.filePath(QStringLiteral("s.json"));
    write(script, R"({"format":"teachshow-script","version":1,"events":[
        {"at":"12:00","do":"set","sensor":"Microwave door","value":"Open"}]})");
    QProcess p;
    p.start(kProgram, {QStringLiteral("simulate"), QStringLiteral("--world"), QStringLiteral("scripted"),
                       QStringLiteral("--behaviours"), behaviours, QStringLiteral("--script"), script,
                       QStringLiteral("--start"), QStringLiteral("2026-12-14 11:59"),
                       QStringLiteral("--span"), QStringLiteral("10m"), QStringLiteral("--json")});
    ASSERT_TRUE(p.waitForFinished(120000));
    EXPECT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
    bool plan = false, step = false, onTray = false, handedOver = false;
    const QList<QByteArray> lines = p.readAllStandardOutput().split('\n');
    for (const QByteArray& l : lines) {
        const QJsonObject o = QJsonDocument::fromJson(l).object();
        const QString detail = o.value(QStringLiteral("detail")).toString();
        plan = plan ||
               detail.startsWith(QStringLiteral("plan to bring me the pills box: go to the Small cupboard"));
        step = step || (detail == QStringLiteral("go to the Small cupboard") &&
                        o.value(QStringLiteral("reason")).toString() ==
                            QStringLiteral("because the pills box was at the Small cupboard"));
        if (o.value(QStringLiteral("event")).toString() == QLatin1String("object") &&
            o.value(QStringLiteral("object")).toString() == QLatin1String("pills box")) {
            onTray = onTray || o.value(QStringLiteral("to")).toString() == QLatin1String("on the tray");
            handedOver =
                handedOver || o.value(QStringLiteral("to")).toString() == QLatin1String("with the person");
        }
    }
    EXPECT_TRUE(plan);
    EXPECT_TRUE(step);
    EXPECT_TRUE(onTray);
    EXPECT_TRUE(handedOver);
}

// A logout or shutdown sends the window SIGTERM: it ends as its own Quit does (exit 0, the house time saved,
// the lock file removed), where it used to die and leave the lock for the next start to take over as stale.
TEST(GuiCommandTest, SigtermClosesTheWindowAsQuitDoes)
{
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("home.db"));
    const QString lock = db + QStringLiteral(".lock");
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
    env.insert(QStringLiteral("XDG_DATA_HOME"), dir.filePath(QStringLiteral("data")));
    p.setProcessEnvironment(env);
    p.start(kProgram, {QStringLiteral("gui"), QStringLiteral("--db"), db, QStringLiteral("--language"),
                       QStringLiteral("en")});
    ASSERT_TRUE(p.waitForStarted());
    QElapsedTimer t;
    t.start();
    while (!QFile::exists(lock) && t.elapsed() < 60000 && p.state() == QProcess::Running)
        p.waitForFinished(100);
    ASSERT_TRUE(QFile::exists(lock)) << "the window took the database: "
                                     << p.readAllStandardError().toStdString();
    p.waitForFinished(2000); // let it reach its event loop; a signal before that is kept for it
    ASSERT_EQ(p.state(), QProcess::Running) << p.readAllStandardError().toStdString();
    p.terminate();
    ASSERT_TRUE(p.waitForFinished(30000));
    EXPECT_EQ(p.exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
    EXPECT_FALSE(QFile::exists(lock)) << "the lock is removed as on Quit";
    auto opened = Database::open(db);
    ASSERT_TRUE(opened.ok()) << opened.error().toStdString();
    EXPECT_TRUE(savedtime::load(**opened).has_value()) << "it kept its house time";
}

/// Runs teachshow with `args`; returns its exit code and what it wrote to stderr.
std::pair<int, QString> runTeachshow(const QStringList& args)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen")); // a window would show
    p.setProcessEnvironment(env);
    p.start(kProgram, args);
    if (!p.waitForFinished(30000)) {
        p.kill();
        p.waitForFinished();
        return {-1, QStringLiteral("it did not stop: a window or a command ran")};
    }
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardError())};
}

// A word no command or option takes is refused in plain words before anything runs: `evaluate DIR` used to
// judge the default data set, and `--db FILE sensors` to open the window on that database.
TEST(CommandLineTest, AWordNothingTakesIsRefusedNotIgnored)
{
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("home.db"));

    auto [code, err] = runTeachshow({QStringLiteral("evaluate"), dir.path()});
    EXPECT_EQ(code, 2) << err.toStdString();
    EXPECT_TRUE(err.contains(QStringLiteral("teachshow evaluate: it takes no \"%1\"").arg(dir.path())))
        << err.toStdString();

    std::tie(code, err) = runTeachshow({QStringLiteral("--db"), db, QStringLiteral("sensors")});
    EXPECT_EQ(code, 2) << err.toStdString();
    EXPECT_TRUE(err.contains(QStringLiteral("the command comes first, then its options: teachshow sensors")))
        << err.toStdString();

    std::tie(code, err) = runTeachshow({QStringLiteral("--db"), db, QStringLiteral("frobnicate")});
    EXPECT_EQ(code, 2) << err.toStdString();
    EXPECT_TRUE(err.contains(QStringLiteral("\"frobnicate\" is neither a command nor an option")))
        << err.toStdString();

    std::tie(code, err) = runTeachshow({QStringLiteral("import"), QStringLiteral("a.json"),
                                        QStringLiteral("b.json"), QStringLiteral("--db"), db});
    EXPECT_EQ(code, 2) << err.toStdString();
    EXPECT_TRUE(err.contains(QStringLiteral("it takes one FILE, and \"b.json\" is one too many")))
        << err.toStdString();
    EXPECT_FALSE(QFile::exists(db)) << "nothing ran, so no database was made";

    // What a command takes still runs: sensors on that database prints them.
    std::tie(code, err) = runTeachshow({QStringLiteral("sensors"), QStringLiteral("--db"), db});
    EXPECT_EQ(code, 0) << err.toStdString();
}

} // namespace
} // namespace ts
