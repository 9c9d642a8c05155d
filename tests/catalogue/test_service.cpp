// Catalogue: the BehaviourService API (what Teach Me calls). Every refusal is one plain sentence and
// leaves every table as it was; names and words that are accepted are stored and read back exactly.
#include "catalogue.h"
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/conditionfactory.h"
#include "core/behaviour/houseindex.h"
#include "support/testdb.h"
#include "support/testindex.h"

#include <QJsonDocument>
#include <functional>
#include <gtest/gtest.h>
#include <ostream>

namespace ts::catalogue {
namespace {

struct Service
{
    Service()
        : indexOpened(ts::test::openIndex(*fx.db, *fx.store)), index(*indexOpened),
          service(*fx.db, *fx.store, index)
    {
        EXPECT_TRUE(service.ensureBuiltInSkills().ok());
        auto id = service.create(tea(QStringLiteral("Medicine")));
        EXPECT_TRUE(id.ok()) << id.error().toStdString();
        medicine = id.ok() ? *id : 0;
    }
    static TemplateSpec tea(const QString& name = QStringLiteral("Tea"))
    {
        TemplateSpec s;
        s.kind = TemplateSpec::Kind::Diary;
        s.name = name;
        s.time = 15 * kHour;
        s.text = QStringLiteral("Time for tea");
        s.actions << makeSkill(QStringLiteral("come to me"));
        return s;
    }
    ConditionPtr condition(const char* json) const
    {
        auto c = ConditionFactory::instance().create(QJsonDocument::fromJson(json).object(), index,
                                                     QStringLiteral("c"));
        EXPECT_TRUE(c.ok()) << c.error().toStdString();
        return c.ok() ? *c : nullptr;
    }
    TemplateSpec held(Millis d) const
    {
        TemplateSpec s;
        s.kind = TemplateSpec::Kind::Duration;
        s.name = QStringLiteral("Microwave left on");
        s.conditions << condition(R"({"kind":"sensor","sensor":"Microwave","value":"On"})");
        s.duration = d;
        s.actions << makeSay(QStringLiteral("The microwave is still on"));
        return s;
    }
    int placeId(const QString& name) const
    {
        for (const Location& l : index.places())
            if (l.name == name)
                return l.id;
        return 0;
    }

    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    std::unique_ptr<HouseIndex> indexOpened;
    HouseIndex& index;
    BehaviourService service;
    int medicine = 0;
};

/// A call; for a created behaviour `id` receives its id.
using Op = std::function<Status(Service&, int& id)>;

Op createWith(const std::function<void(TemplateSpec&, Service&)>& change)
{
    return [change](Service& s, int& id) -> Status {
        TemplateSpec spec = Service::tea();
        change(spec, s);
        auto r = s.service.create(spec);
        if (!r)
            return fail(r.error());
        id = *r;
        return {};
    };
}

Op named(const QString& name)
{
    return createWith([name](TemplateSpec& t, Service&) { t.name = name; });
}
Op saying(const QString& words)
{
    return createWith([words](TemplateSpec& t, Service&) { t.text = words; });
}
Op sayStep(const QString& words)
{
    return createWith([words](TemplateSpec& t, Service&) { t.actions << makeSay(words); });
}
Op at(Millis time)
{
    return createWith([time](TemplateSpec& t, Service&) { t.time = time; });
}
Op result(const std::function<Status(Service&)>& f)
{
    return [f](Service& s, int&) { return f(s); };
}
template <typename T> Status status(const Result<T>& r)
{
    return r ? Status() : fail(r.error());
}

struct ServiceCase
{
    const char* id;
    const char* input;
    Op op;
    Outcome outcome;
    const char* mention = "";
    QString name = QStringLiteral("Tea");           ///< accepted: stored name
    QString words = QStringLiteral("Time for tea"); ///< accepted: stored words
};

const std::vector<ServiceCase>& cases()
{
    using O = Outcome;
    static const std::vector<ServiceCase> all = {
        {"service-01", "create: an empty name", named({}), O::Refused, "name"},
        {"service-02", "create: a name of spaces", named(QStringLiteral("   ")), O::Refused, "name"},
        {"service-03", "create: a name of 10,000 characters", named(longText()), O::Refused, "name"},
        {"service-04", "create: a name with a NUL character", named(withNul()), O::Refused, "name"},
        {"service-05", "create: a name with control characters", named(withControl()), O::Refused, "name"},
        {"service-06", "create: the name of a saved behaviour (other case)",
         named(QStringLiteral("mEdIcInE")), O::Refused, "already"},
        {"service-07", "create: a name that is an SQL fragment", named(sqlFragment()), O::Accepted, "",
         sqlFragment()},
        {"service-08", "create: a name with quotes", named(quotes()), O::Accepted, "", quotes()},
        {"service-09", "create: an Arabic name", named(arabic()), O::Accepted, "", arabic()},
        {"service-10", "create: a name with emoji and combining marks", named(emoji() + combining()),
         O::Accepted, "", emoji() + combining()},
        {"service-11", "diary: the time -1 ms", at(-1), O::Refused, "time"},
        {"service-12", "diary: the time 25:00", at(25 * kHour), O::Refused, "time"},
        {"service-13", "diary: the time 24:00", at(24 * kHour), O::Refused, "time"},
        {"service-14", "diary: midnight itself", at(0), O::Refused, "midnight"},
        {"service-15", "diary: no time", createWith([](TemplateSpec& t, Service&) { t.time.reset(); }),
         O::Refused, "time"},
        {"service-16", "diary: weekdays 0 and 8", createWith([](TemplateSpec& t, Service&) {
             t.weekdays = {0, 8};
         }),
         O::Refused, "day"},
        {"service-17", "diary: say it again after -1 minute",
         createWith([](TemplateSpec& t, Service&) { t.repeatAfter = -kMinute; }), O::Refused, "again"},
        {"service-18", "diary: say it again after 10 years",
         createWith([](TemplateSpec& t, Service&) { t.repeatAfter = 3650 * kDay; }), O::Refused, "again"},
        {"service-19", "diary: words of 10,000 characters", saying(longText()), O::Refused, "words"},
        {"service-20", "diary: words with a NUL character", saying(withNul()), O::Refused, "words"},
        {"service-21", "diary: words of spaces", saying(QStringLiteral(" \t ")), O::Refused, "words"},
        {"service-22", "diary: words with quotes ' \" “ ”", saying(quotes()), O::Accepted, "",
         QStringLiteral("Tea"), quotes()},
        {"service-23", "diary: words that are an SQL fragment", saying(sqlFragment()), O::Accepted, "",
         QStringLiteral("Tea"), sqlFragment()},
        {"service-24", "diary: Chinese words with spaces around",
         saying(QStringLiteral(" ") + chinese() + QStringLiteral("  ")), O::Accepted, "",
         QStringLiteral("Tea"), QStringLiteral(" ") + chinese() + QStringLiteral("  ")},
        {"service-25", "a say step of 10,000 characters", sayStep(longText()), O::Refused, "words"},
        {"service-26", "a say step with control characters", sayStep(withControl()), O::Refused, "words"},
        {"service-27", "\"for more than\" 0",
         [](Service& s, int&) { return status(s.service.create(s.held(0))); }, O::Refused, "how long"},
        {"service-28", "\"for more than\" -5 minutes",
         [](Service& s, int&) { return status(s.service.create(s.held(-5 * kMinute))); }, O::Refused,
         "how long"},
        {"service-29", "\"for more than\" 10 years",
         [](Service& s, int&) { return status(s.service.create(s.held(3650 * kDay))); }, O::Refused, "year"},
        {"service-30", "\"again every\" -1 minute",
         [](Service& s, int&) {
             TemplateSpec t = s.held(kMinute);
             t.every = -kMinute;
             return status(s.service.create(t));
         },
         O::Refused, "repeat"},
        {"service-31", "go to a place that is not in the house",
         createWith([](TemplateSpec& t, Service&) { t.actions << makeMoveTo(4242); }), O::Refused, "place"},
        {"service-32", "go to a place the robot cannot reach (a sofa seat)",
         createWith([](TemplateSpec& t, Service& s) {
             t.actions << makeMoveTo(s.placeId(QStringLiteral("Sofa Seat 0")));
         }),
         O::Refused, "Sofa Seat 0"},
        {"service-33", "run a skill that does not exist",
         createWith([](TemplateSpec& t, Service&) { t.actions << makeSkill(QStringLiteral("dance")); }),
         O::Refused, "dance"},
        {"service-34", "priority -1", createWith([](TemplateSpec& t, Service&) { t.priority = -1; }),
         O::Refused, "priority"},
        {"service-35", "priority 1001", createWith([](TemplateSpec& t, Service&) { t.priority = 1001; }),
         O::Refused, "priority"},
        {"service-36", "change a behaviour that does not exist",
         result([](Service& s) { return s.service.update(4242, Service::tea()); }), O::Refused,
         "no behaviour"},
        {"service-37", "rename a behaviour to another's name", result([](Service& s) -> Status {
             auto other = s.service.create(Service::tea(QStringLiteral("Lunch")));
             if (!other)
                 return fail(other.error());
             const QString before = dump(*s.fx.db, s.fx.store.get());
             Status st = s.service.update(*other, Service::tea(QStringLiteral("medicine")));
             if (dump(*s.fx.db, s.fx.store.get()) != before)
                 return fail(QStringLiteral("changed"));
             (void)s.service.remove(*other);
             return st;
         }),
         O::Refused, "already"},
        {"service-38", "forget a behaviour that does not exist",
         result([](Service& s) { return s.service.remove(4242); }), O::Refused, "no behaviour"},
        {"service-39", "switch off a behaviour that does not exist",
         result([](Service& s) { return s.service.setEnabled(4242, false); }), O::Refused, "no behaviour"},
        {"service-40", "answer a reminder that does not exist",
         result([](Service& s) { return s.service.acknowledge(4242); }), O::Refused, "no behaviour"},
        {"service-41", "priority 5000 for a generated behaviour", result([](Service& s) {
             return s.service.setPriority(s.service.generatedBehaviours(s.medicine)->first().id, 5000);
         }),
         O::Refused, "priority"},
        {"service-42", "priority of a behaviour that does not exist",
         result([](Service& s) { return s.service.setPriority(4242, 10); }), O::Refused, "no behaviour"},
        {"service-43", "a skill with no name", result([](Service& s) {
             return status(s.service.saveSkill(QString(), {makeSay(QStringLiteral("Hi"))}));
         }),
         O::Refused, "name"},
        {"service-44", "a skill named with 10,000 characters", result([](Service& s) {
             return status(s.service.saveSkill(longText(), {makeSay(QStringLiteral("Hi"))}));
         }),
         O::Refused, "name"},
        {"service-45", "a skill with no steps",
         result([](Service& s) { return status(s.service.saveSkill(QStringLiteral("greet"), {})); }),
         O::Refused, "step"},
        {"service-46", "a skill that runs itself", result([](Service& s) {
             return status(
                 s.service.saveSkill(QStringLiteral("greet"), {makeSkill(QStringLiteral("greet"))}));
         }),
         O::Refused, "itself"},
        {"service-47", "a skill named like a saved behaviour", result([](Service& s) {
             return status(s.service.saveSkill(QStringLiteral("Medicine"), {makeSay(QStringLiteral("Hi"))}));
         }),
         O::Refused, "Medicine"},
        {"service-48", "forget a skill that does not exist",
         result([](Service& s) { return s.service.removeSkill(QStringLiteral("dance")); }), O::Refused,
         "dance"},
        {"service-49", "a technical behaviour with a saved behaviour's name", result([](Service& s) {
             Behaviour b;
             b.name = QStringLiteral("Medicine");
             b.actions << makeSay(QStringLiteral("Hi"));
             return status(s.service.addBehaviour(b));
         }),
         O::Refused, "already"},
        {"service-50", "a technical behaviour named with a NUL character", result([](Service& s) {
             Behaviour b;
             b.name = withNul();
             b.actions << makeSay(QStringLiteral("Hi"));
             return status(s.service.addBehaviour(b));
         }),
         O::Refused, "name"},
        {"service-51", "a technical behaviour saying 10,000 characters", result([](Service& s) {
             Behaviour b;
             b.name = QStringLiteral("Chatter");
             b.actions << makeSay(longText());
             return status(s.service.addBehaviour(b));
         }),
         O::Refused, "words"},
        {"service-52", "\"remind until\" every 0",
         [](Service& s, int&) {
             TemplateSpec t;
             t.kind = TemplateSpec::Kind::RemindUntil;
             t.name = QStringLiteral("Drink");
             t.conditions << s.condition(R"({"kind":"time","after":"10:00"})");
             t.until << s.condition(R"({"kind":"sensor","sensor":"Fridge","value":"On"})");
             t.actions << makeSay(QStringLiteral("Please have a drink"));
             return status(s.service.create(t));
         },
         O::Refused, "how often"},
        {"service-53", "\"whenever\" with no event",
         [](Service& s, int&) {
             TemplateSpec t;
             t.kind = TemplateSpec::Kind::Whenever;
             t.name = QStringLiteral("Bell");
             t.actions << makeSay(QStringLiteral("Someone is at the door"));
             return status(s.service.create(t));
         },
         O::Refused, "event"},
    };
    return all;
}

void PrintTo(const ServiceCase& c, std::ostream* os)
{
    *os << c.id;
}

const bool registered = [] {
    for (const ServiceCase& c : cases())
        add({QString::fromLatin1(c.id), QStringLiteral("BehaviourService API"), QString::fromUtf8(c.input),
             c.outcome});
    return true;
}();

struct ServiceCatalogue : testing::TestWithParam<ServiceCase>
{
    Service s;
};

TEST_P(ServiceCatalogue, RefusedPlainlyOrStoredExactly)
{
    const ServiceCase& c = GetParam();
    ASSERT_TRUE(registered);
    ASSERT_GT(s.medicine, 0);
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
    auto u = s.service.userBehaviour(id);
    ASSERT_TRUE(u.ok()) << u.error().toStdString();
    EXPECT_EQ(u->name, c.name);
    EXPECT_EQ(u->spec.name, c.name);
    EXPECT_EQ(u->spec.text, c.words) << "read back exactly";
    bool named = false;
    const auto generated = s.service.generatedBehaviours(id);
    ASSERT_TRUE(generated.ok());
    for (const Behaviour& b : *generated)
        named = named || b.name == c.name;
    EXPECT_TRUE(named) << "the behaviour it generated has the name exactly";
}

INSTANTIATE_TEST_SUITE_P(Cases, ServiceCatalogue, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<ServiceCase>& i) {
                             return QString::fromLatin1(i.param.id).remove(QLatin1Char('-')).toStdString();
                         });

} // namespace
} // namespace ts::catalogue
