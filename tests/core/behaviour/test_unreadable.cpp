// A user behaviour whose stored form no longer reads (issue 11, item 3): the window showed it as
// "Every day at (no time): say “”" and an export would have written that empty reminder. It is now
// marked with the reason, and exported exactly as it was stored.
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/houseindex.h"
#include "support/testdb.h"
#include "support/testindex.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <gtest/gtest.h>

namespace ts {
namespace {

TEST(UnreadableUserBehaviour, IsMarkedWithTheReasonAndExportedAsStored)
{
    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    auto indexOpened = ts::test::openIndex(*fx.db, *fx.store);
    HouseIndex& index = *indexOpened;
    BehaviourService service(*fx.db, *fx.store, index);
    ASSERT_TRUE(service.ensureBuiltInSkills().ok());
    TemplateSpec s;
    s.kind = TemplateSpec::Kind::Diary;
    s.name = QStringLiteral("Tea");
    s.time = 15 * kHour;
    s.text = QStringLiteral("Time for tea");
    s.actions << makeSkill(QStringLiteral("come to me"));
    ASSERT_TRUE(service.create(s).ok());
    // As if saved by a program that wrote what this one cannot read.
    ASSERT_TRUE(
        fx.db->run(QStringLiteral("UPDATE user_behaviours SET spec = replace(spec, '15:00', '99:99')")).ok());
    auto users = service.userBehaviours();
    ASSERT_TRUE(users.ok());
    ASSERT_EQ(users->size(), 1);
    EXPECT_FALSE(users->first().unreadable.isEmpty());
    EXPECT_TRUE(users->first().unreadable.contains(QStringLiteral("time")))
        << users->first().unreadable.toStdString();
    auto out = service.exportJson();
    ASSERT_TRUE(out.ok());
    const QJsonObject tea =
        QJsonDocument::fromJson(*out).object().value("user_behaviours").toArray().at(0).toObject();
    EXPECT_EQ(tea.value("time").toString(), QStringLiteral("99:99"));
    EXPECT_EQ(tea.value("text").toString(), QStringLiteral("Time for tea"));
}

// The index is opened, never made half-read: when the places cannot be read, open() says why.
TEST(HouseIndexOpen, SaysPlainlyWhenThePlacesCannotBeRead)
{
    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    ASSERT_TRUE(fx.db->run(QStringLiteral("ALTER TABLE locations RENAME TO locations_elsewhere")).ok());
    auto index = HouseIndex::open(*fx.db, *fx.store);
    ASSERT_FALSE(index.ok());
    EXPECT_TRUE(index.error().startsWith(QStringLiteral("The house's places could not be read:")))
        << index.error().toStdString();
}

} // namespace
} // namespace ts
