// Catalogue: Show Me's activities and recordings in core (learning/activitystore, recorder). The store
// itself refuses what the panel refuses (empty names, names over 60 letters), so every caller gets the
// same plain reason; an empty recording is undone entirely.
#include "catalogue.h"
#include "core/learning/activitystore.h"
#include "core/learning/recorder.h"
#include "support/testdb.h"

#include <functional>
#include <gtest/gtest.h>
#include <ostream>

namespace ts::catalogue {
namespace {

struct ShowMe
{
    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    learn::ActivityStore activities{*fx.db, *fx.store};
    learn::Recorder recorder{activities};
    int food = 0;      ///< "Preparing food", with a recording of a few moments
    int tv = 0;        ///< "Watching TV"
    int recording = 0; ///< the recording of "Preparing food"

    ShowMe()
    {
        auto r = recorder.start(QStringLiteral("Preparing food"));
        EXPECT_TRUE(r.ok()) << r.error().toStdString();
        recording = r.ok() ? *r : 0;
        for (int i = 0; i < 3; ++i) {
            fx.clock.advance(kSecond);
            recorder.onTick(fx.clock.now());
        }
        EXPECT_TRUE(recorder.finishLevel().ok());
        food = activities.findByName(QStringLiteral("Preparing food"))->id;
        auto t = activities.create(QStringLiteral("Watching TV"));
        EXPECT_TRUE(t.ok());
        tv = t.ok() ? t->id : 0;
    }
};

/// What a case does; returns the result and, when it made or renamed an activity, its id.
using Op = std::function<Status(ShowMe&, int& activity)>;

Op create(const QString& name, int parent = 0)
{
    return [name, parent](ShowMe& s, int& id) -> Status {
        auto a = s.activities.create(name, parent);
        if (!a)
            return fail(a.error());
        id = a->id;
        return {};
    };
}

Op rename(const QString& name)
{
    return [name](ShowMe& s, int& id) {
        id = s.tv;
        return s.activities.rename(s.tv, name);
    };
}

struct ActivityCase
{
    const char* id;
    const char* input;
    Op op;
    Outcome outcome;
    const char* mention = "";
    QString stored = {}; ///< accepted: the name as stored
};

QString letters(int n)
{
    return QString(n, QLatin1Char('a'));
}

const std::vector<ActivityCase>& cases()
{
    using O = Outcome;
    static const std::vector<ActivityCase> all = {
        {"activity-01", "an empty name", create({}), O::Refused, "name"},
        {"activity-02", "a name of spaces and tabs", create(QStringLiteral("  \t ")), O::Refused, "name"},
        {"activity-03", "a name of 61 letters", create(letters(61)), O::Refused, "60"},
        {"activity-04", "a name of 10,000 characters", create(longText()), O::Refused, "60"},
        {"activity-05", "a name with a NUL character", create(withNul()), O::Refused, "character"},
        {"activity-06", "a name with control characters", create(withControl()), O::Refused, "character"},
        {"activity-07", "the name of an activity already shown, other case",
         create(QStringLiteral("preparing FOOD")), O::Refused, "already"},
        {"activity-08", "the name of a sensor (\"Microwave\")", create(QStringLiteral("Microwave")),
         O::Refused, "sensor"},
        {"activity-09", "an SQL fragment", create(sqlFragment()), O::Accepted, "", sqlFragment()},
        {"activity-10", "quotes ' \" “ ”", create(quotes()), O::Accepted, "", quotes()},
        {"activity-11", "a Chinese name", create(chinese()), O::Accepted, "", chinese()},
        {"activity-12", "an Arabic (right-to-left) name", create(arabic()), O::Accepted, "", arabic()},
        {"activity-13", "a name with emoji", create(emoji()), O::Accepted, "", emoji()},
        {"activity-14", "a name with combining marks", create(combining()), O::Accepted, "", combining()},
        {"activity-15", "a name of exactly 60 letters", create(letters(60)), O::Accepted, "", letters(60)},
        {"activity-16", "renamed to nothing", rename(QStringLiteral(" ")), O::Refused, "name"},
        {"activity-17", "renamed to 61 letters", rename(letters(61)), O::Refused, "60"},
        {"activity-18", "renamed to another activity's name", rename(QStringLiteral("Preparing Food")),
         O::Refused, "already"},
        {"activity-19", "renamed to a name with a NUL character", rename(withNul()), O::Refused, "character"},
        {"activity-20", "renamed to a Chinese name", rename(chinese()), O::Accepted, "", chinese()},
        {"activity-21", "a fourth level inside three",
         [](ShowMe& s, int& id) -> Status {
             auto b = s.activities.create(QStringLiteral("Cooking"), s.food);
             auto c = b ? s.activities.create(QStringLiteral("Boiling water"), b->id) : b;
             if (!c)
                 return fail(c.error());
             Status st = create(QStringLiteral("Filling the kettle"), c->id)(s, id);
             (void)s.activities.remove(b->id); // the two made here go again: only the refusal is compared
             return st;
         },
         O::Refused, "three levels"},
        {"activity-22", "inside an activity that does not exist", create(QStringLiteral("Cooking"), 4242),
         O::Refused, "no longer exists"},
        {"activity-23", "renaming an activity that does not exist",
         [](ShowMe& s, int&) { return s.activities.rename(4242, QStringLiteral("Cooking")); }, O::Refused,
         "no longer exists"},
        {"activity-24", "removing an activity that does not exist",
         [](ShowMe& s, int&) { return s.activities.remove(4242); }, O::Refused, "no longer exists"},
        {"activity-25", "an empty recording (finished at once)",
         [](ShowMe& s, int&) -> Status {
             auto r = s.recorder.start(QStringLiteral("Making tea"));
             if (!r)
                 return fail(r.error());
             return s.recorder.finishLevel();
         },
         O::Refused, "Nothing was recorded"},
        {"activity-26", "an empty recording of what I am not doing",
         [](ShowMe& s, int&) -> Status {
             auto r = s.recorder.startNegative();
             if (!r)
                 return fail(r.error());
             return s.recorder.finishLevel();
         },
         O::Refused, "Nothing was recorded"},
        {"activity-27", "a recording started with a name of 61 letters",
         [](ShowMe& s, int&) -> Status {
             auto r = s.recorder.start(letters(61));
             return r ? Status() : fail(r.error());
         },
         O::Refused, "60"},
        {"activity-28", "a recording renamed to 10,000 characters",
         [](ShowMe& s, int&) { return s.recorder.rename(s.recording, longText()); }, O::Refused, "60"},
        {"activity-29", "a recording renamed to a NUL character",
         [](ShowMe& s, int&) { return s.recorder.rename(s.recording, withNul()); }, O::Refused, "character"},
        {"activity-30", "a recording that does not exist, renamed",
         [](ShowMe& s, int&) { return s.recorder.rename(4242, QStringLiteral("Tea")); }, O::Refused,
         "no longer exists"},
        {"activity-31", "a recording that does not exist, deleted",
         [](ShowMe& s, int&) { return s.recorder.remove(4242); }, O::Refused, "no longer exists"},
        {"activity-32", "finishing when nothing is recorded",
         [](ShowMe& s, int&) { return s.recorder.finishLevel(); }, O::Refused, "Nothing is being recorded"},
        {"activity-33", "a sub-activity of what I am not doing",
         [](ShowMe& s, int&) -> Status {
             auto r = s.recorder.startNegative();
             if (!r)
                 return fail(r.error());
             Status st = s.recorder.nest(QStringLiteral("Cooking"));
             s.fx.clock.advance(kSecond);
             (void)s.recorder.finishAll(); // empty: undone
             return st;
         },
         O::Refused, "sub-activity"},
    };
    return all;
}

void PrintTo(const ActivityCase& c, std::ostream* os)
{
    *os << c.id;
}

const bool registered = [] {
    for (const ActivityCase& c : cases())
        add({QString::fromLatin1(c.id), QStringLiteral("Show Me activities and recordings (core)"),
             QString::fromUtf8(c.input), c.outcome});
    return true;
}();

struct ActivityCatalogue : testing::TestWithParam<ActivityCase>
{
    ShowMe s;
};

TEST_P(ActivityCatalogue, RefusedPlainlyOrStoredExactly)
{
    const ActivityCase& c = GetParam();
    ASSERT_TRUE(registered);
    ASSERT_GT(s.food, 0);
    const QString before = dump(*s.fx.db, s.fx.store.get());
    int id = 0;
    const Status st = c.op(s, id);
    if (c.outcome == Outcome::Refused) {
        ASSERT_FALSE(st.ok()) << c.id << " was accepted";
        EXPECT_EQ(messageProblem(st.error(), QString::fromUtf8(c.mention)), QString())
            << st.error().toStdString();
        EXPECT_EQ(dump(*s.fx.db, s.fx.store.get()), before) << c.id << " changed what was saved";
        return;
    }
    ASSERT_TRUE(st.ok()) << st.error().toStdString();
    const auto a = s.activities.find(id);
    ASSERT_TRUE(a.has_value());
    EXPECT_EQ(a->name, c.stored);
    EXPECT_EQ(s.activities.findByName(c.stored)->id, id) << "found again by its name";
    ASSERT_NE(s.fx.store->find(a->sensorId), nullptr);
    EXPECT_EQ(s.fx.store->find(a->sensorId)->name, c.stored) << "its sensor, for Teach Me, has the same name";
    auto q = s.fx.db->run(QStringLiteral("SELECT name FROM activities WHERE id = ?"), {id});
    ASSERT_TRUE(q.ok() && q->next());
    EXPECT_EQ(q->value(0).toString(), c.stored);
}

INSTANTIATE_TEST_SUITE_P(Cases, ActivityCatalogue, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<ActivityCase>& i) {
                             return QString::fromLatin1(i.param.id).remove(QLatin1Char('-')).toStdString();
                         });

} // namespace
} // namespace ts::catalogue
