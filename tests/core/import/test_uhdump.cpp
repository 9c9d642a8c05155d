// The reader of the original robot house's MySQL dump: small dumps written for it (tests/data/uh),
// and the real one (data/uh-robot-house-2013).
#include "core/import/uhdump.h"
#include "support/testdb.h"

#include <QDir>
#include <QFile>
#include <gtest/gtest.h>

namespace ts::test {
namespace {

QString data(const char* name)
{
    return QStringLiteral(TEACHSHOW_TEST_DATA "/uh/") + QLatin1String(name);
}

const uh::Sequence* find(const uh::Data& d, const QString& name)
{
    for (const uh::Sequence& s : d.sequences)
        if (s.name == name)
            return &s;
    return nullptr;
}

TEST(UhDump, ReadsQuotesEscapesNullsAndLatin1)
{
    auto d = uh::loadDump(data("small.sql"));
    ASSERT_TRUE(d.ok()) << d.error().toStdString();
    ASSERT_EQ(d->sequences.size(), 2);
    const uh::Sequence* k = find(*d, QStringLiteral("kettleCheck"));
    ASSERT_TRUE(k);
    EXPECT_EQ(k->priority, 50);
    EXPECT_TRUE(k->interruptible);
    EXPECT_TRUE(k->schedulable);
    // \' is a quote, the semicolon inside the text does not end the statement, é is latin-1.
    EXPECT_EQ(k->description, QStringLiteral("It's the kettle; caf\u00e9 time"));
    const uh::Sequence* t = find(*d, QStringLiteral("lowerTray"));
    ASSERT_TRUE(t);
    EXPECT_FALSE(t->schedulable);
    EXPECT_EQ(t->description, QStringLiteral("Lower the tray if it's empty")); // '' is a quote
}

TEST(UhDump, RulesInTheirOrderWithBackslashEscapes)
{
    auto d = uh::loadDump(data("small.sql"));
    ASSERT_TRUE(d.ok()) << d.error().toStdString();
    ASSERT_EQ(d->rules.size(), 3);
    // Sorted by sequence and ruleOrder, whatever order the rows were in.
    EXPECT_EQ(d->rules.at(0).sequence, QStringLiteral("kettleCheck"));
    EXPECT_EQ(d->rules.at(0).order, 0);
    EXPECT_EQ(d->rules.at(0).type, QLatin1Char('R'));
    EXPECT_TRUE(d->rules.at(0).sql.contains(QStringLiteral("INTERVAL 120 SECOND")));
    EXPECT_EQ(d->rules.at(1).action, QStringLiteral("speak,0,Tea; or coffee?,,wait"));
    EXPECT_EQ(d->rules.at(1).text, QStringLiteral("says 'Tea?'"));
    EXPECT_EQ(d->rules.at(2).text, QStringLiteral("tray\\down\nnow"));
}

TEST(UhDump, NamedColumnsInAnotherOrderAndNull)
{
    auto d = uh::loadDump(data("small.sql"));
    ASSERT_TRUE(d.ok()) << d.error().toStdString();
    ASSERT_EQ(d->sensors.size(), 2);
    EXPECT_EQ(d->sensors.at(0).id, 51);
    EXPECT_EQ(d->sensors.at(0).name, QStringLiteral("Kettle"));
    EXPECT_EQ(d->sensors.at(0).typeId, 4);
    EXPECT_EQ(d->sensors.at(1).value, QStringLiteral("false"));
    QFile f(data("small.sql"));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    auto raw = uh::parseDump(f.readAll(), QStringLiteral("small.sql"));
    ASSERT_TRUE(raw.ok()) << raw.error().toStdString();
    const uh::SqlTable& sensors = raw->value(QStringLiteral("sensors"));
    const int icon = sensors.column(QStringLiteral("icon"));
    ASSERT_GE(icon, 0);
    EXPECT_FALSE(sensors.rows.at(0).at(icon).has_value()); // NULL
    EXPECT_EQ(sensors.rows.at(1).at(icon).value_or(QString()), QStringLiteral("3"));
}

TEST(UhDump, RefusesWhatItCannotReadSayingWhere)
{
    auto open = uh::loadDump(data("unterminated.sql"));
    ASSERT_FALSE(open.ok());
    EXPECT_TRUE(open.error().contains(QStringLiteral("unterminated.sql: line 2")))
        << open.error().toStdString();
    EXPECT_TRUE(open.error().contains(QStringLiteral("never closed")));
    auto count = uh::loadDump(data("wrongcount.sql"));
    ASSERT_FALSE(count.ok());
    EXPECT_TRUE(count.error().contains(QStringLiteral("line 3"))) << count.error().toStdString();
    EXPECT_TRUE(count.error().contains(QStringLiteral("row 2")));
    auto none = uh::loadDump(data("nosequences.sql"));
    ASSERT_FALSE(none.ok());
    EXPECT_TRUE(none.error().contains(QStringLiteral("there is no table Sequences")))
        << none.error().toStdString();
    auto column = uh::loadDump(data("missingcolumn.sql"));
    ASSERT_FALSE(column.ok());
    EXPECT_TRUE(column.error().contains(QStringLiteral("has no column interruptable")))
        << column.error().toStdString();
    auto missing = uh::loadDump(data("no-such-file.sql"));
    EXPECT_FALSE(missing.ok());
}

TEST(UhDump, TheRealDumpOf2013)
{
    // A copy of data/uh-robot-house-2013/robot-house.sql (uh-adapsys/accompany, DBat18July2013.sql).
    auto d = uh::loadDump(data("robot-house-2013.sql"));
    ASSERT_TRUE(d.ok()) << d.error().toStdString();
    EXPECT_EQ(d->sequences.size(), 84);
    EXPECT_EQ(d->rules.size(), 327);
    EXPECT_EQ(std::count_if(d->sequences.cbegin(), d->sequences.cend(),
                            [](const uh::Sequence& s) { return s.schedulable; }),
              44);
    const uh::Sequence* m = find(*d, QStringLiteral("RemindMedicine"));
    ASSERT_TRUE(m);
    EXPECT_EQ(m->priority, 30);
    EXPECT_EQ(m->description, QStringLiteral("Remind Me To Take My Medicine Between 5 and 7pm"));
}

} // namespace
} // namespace ts::test
