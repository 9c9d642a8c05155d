// Catalogue: the Teach Me wizard's fields (gui/teach), filled in as a person would (typed or pasted
// text, offscreen): the behaviour's name, the words the robot says, times, durations and weekdays.
// A refusal is shown on the page in plain words and saves nothing; what is accepted is saved exactly
// as typed.
#include "../catalogue.h"
#include "core/behaviour/behaviourservice.h"
#include "guifixture.h"
#include "teachdriver.h"

#include <QLineEdit>
#include <QSpinBox>
#include <QTest>
#include <functional>
#include <gtest/gtest.h>
#include <ostream>

namespace ts::catalogue {
namespace {

using gui::WhenPage;
using test::GuiFixture;
using test::TeachDriver;

/// How far a case got: saved (with the id) or refused (with what the page said).
struct Attempt
{
    bool saved = false;
    int id = 0;
    QString message;
};

/// Puts text into a field as pasting does (every character, even ones no keyboard types).
void paste(TeachDriver& d, const char* field, const QString& text)
{
    QLineEdit* e = d.find<QLineEdit>(field);
    ASSERT_NE(e, nullptr) << field;
    e->setFocus();
    e->selectAll();
    e->insert(text);
}

Attempt refusedWith(const TeachDriver& d)
{
    return {false, 0, d.problem()};
}

/// The whole path: WHAT says `words`, WHEN is `when` (default: a reminder at 15:00), REVIEW names it.
Attempt teach(TeachDriver& d, const QString& words, const QString& name,
              const std::function<void(TeachDriver&)>& when = {})
{
    d.openNew();
    d.pick(gui::SkillListModel::Kind::Say);
    paste(d, "wordsEdit", words);
    d.learnStep();
    if (!d.problem().isEmpty())
        return refusedWith(d);
    if (!d.next())
        return refusedWith(d);
    if (when)
        when(d);
    else
        d.diaryAt(QStringLiteral("15:00"));
    d.learnCondition();
    if (!d.problem().isEmpty())
        return refusedWith(d);
    if (!d.next())
        return refusedWith(d);
    paste(d, "nameEdit", name);
    if (!d.finish())
        return refusedWith(d);
    return {true, d.wizard().savedId(), {}};
}

const QString kWords = QStringLiteral("Time for tea");
const QString kName = QStringLiteral("Tea");

using Op = std::function<Attempt(TeachDriver&)>;
Op words(const QString& w)
{
    return [w](TeachDriver& d) { return teach(d, w, kName); };
}
Op name(const QString& n)
{
    return [n](TeachDriver& d) { return teach(d, kWords, n); };
}
Op time(const QString& t)
{
    return [t](TeachDriver& d) { return teach(d, kWords, kName, [t](TeachDriver& dd) { dd.diaryAt(t); }); };
}
Op diary(WhenPage::DiaryMode mode, const QString& a, const QString& b = {})
{
    return [=](TeachDriver& d) {
        return teach(d, kWords, kName, [=](TeachDriver& dd) {
            dd.diary(mode, a);
            if (!b.isEmpty())
                paste(dd, "time2Edit", b);
        });
    };
}
Op lasting(int amount, const char* unit)
{
    return [=](TeachDriver& d) {
        return teach(d, kWords, kName, [=](TeachDriver& dd) {
            dd.houseThing(QStringLiteral("Kitchen"), QStringLiteral("Microwave"), QStringLiteral("On"),
                          "timingFor", amount, QString::fromLatin1(unit));
        });
    };
}

struct TeachCase
{
    const char* id;
    const char* input;
    Op op;
    Outcome outcome;
    const char* mention = "";
    QString words = kWords;                       ///< accepted: what must be stored for the robot to say
    QString name = kName;                         ///< accepted: the name that must be stored
    std::function<void(TeachDriver&)> setup = {}; ///< done before what is saved is compared
    Millis duration = 0; ///< accepted: the "for more than" that must be stored (0: not checked)
};

const std::vector<TeachCase>& cases()
{
    using O = Outcome;
    static const std::vector<TeachCase> all = {
        {"teach-01", "words: nothing", words({}), O::Refused, "words"},
        {"teach-02", "words: spaces only", words(QStringLiteral("    ")), O::Refused, "words"},
        {"teach-03", "words: 10,000 characters", words(longText()), O::Refused, "500"},
        {"teach-04", "words: a NUL character", words(withNul()), O::Refused, "character"},
        {"teach-05", "words: control characters", words(withControl()), O::Refused, "character"},
        {"teach-06", "words: quotes ' \" “ ”", words(quotes()), O::Accepted, "", quotes()},
        {"teach-07", "words: an SQL fragment", words(sqlFragment()), O::Accepted, "", sqlFragment()},
        {"teach-08", "words: Chinese", words(chinese()), O::Accepted, "", chinese()},
        {"teach-09", "words: Arabic (right to left)", words(arabic()), O::Accepted, "", arabic()},
        {"teach-10", "words: emoji", words(emoji()), O::Accepted, "", emoji()},
        {"teach-11", "words: combining marks", words(combining()), O::Accepted, "", combining()},
        {"teach-12", "words: spaces around and doubled inside", words(QStringLiteral(" Time  for   tea  ")),
         O::Accepted, "", QStringLiteral(" Time  for   tea  ")},
        {"teach-13", "time: 25:61", time(QStringLiteral("25:61")), O::Refused, "25:61"},
        {"teach-14", "time: 24:00", time(QStringLiteral("24:00")), O::Refused, "24:00"},
        {"teach-15", "time: -1:00", time(QStringLiteral("-1:00")), O::Refused, "-1:00"},
        {"teach-16", "time: \"noon\"", time(QStringLiteral("noon")), O::Refused, "17:00"},
        {"teach-17", "time: nothing", time({}), O::Refused, "type the time"},
        {"teach-18", "time: 10,000 characters",
         [](TeachDriver& d) {
             return teach(d, kWords, kName, [](TeachDriver& dd) {
                 dd.diaryAt({});
                 paste(dd, "timeEdit", longText());
             });
         },
         O::Refused, "17:00"},
        {"teach-19", "time: midnight (00:00)", time(QStringLiteral("00:00")), O::Refused, "midnight"},
        {"teach-20", "between 10:00 and 10:00",
         diary(WhenPage::DiaryBetween, QStringLiteral("10:00"), QStringLiteral("10:00")), O::Refused, "same"},
        {"teach-21", "between 10:00 and 25:00",
         diary(WhenPage::DiaryBetween, QStringLiteral("10:00"), QStringLiteral("25:00")), O::Refused,
         "25:00"},
        {"teach-22", "on some days, with no day ticked", diary(WhenPage::DiaryDays, {}), O::Refused,
         "tick the days"},
        {"teach-23", "\"for more than\" 0 minutes", lasting(0, "minutes"), O::Refused, "longer than nothing"},
        {"teach-24",
         "\"for more than\" -5 minutes typed: the box takes no minus (5 minutes)",
         [](TeachDriver& d) {
             return teach(d, kWords, kName, [](TeachDriver& dd) {
                 dd.houseThing(QStringLiteral("Kitchen"), QStringLiteral("Microwave"), QStringLiteral("On"),
                               "timingFor", 1, QStringLiteral("minutes"));
                 auto* s = dd.wizard().findChild<QSpinBox*>(QStringLiteral("forAmount"));
                 s->setFocus();
                 s->selectAll();
                 QTest::keyClicks(s, QStringLiteral("-5"));
             });
         },
         O::Accepted,
         "",
         QString(),
         kName,
         {},
         5 * kMinute},
        {"teach-25",
         "\"for more than\" 87600 hours (10 years) typed: the box stops at 999",
         [](TeachDriver& d) {
             return teach(d, kWords, kName, [](TeachDriver& dd) {
                 dd.houseThing(QStringLiteral("Kitchen"), QStringLiteral("Microwave"), QStringLiteral("On"),
                               "timingFor", 1, QStringLiteral("hours"));
                 auto* s = dd.wizard().findChild<QSpinBox*>(QStringLiteral("forAmount"));
                 s->setFocus();
                 s->selectAll();
                 QTest::keyClicks(s, QStringLiteral("87600"));
             });
         },
         O::Accepted,
         "",
         QString(),
         kName,
         {},
         876 * kHour},
        // Issue 12, decision 129: a cleared name is asked for, with a suggestion, not silently made up.
        {"teach-26", "name: nothing (asked for, a name is suggested)", name({}), O::Refused,
         "give it a name"},
        {"teach-27", "name: 10,000 characters", name(longText()), O::Refused, "name"},
        {"teach-28", "name: a NUL character", name(withNul()), O::Refused, "name"},
        {"teach-29", "name: control characters", name(withControl()), O::Refused, "name"},
        {"teach-30", "name: a behaviour already taught (other case)", name(QStringLiteral("AFTERNOON TEA")),
         O::Refused, "already", kWords, kName,
         [](TeachDriver& d) { ASSERT_TRUE(teach(d, kWords, QStringLiteral("Afternoon tea")).saved); }},
        {"teach-31", "name: an SQL fragment", name(sqlFragment()), O::Accepted, "", kWords, sqlFragment()},
        {"teach-32", "name: quotes", name(quotes()), O::Accepted, "", kWords, quotes()},
        {"teach-33", "name: Chinese", name(chinese()), O::Accepted, "", kWords, chinese()},
        {"teach-34", "name: Arabic with emoji", name(arabic() + emoji()), O::Accepted, "", kWords,
         arabic() + emoji()},
        {"teach-35", "go to: a point in the house that is not a place",
         [](TeachDriver& d) {
             d.openNew();
             d.wizard().placePicked(0);
             return refusedWith(d);
         },
         O::Refused, "not a place"},
    };
    return all;
}

void PrintTo(const TeachCase& c, std::ostream* os)
{
    *os << c.id;
}

const bool registered = [] {
    for (const TeachCase& c : cases())
        add({QString::fromLatin1(c.id), QStringLiteral("Teach Me wizard"), QString::fromUtf8(c.input),
             c.outcome});
    return true;
}();

struct TeachCatalogue : testing::TestWithParam<TeachCase>
{
    GuiFixture f{test::at("2026-12-14 10:00")};
    TeachDriver d{f.window()};
};

TEST_P(TeachCatalogue, RefusedOnThePageOrSavedExactly)
{
    const TeachCase& c = GetParam();
    ASSERT_TRUE(registered);
    if (c.setup)
        c.setup(d);
    const QString before = dump(*f.house.db, f.house.store.get());
    const Attempt a = c.op(d);
    if (c.outcome == Outcome::Refused) {
        ASSERT_FALSE(a.saved) << c.id << " was saved";
        EXPECT_EQ(messageProblem(a.message, QString::fromUtf8(c.mention)), QString())
            << a.message.toStdString();
        EXPECT_EQ(dump(*f.house.db, f.house.store.get()), before) << c.id << " changed what was saved";
        return;
    }
    ASSERT_TRUE(a.saved) << a.message.toStdString();
    auto u = f.session().behaviours().userBehaviour(a.id);
    ASSERT_TRUE(u.ok()) << u.error().toStdString();
    EXPECT_EQ(u->name, c.name);
    if (c.duration) {
        EXPECT_EQ(u->spec.duration, c.duration);
        return;
    }
    EXPECT_EQ(u->spec.text, c.words) << "kept exactly as typed";
}

INSTANTIATE_TEST_SUITE_P(Cases, TeachCatalogue, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<TeachCase>& i) {
                             return QString::fromLatin1(i.param.id).remove(QLatin1Char('-')).toStdString();
                         });

} // namespace
} // namespace ts::catalogue
