// Skills that run skills (issue 11, item 11): a file of thousands of skills is checked and saved in
// time linear in its size, whatever the order of the file, and a chain longer than the executor can
// run is refused when it is saved, in words. The large cases run in a child process under a CPU and
// memory limit, so the test is bounded without timing anything.
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/houseindex.h"
#include "support/testdb.h"
#include "support/testindex.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>
#include <sys/resource.h>

namespace ts {
namespace {

/// Limits this (child) process to `cpuSeconds` of CPU and `megabytes` of address space.
void limit(int cpuSeconds, int megabytes)
{
    const rlimit cpu{rlim_t(cpuSeconds), rlim_t(cpuSeconds)};
    const rlimit mem{rlim_t(megabytes) << 20, rlim_t(megabytes) << 20};
    setrlimit(RLIMIT_CPU, &cpu);
    setrlimit(RLIMIT_AS, &mem);
}

QString name(int i)
{
    return QStringLiteral("step %1").arg(i);
}

/// `count` skills; skill i runs skill i+1 unless i+1 starts a new chain of `chain` skills. Written last
/// first, so no skill's callee comes before it in the file.
QByteArray skillsFile(int count, int chain)
{
    QJsonArray skills;
    for (int i = count - 1; i >= 0; --i) {
        QJsonArray actions{QJsonObject{{"do", "say"}, {"text", QStringLiteral("Step %1").arg(i)}}};
        if ((i + 1) % chain != 0 && i + 1 < count)
            actions.append(QJsonObject{{"do", "skill"}, {"skill", name(i + 1)}});
        skills.append(QJsonObject{{"name", name(i)}, {"actions", actions}});
    }
    return QJsonDocument(QJsonObject{{"format", "teachshow-behaviours"}, {"version", 1}, {"skills", skills}})
        .toJson();
}

struct SkillChainTest : testing::Test
{
    SkillChainTest()
        : indexOpened(ts::test::openIndex(*fx.db, *fx.store)), index(*indexOpened),
          service(*fx.db, *fx.store, index)
    {
        EXPECT_TRUE(service.ensureBuiltInSkills().ok());
    }
    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    std::unique_ptr<HouseIndex> indexOpened;
    HouseIndex& index;
    BehaviourService service;
};

TEST_F(SkillChainTest, AChainAsDeepAsTheExecutorRunsIsSavedAndOneDeeperIsRefused)
{
    auto ok = service.importJson(skillsFile(kMaxSkillChain, kMaxSkillChain), QStringLiteral("skills.json"));
    ASSERT_TRUE(ok.ok()) << ok.error().toStdString();
    EXPECT_EQ(*ok, kMaxSkillChain);
    auto deeper = service.saveSkill(QStringLiteral("one more"), {makeSkill(name(0))});
    ASSERT_FALSE(deeper.ok());
    EXPECT_TRUE(deeper.error().contains(QStringLiteral("at most %1 deep").arg(kMaxSkillChain)))
        << deeper.error().toStdString();
    EXPECT_TRUE(deeper.error().contains(QStringLiteral("one more"))) << deeper.error().toStdString();
}

TEST_F(SkillChainTest, ACycleIsStillRefusedWithItsChain)
{
    const QByteArray file = R"({"format":"teachshow-behaviours","version":1,"skills":[
        {"name":"greet","actions":[{"do":"skill","skill":"welcome"}]},
        {"name":"welcome","actions":[{"do":"skill","skill":"greet"}]}]})";
    auto n = service.importJson(file, QStringLiteral("skills.json"));
    ASSERT_FALSE(n.ok());
    EXPECT_TRUE(n.error().contains(QStringLiteral("run itself for ever"))) << n.error().toStdString();
    EXPECT_TRUE(n.error().contains(QStringLiteral("“greet” runs “welcome”, which runs “greet”")))
        << n.error().toStdString();
}

TEST_F(SkillChainTest, TwoThousandAndOneSkillsInAChainAreRefusedQuickly)
{
    // Before: not finished after 300 s (each round of the import saved one skill and read them all).
    const auto child = [&] {
        limit(20, 2048);
        auto n = service.importJson(skillsFile(2001, 2001), QStringLiteral("chain.json"));
        std::exit(!n.ok() && n.error().contains(QStringLiteral("deep")) ? 0 : 1);
    };
    EXPECT_EXIT(child(), testing::ExitedWithCode(0), "");
}

TEST_F(SkillChainTest, TwoThousandSkillsInShortChainsAreSavedQuickly)
{
    const auto child = [&] {
        limit(20, 2048);
        auto n = service.importJson(skillsFile(2000, kMaxSkillChain), QStringLiteral("many.json"));
        auto all = service.skills();
        std::exit(n.ok() && *n == 2000 && all.ok() && all->size() >= 2000 ? 0 : 1);
    };
    EXPECT_EXIT(child(), testing::ExitedWithCode(0), "");
}

} // namespace
} // namespace ts
