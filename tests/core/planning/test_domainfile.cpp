#include "planworldfixture.h"

#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace ts;
using namespace ts::planning;
using namespace ts::planning::test;

namespace {

/// A domain of one task "t" (params ?o) with one method, its preconditions and steps given.
QString load(const QString& pre, const QString& steps, const QString& extra = {})
{
    const QString text = QStringLiteral(R"({"format":"teachshow-planning","version":1,"tasks":[
        {"task":"t","params":["?o"],%3"methods":[{"name":"m","pre":%1,"do":%2}]}]})")
                             .arg(pre, steps, extra);
    auto d = loadDomain(json(text.toUtf8().constData()), smallHouse(), QStringLiteral("d.json"));
    return d ? QString() : d.error();
}

} // namespace

TEST(DomainFile, AWellFormedDomainLoads)
{
    EXPECT_EQ(load(R"([["at","?o","?p"],["reachable","?p"]])", R"([["!move_to","?p"],["!grasp","?o"]])"),
              QString());
    EXPECT_EQ(load(R"([["sensor","Microwave","Off"],["not",["at","?x","Dining Room Table"]]])", R"([])"),
              QString());
}

TEST(DomainFile, UnknownTaskAndActionAreNamed)
{
    EXPECT_EQ(load("[]", R"([["fetch","?o"]])"),
              QStringLiteral(
                  "d.json: tasks[0].methods[0].do[0]: unknown task \"fetch\" (the tasks are t; the robot's "
                  "actions start with !)"));
    EXPECT_TRUE(
        load("[]", R"([["!fly","?o"]])").contains(QStringLiteral("\"!fly\" is not an action of the robot")));
}

TEST(DomainFile, AnUnboundVariableIsRefused)
{
    EXPECT_EQ(load("[]", R"([["!move_to","?place"]])"),
              QStringLiteral(
                  "d.json: tasks[0].methods[0].do[0][1]: unbound variable ?place: no parameter or earlier "
                  "condition gives it a value"));
    // eq only binds once its first side has a value.
    EXPECT_TRUE(load(R"([["eq","?a","?b"]])", "[]").contains(QStringLiteral("unbound variable ?a")));
    // A variable first seen inside "not" is not bound after it.
    EXPECT_TRUE(load(R"([["not",["at","?x","Kitchen Worktop"]]])", R"([["!grasp","?x"]])")
                    .contains(QStringLiteral("unbound variable ?x")));
    EXPECT_TRUE(load("[]", "[]", R"("no_plan":"the ?thing is lost",)")
                    .contains(QStringLiteral("unbound variable ?thing")));
    const QString because = QStringLiteral(R"({"format":"teachshow-planning","version":1,"tasks":[
        {"task":"t","methods":[{"name":"m","do":[],"because":"the ?cup"}]}]})");
    auto d = loadDomain(json(because.toUtf8().constData()), smallHouse(), QStringLiteral("d.json"));
    ASSERT_FALSE(d);
    EXPECT_TRUE(d.error().contains(QStringLiteral("because: unbound variable ?cup")));
}

TEST(DomainFile, AMethodThatCanNeverApplyIsRefused)
{
    EXPECT_EQ(load(R"([["graspable","meal"]])", "[]"),
              QStringLiteral(
                  "d.json: tasks[0].methods[0].pre[0]: this method can never apply: the condition is false "
                  "in every house"));
    EXPECT_TRUE(load(R"([["reachable","Sofa Seat 0"]])", "[]").contains(QStringLiteral("can never apply")));
    EXPECT_TRUE(load(R"([["eq","Kitchen Worktop","Dining Room Table"]])", "[]")
                    .contains(QStringLiteral("can never apply")));
    EXPECT_TRUE(load(R"([["in_room","Kitchen Worktop","Dining Room"]])", "[]")
                    .contains(QStringLiteral("can never apply")));
    EXPECT_TRUE(load(R"([["on_tray","?o"],["not",["on_tray","?o"]]])", "[]")
                    .contains(QStringLiteral("a condition and its opposite")));
}

