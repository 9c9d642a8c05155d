// Catalogue: a technician's planning domains (the folder "planning" beside the database, docs/planning.md,
// decision 150). A file that does not check is left out with a notice naming the file, the field and why;
// the shipped domains still plan, and nothing saved changes. A good file adds its tasks.
#include "catalogue.h"
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/planbridge.h"
#include "core/runtime/houseruntime.h"
#include "core/scenario/scriptedworld.h"
#include "support/testdb.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <functional>
#include <gtest/gtest.h>
#include <ostream>

namespace ts::catalogue {
namespace {

QByteArray domainOf(const QByteArray& tasks)
{
    return R"({"format":"teachshow-planning","version":1,"name":"Mine","tasks":[)" + tasks + "]}";
}

/// A task "fetch_it" with one method whose parts are given.
QByteArray method(const QByteArray& pre, const QByteArray& steps, const QByteArray& because = "\"asked\"")
{
    return domainOf(R"({"task":"fetch_it","params":["?object"],"no_plan":"I cannot fetch the ?object",
        "methods":[{"name":"fetch","pre":)" +
                    pre + R"(,"do":)" + steps + R"(,"because":)" + because + "}]}");
}

struct PlanningCase
{
    const char* id;
    const char* input;
    QByteArray bytes;
    Outcome outcome;
    const char* mention = "";
};

const std::vector<PlanningCase>& cases()
{
    using O = Outcome;
    static const std::vector<PlanningCase> all = {
        {"planning-01", "an empty file", {}, O::Refused, "mine.json"},
        {"planning-02", "plain text, not JSON", "bring the cup", O::Refused, "JSON"},
        {"planning-03", "another kind of file (a behaviour file)",
         R"({"format":"teachshow-behaviours","version":1,"tasks":[]})", O::Refused, "format"},
        {"planning-04", "a newer version (2)", R"({"format":"teachshow-planning","version":2,"tasks":[]})",
         O::Refused, "version"},
        {"planning-05", "a step naming an unknown task", method("[]", R"([["fetch", "?object"]])"),
         O::Refused, "unknown task"},
        {"planning-06", "a robot action that does not exist (!dance)", method("[]", R"([["!dance"]])"),
         O::Refused, "!dance"},
        {"planning-07", "an unbound variable in a step", method("[]", R"([["!move_to", "?place"]])"),
         O::Refused, "unbound variable"},
        {"planning-08", "a method that can never apply", method(R"([["reachable", "Sofa Seat 0"]])", "[]"),
         O::Refused, "never apply"},
        {"planning-09", "an object the house does not have", method(R"([["at", "teapot", "?place"]])", "[]"),
         O::Refused, "teapot"},
        {"planning-10", "a task the shipped domains already have (bring)",
         domainOf(
             R"({"task":"bring","params":["?object"],"no_plan":"no","methods":[{"name":"m","pre":[],"do":[],"because":"b"}]})"),
         O::Refused, "already"},
        {"planning-11", "a task without methods",
         domainOf(R"({"task":"fetch_it","params":["?object"],"no_plan":"no","methods":[]})"), O::Refused,
         "method"},
        {"planning-12", "a new task using the shipped ones",
         method(R"([["object", "?object"]])", R"([["bring", "?object"]])"), O::Accepted},
    };
    return all;
}

void PrintTo(const PlanningCase& c, std::ostream* os)
{
    *os << c.id;
}

const bool registered = [] {
    for (const PlanningCase& c : cases())
        add({QString::fromLatin1(c.id), QStringLiteral("planning domain file"), QString::fromUtf8(c.input),
             c.outcome});
    return true;
}();

struct PlanningCatalogue : testing::TestWithParam<PlanningCase>
{
    test::HouseFixture fx{test::at("2026-12-14 12:00")};
    ScriptedWorld world{*fx.store, fx.house, fx.clock};
    QTemporaryDir dir;
};

TEST_P(PlanningCatalogue, LeftOutPlainlyOrAdded)
{
    const PlanningCase& c = GetParam();
    ASSERT_TRUE(registered);
    {
        HouseRuntime first(*fx.db, *fx.store, fx.clock, world);
        ASSERT_TRUE(first.open().ok());
    }
    const QString before = dump(*fx.db, fx.store.get());
    const QString folder = dir.filePath(QStringLiteral("planning"));
    ASSERT_TRUE(QDir().mkpath(folder));
    QFile f(folder + QStringLiteral("/mine.json"));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(c.bytes);
    f.close();
    HouseRuntimeOptions options = defaultRuntimeOptions();
    options.planningFolder = folder;
    HouseRuntime runtime(*fx.db, *fx.store, fx.clock, world, options);
    ASSERT_TRUE(runtime.open().ok()) << "a technician's file never stops the house";
    const QString notices = runtime.notices().join(QLatin1Char('\n'));
    HouseIndex& house = runtime.houseIndex();
    auto domain = planbridge::domain(house, planbridge::world(house));
    ASSERT_TRUE(domain.ok()) << domain.error().toStdString();
    if (c.outcome == Outcome::Refused) {
        ASSERT_FALSE(notices.isEmpty()) << c.id << " was accepted";
        EXPECT_EQ(messageProblem(runtime.notices().first(), QString::fromUtf8(c.mention)), QString())
            << notices.toStdString();
        EXPECT_TRUE(notices.contains(QStringLiteral("mine.json")))
            << "names the file: " << notices.toStdString();
        EXPECT_LT(domain->task(QStringLiteral("fetch_it")), 0);
    } else {
        EXPECT_TRUE(notices.isEmpty()) << notices.toStdString();
        EXPECT_GE(domain->task(QStringLiteral("fetch_it")), 0);
    }
    // The shipped domains still plan, and nothing saved changed.
    const auto plan = planNow(makePlanned(QStringLiteral("bring"), house, 120), house);
    ASSERT_TRUE(plan);
    EXPECT_TRUE(plan->found) << plan->reason.toStdString();
    EXPECT_EQ(dump(*fx.db, fx.store.get()), before);
}

INSTANTIATE_TEST_SUITE_P(Cases, PlanningCatalogue, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<PlanningCase>& i) {
                             QString n = QString::fromLatin1(i.param.id);
                             return n.replace(QLatin1Char('-'), QLatin1Char('_')).toStdString();
                         });

} // namespace
} // namespace ts::catalogue
