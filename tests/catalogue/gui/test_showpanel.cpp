// Catalogue: Show Me in the window (gui/show): the activity name typed before "Start showing me",
// renaming a recording, and a recording finished before anything was stored. A refusal is shown on the
// panel in plain words and saves nothing; an accepted name is stored exactly.
#include "../catalogue.h"
#include "gui/show/recordinglistmodel.h"
#include "gui/show/showmepanel.h"
#include "showfixture.h"

#include <QLineEdit>
#include <QListView>
#include <QPushButton>
#include <QTest>
#include <functional>
#include <gtest/gtest.h>
#include <ostream>

namespace ts::catalogue {
namespace {

struct Panel
{
    test::ShowFixture f{test::at("2026-12-14 08:00")};
    gui::ShowMePanel panel{f.showMe()};

    Panel()
    {
        panel.show();
        // What the person is not doing, so what is shown next can be learnt at once.
        click("negativeButton");
        f.run(kMinute);
        click("finishButton");
        f.walkTo(QStringLiteral("Kitchen Worktop"));
        type(QStringLiteral("Preparing food"));
        click("startButton");
        f.run(kMinute);
        click("finishButton");
    }
    template <typename T> T* find(const char* name) const
    {
        return panel.findChild<T*>(QString::fromLatin1(name));
    }
    void click(const char* name) { QTest::mouseClick(find<QPushButton>(name), Qt::LeftButton); }
    void type(const QString& text)
    {
        auto* e = find<QLineEdit>("activityName");
        e->clear();
        e->insert(text);
    }
    /// Starts showing `name`, does something for a minute and finishes.
    void show(const QString& name)
    {
        type(name);
        click("startButton");
        if (!panel.problem().isEmpty())
            return;
        f.set(QStringLiteral("Kettle"), true);
        f.run(kMinute);
        click("finishButton");
    }
    void rename(const QString& name)
    {
        find<QListView>("recordingList")->setCurrentIndex(panel.recordings()->index(1));
        panel.askName = [name](const QString&) { return name; };
        click("renameButton");
    }
};

struct ShowCase
{
    const char* id;
    const char* input;
    std::function<void(Panel&)> op;
    Outcome outcome;
    const char* mention = "";
    QString stored = {}; ///< accepted: the activity's name as stored
};

std::function<void(Panel&)> showing(const QString& name)
{
    return [name](Panel& p) { p.show(name); };
}
std::function<void(Panel&)> renaming(const QString& name)
{
    return [name](Panel& p) { p.rename(name); };
}

const std::vector<ShowCase>& cases()
{
    using O = Outcome;
    static const std::vector<ShowCase> all = {
        {"show-01", "activity name: nothing", showing({}), O::Refused, "type what you are doing"},
        {"show-02", "activity name: spaces only", showing(QStringLiteral("   ")), O::Refused,
         "type what you are doing"},
        {"show-03", "activity name: 61 letters", showing(QString(61, QLatin1Char('a'))), O::Refused, "60"},
        {"show-04", "activity name: 10,000 characters", showing(longText()), O::Refused, "60"},
        {"show-05", "activity name: a NUL character", showing(withNul()), O::Refused, "character"},
        {"show-06", "activity name: control characters", showing(withControl()), O::Refused, "character"},
        {"show-07", "activity name: one already shown, other case", showing(QStringLiteral("PREPARING FOOD")),
         O::Refused, "already shown"},
        {"show-08", "activity name: a sensor's name (\"Kettle\")", showing(QStringLiteral("Kettle")),
         O::Refused, "sensor"},
        {"show-09", "activity name: an SQL fragment", showing(sqlFragment()), O::Accepted, "", sqlFragment()},
        {"show-10", "activity name: quotes", showing(quotes()), O::Accepted, "", quotes()},
        {"show-11", "activity name: Chinese", showing(chinese()), O::Accepted, "", chinese()},
        {"show-12", "activity name: Arabic (right to left)", showing(arabic()), O::Accepted, "", arabic()},
        {"show-13", "activity name: emoji and combining marks", showing(emoji() + combining()), O::Accepted,
         "", emoji() + combining()},
        {"show-14", "an empty recording (finished at once)",
         [](Panel& p) {
             p.type(QStringLiteral("Making tea"));
             p.click("startButton");
             p.click("finishButton");
         },
         O::Refused, "Nothing was recorded"},
        {"show-15", "rename to nothing", renaming(QStringLiteral("  ")), O::Refused, "type a name"},
        {"show-16", "rename to 61 letters", renaming(QString(61, QLatin1Char('b'))), O::Refused, "60"},
        {"show-17", "rename to a NUL character", renaming(withNul()), O::Refused, "character"},
        {"show-18", "rename to a sensor's name (\"Kettle\")", renaming(QStringLiteral("Kettle")), O::Refused,
         "sensor"},
        {"show-19", "rename to Chinese", renaming(chinese()), O::Accepted, "", chinese()},
    };
    return all;
}

void PrintTo(const ShowCase& c, std::ostream* os)
{
    *os << c.id;
}

const bool registered = [] {
    for (const ShowCase& c : cases())
        add({QString::fromLatin1(c.id), QStringLiteral("Show Me panel"), QString::fromUtf8(c.input),
             c.outcome});
    return true;
}();

struct ShowCatalogue : testing::TestWithParam<ShowCase>
{
    Panel p;
};

TEST_P(ShowCatalogue, RefusedOnThePanelOrStoredExactly)
{
    const ShowCase& c = GetParam();
    ASSERT_TRUE(registered);
    ASSERT_EQ(p.panel.problem(), QString());
    ASSERT_EQ(p.f.showMe().recorder().recordings().size(), 2);
    const QString before = dump(*p.f.house.db);
    c.op(p);
    if (c.outcome == Outcome::Refused) {
        const QString shown = p.panel.problem();
        EXPECT_EQ(messageProblem(shown, QString::fromUtf8(c.mention)), QString()) << shown.toStdString();
        EXPECT_EQ(dump(*p.f.house.db), before) << c.id << " changed what was saved";
        // An empty recording is undone: the same activities and recordings as before.
        EXPECT_EQ(p.f.showMe().recorder().recordings().size(), 2);
        EXPECT_EQ(p.f.showMe().activities().all().size(), 1);
        return;
    }
    EXPECT_EQ(p.panel.problem(), QString());
    const auto a = p.f.showMe().activities().findByName(c.stored);
    ASSERT_TRUE(a.has_value());
    EXPECT_EQ(a->name, c.stored);
    bool recorded = false;
    for (const learn::Recording& r : p.f.showMe().recorder().recordings())
        recorded = recorded || r.name == c.stored;
    EXPECT_TRUE(recorded) << "a recording has the name exactly";
}

INSTANTIATE_TEST_SUITE_P(Cases, ShowCatalogue, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<ShowCase>& i) {
                             return QString::fromLatin1(i.param.id).remove(QLatin1Char('-')).toStdString();
                         });

} // namespace
} // namespace ts::catalogue