TEST(DomainFile, NamesArgumentsAndFormatAreChecked)
{
    EXPECT_TRUE(load(R"([["near","?o"]])", "[]")
                    .contains(QStringLiteral("\"near\" is not a condition the planner knows")));
    EXPECT_TRUE(load(R"([["at","?o"]])", "[]").contains(QStringLiteral("\"at\" takes 2 argument(s), not 1")));
    EXPECT_TRUE(load(R"([["at","teapot","?p"]])", "[]")
                    .contains(QStringLiteral("there is no object called \"teapot\"")));
    EXPECT_TRUE(load(R"([["robot_at","Attic"]])", "[]")
                    .contains(QStringLiteral("there is no place called \"Attic\"")));
    EXPECT_TRUE(load(R"([["person_in","Kitchen Worktop"]])", "[]")
                    .contains(QStringLiteral("is a place, not a room")));
    EXPECT_TRUE(
        load(R"([["sensor","Kettle","On"]])", "[]").contains(QStringLiteral("no sensor called \"Kettle\"")));
    EXPECT_TRUE(load(R"([["sensor","Microwave","Hot"]])", "[]")
                    .contains(QStringLiteral("Microwave is \"On\" or \"Off\"")));
    EXPECT_TRUE(
        load("[]", R"([["!grasp"]])").contains(QStringLiteral("\"!grasp\" takes 1 argument(s), not 0")));
    EXPECT_TRUE(load("[]", "{}").contains(QStringLiteral("do: should be a list of steps")));

    auto wrong = loadDomain(json(R"({"format":"house","version":1,"tasks":[]})"), smallHouse(), "x.json");
    ASSERT_FALSE(wrong);
    EXPECT_TRUE(wrong.error().startsWith(QStringLiteral("x.json: format:")));
    auto twice = loadDomain(json(R"({"format":"teachshow-planning","version":1,"tasks":[
        {"task":"a","methods":[{"name":"m","do":[]}]},{"task":"a","methods":[{"name":"m","do":[]}]}]})"),
                            smallHouse(), "x.json");
    ASSERT_FALSE(twice);
    EXPECT_TRUE(twice.error().contains(QStringLiteral("there is already a task called \"a\"")));
    auto noMethods = loadDomain(json(R"({"format":"teachshow-planning","version":1,"tasks":[{"task":"a"}]})"),
                                smallHouse(), "x.json");
    ASSERT_FALSE(noMethods);
    EXPECT_TRUE(noMethods.error().contains(QStringLiteral("a task needs at least one method")));
}

TEST(DomainFile, FilesOnDiskAreReadWithTheirNameInMessages)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("broken.json"));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("{ not json");
    f.close();
    auto d = loadDomainFile(path, smallHouse());
    ASSERT_FALSE(d);
    EXPECT_TRUE(d.error().startsWith(QStringLiteral("broken.json"))) << d.error().toStdString();
    auto missing = loadDomainFile(dir.filePath(QStringLiteral("none.json")), smallHouse());
    EXPECT_FALSE(missing);
}

TEST(DomainFile, ATaskMayUseOneDefinedInAnotherFile)
{
    // carry.json's "take" uses fetch.json's "pick_up": loading carry.json alone names what is missing.
    auto alone = loadDomainFile(QStringLiteral(":/planning/carry.json"), smallHouse());
    ASSERT_FALSE(alone);
    EXPECT_TRUE(alone.error().contains(QStringLiteral("unknown task \"pick_up\"")))
        << alone.error().toStdString();
    EXPECT_TRUE(loadDomainFiles(shippedDomainFiles(), smallHouse()));
}

// Every sentence of the shipped domains is in the list the translators see (kShippedSentences), so the
// window never says one in English while the rest is in French; a technician's own sentence is said as
// written, and each ?variable is filled with the shown name of its value.
TEST(DomainFile, EveryShippedSentenceIsOneTheTranslatorsSee)
{
    const QStringList listed = shippedSentences();
    int seen = 0;
    for (const QString& path : shippedDomainFiles()) {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
        const QString text = QString::fromUtf8(f.readAll());
        static const QRegularExpression said(QStringLiteral("\"(because|no_plan)\"\\s*:\\s*\"([^\"]*)\""));
        for (auto it = said.globalMatch(text); it.hasNext();) {
            const QString sentence = it.next().captured(2);
            ++seen;
            EXPECT_TRUE(listed.contains(sentence)) << path.toStdString() << ": \"" << sentence.toStdString()
                                                   << "\" is not in kShippedSentences (domainwords.cpp)";
        }
    }
    EXPECT_GT(seen, 20);
}

TEST(DomainFile, FillInSaysTheShownNames)
{
    PlanWorld w;
    w.objects.append({120, QStringLiteral("cup"), true, QStringLiteral("la tasse")});
    w.places.append({7, QStringLiteral("Kitchen Worktop"), 1, true, QStringLiteral("Plan de travail")});
    w.index();
    EXPECT_EQ(fillIn(QStringLiteral("the ?object was at the ?place"),
                     {QStringLiteral("?object"), QStringLiteral("?place")}, {120, 7}, w),
              QStringLiteral("the la tasse was at the Plan de travail"))
        << "no translator installed here: the sentence in English, the names as shown";
    EXPECT_EQ(fillIn(QStringLiteral("my own ?object words"), {QStringLiteral("?object")}, {120}, w),
              QStringLiteral("my own la tasse words"));
}
