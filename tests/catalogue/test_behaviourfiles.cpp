// Catalogue: behaviour files (BehaviourService::importFile / importJson, docs/behaviour-format.md).
// An import is all or nothing: a refused file leaves every table as it was; what the robot says is
// stored exactly as written and read back the same.
#include "catalogue.h"
#include "core/behaviour/actionfactory.h"
#include "core/behaviour/behaviourservice.h"
#include "core/behaviour/behaviourstore.h"
#include "core/behaviour/houseindex.h"
#include "core/house/houseinstaller.h"
#include "support/testdb.h"
#include "support/testindex.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <functional>
#include <gtest/gtest.h>
#include <ostream>
#include <sys/stat.h>

namespace ts::catalogue {
namespace {

QJsonObject tea() // a diary reminder as a behaviours file holds it
{
    return {{"template", "diary"},
            {"name", "Tea"},
            {"time", "15:00"},
            {"text", "Time for tea"},
            {"actions", QJsonArray{QJsonObject{{"do", "skill"}, {"skill", "come to me"}}}}};
}

QByteArray file(const QJsonArray& users, const QJsonArray& skills = {}, const QJsonArray& technical = {})
{
    return QJsonDocument(QJsonObject{{"format", "teachshow-behaviours"},
                                     {"version", 1},
                                     {"user_behaviours", users},
                                     {"skills", skills},
                                     {"behaviours", technical}})
        .toJson();
}

std::function<QByteArray()> teaWith(const char* key, const QJsonValue& v)
{
    return [key, v] {
        QJsonObject o = tea();
        o.insert(QLatin1String(key), v);
        return file({o});
    };
}

QJsonObject whenever(const QJsonObject& trigger, const QJsonArray& actions)
{
    return {{"template", "whenever"}, {"name", "Doorbell"}, {"trigger", trigger}, {"actions", actions}};
}

QJsonObject sayStep(const QString& text)
{
    return {{"do", "say"}, {"text", text}};
}
QJsonObject microwaveOn()
{
    return {{"kind", "sensor"}, {"sensor", "Microwave"}, {"value", "On"}};
}

QJsonObject notNested(int depth)
{
    QJsonObject c = microwaveOn();
    for (int i = 0; i < depth; ++i)
        c = QJsonObject{{"kind", "not"}, {"condition", c}};
    return c;
}

QJsonObject durationWith(const QString& forText)
{
    return {{"template", "duration"},
            {"name", "Oven on long"},
            {"conditions", QJsonArray{microwaveOn()}},
            {"for", forText},
            {"actions", QJsonArray{sayStep(QStringLiteral("The microwave is still on"))}}};
}

enum class Input { Bytes, Folder, Missing, Device, Pipe };

/// A file of tests/data/bad-input (also in fuzz/corpus/behaviour).
std::function<QByteArray()> dataFile(const char* name)
{
    return [name] {
        QFile f(QStringLiteral(TEACHSHOW_TEST_DATA "/bad-input/") + QLatin1String(name));
        EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << name;
        return f.readAll();
    };
}

QString zeroWidthSpace()
{
    return QStringLiteral("Te") + QChar(0x200B) + QStringLiteral("a");
}
QString rightToLeftOverride()
{
    return QStringLiteral("Tea") + QChar(0x202E) + QStringLiteral("emit");
}
QString emojiFamily()
{
    return QString::fromUtf8(
        "Tea for \xF0\x9F\x91\xA8\xE2\x80\x8D\xF0\x9F\x91\xA9\xE2\x80\x8D\xF0\x9F\x91\xA7");
}

/// `n` skills, each running the next, written last first.
QByteArray skillChain(int n)
{
    QJsonArray skills;
    for (int i = n - 1; i >= 0; --i) {
        QJsonArray actions{QJsonObject{{"do", "say"}, {"text", "Hello"}}};
        if (i + 1 < n)
            actions.append(QJsonObject{{"do", "skill"}, {"skill", QStringLiteral("s%1").arg(i + 1)}});
        skills.append(QJsonObject{{"name", QStringLiteral("s%1").arg(i)}, {"actions", actions}});
    }
    return file({}, skills);
}

struct BehaviourCase
{
    const char* id;
    const char* input;
    std::function<QByteArray()> make;
    Outcome outcome;
    const char* mention = "";
    Input kind = Input::Bytes;
    QString said = {}; ///< accepted: the words the reminder must say, exactly
    QString name = QStringLiteral("Tea");
};

const std::vector<BehaviourCase>& cases()
{
    using O = Outcome;
    auto raw = [](const QByteArray& b) { return [b] { return b; }; };
    auto text = [](const QString& t) { return teaWith("text", t); };
    static const std::vector<BehaviourCase> all = {
        {"behaviour-01", "an empty file", raw({}), O::Refused, "empty"},
        {"behaviour-02", "plain text, not JSON", raw("remind me about tea"), O::Refused, "JSON"},
        {"behaviour-03", "a JSON list instead of an object", raw("[]"), O::Refused, "object"},
        {"behaviour-04", "lists nested 100,000 deep",
         [] { return QByteArray(100000, '[') + QByteArray(100000, ']'); }, O::Refused, "JSON"},
        {"behaviour-05", "NaN as a priority",
         raw(R"({"format":"teachshow-behaviours","version":1,"user_behaviours":[{"template":"diary","name":"Tea","priority":NaN}]})"),
         O::Refused, "JSON"},
        {"behaviour-06", "1e309 as a priority",
         raw(R"({"format":"teachshow-behaviours","version":1,"user_behaviours":[{"template":"diary","name":"Tea","priority":1e309}]})"),
         O::Refused, "JSON"},
        {"behaviour-07", "a priority written as text (\"high\")", teaWith("priority", QStringLiteral("high")),
         O::Refused, "priority"},
        {"behaviour-08", "a priority of 1e300", teaWith("priority", 1e300), O::Refused, "priority"},
        {"behaviour-09", "another kind of file (a house file)",
         raw(R"({"format":"teachshow-house","version":1})"), O::Refused, "format"},
        {"behaviour-10", "a newer version (2)", raw(R"({"format":"teachshow-behaviours","version":2})"),
         O::Refused, "version"},
        {"behaviour-11", "a sensor that is not in the house (\"Microwav\")",
         [] {
             return file({whenever({{"kind", "sensor"}, {"sensor", "Microwav"}, {"value", "On"}},
                                   {sayStep(QStringLiteral("Hi"))})});
         },
         O::Refused, "Microwav"},
        {"behaviour-12", "a place that is not in the house",
         [] {
             return file(
                 {whenever(microwaveOn(), {QJsonObject{{"do", "move_to"}, {"place", "Garden Shed"}}})});
         },
         O::Refused, "Garden Shed"},
        {"behaviour-13", "a place the robot cannot reach (a sofa seat)",
         [] {
             return file(
                 {whenever(microwaveOn(), {QJsonObject{{"do", "move_to"}, {"place", "Sofa Seat 0"}}})});
         },
         O::Refused, "Sofa Seat 0"},
        {"behaviour-14", "the name of a behaviour already saved (other case)",
         teaWith("name", QStringLiteral("MEDICINE")), O::Refused, "already"},
        {"behaviour-15", "two behaviours with the same name in one file",
         [] {
             return file({tea(), tea()});
         },
         O::Refused, "already"},
        {"behaviour-16", "an empty name", teaWith("name", QString()), O::Refused, "name"},
        {"behaviour-17", "a name of spaces only", teaWith("name", QStringLiteral("  \t ")), O::Refused,
         "name"},
        {"behaviour-18", "a name of 10,000 characters", teaWith("name", longText()), O::Refused, "name"},
        {"behaviour-19", "a name with a NUL character", teaWith("name", withNul()), O::Refused, "name"},
        {"behaviour-20", "a name with control characters", teaWith("name", withControl()), O::Refused,
         "name"},
        {"behaviour-21", "a Chinese name", teaWith("name", chinese()), O::Accepted, "", Input::Bytes,
         QStringLiteral("Time for tea"), chinese()},
        {"behaviour-22", "a name that is an SQL fragment", teaWith("name", sqlFragment()), O::Accepted, "",
         Input::Bytes, QStringLiteral("Time for tea"), sqlFragment()},
        {"behaviour-23", "the time 25:61", teaWith("time", QStringLiteral("25:61")), O::Refused, "time"},
        {"behaviour-24", "the time 24:00", teaWith("time", QStringLiteral("24:00")), O::Refused, "time"},
        {"behaviour-25", "the time -1:00", teaWith("time", QStringLiteral("-1:00")), O::Refused, "time"},
        {"behaviour-26", "the time \"noon\"", teaWith("time", QStringLiteral("noon")), O::Refused, "time"},
        {"behaviour-27", "the time as a number (15)", teaWith("time", 15), O::Refused, "time"},
        {"behaviour-28", "a weekday set with no day", teaWith("days", QJsonArray()), O::Refused, "days"},
        {"behaviour-29", "a weekday that does not exist (\"Funday\")",
         teaWith("days", QJsonArray{"Mon", "Funday"}), O::Refused, "Funday"},
        {"behaviour-30", "say it again after -5 minutes", teaWith("repeat_after", QStringLiteral("-5m")),
         O::Refused, "repeat_after"},
        {"behaviour-31", "say it again after -300000 ms (a number)", teaWith("repeat_after", -300000),
         O::Refused, "negative"},
        {"behaviour-32", "\"for more than\" 0 seconds",
         [] { return file({durationWith(QStringLiteral("0s"))}); }, O::Refused, "how long"},
        {"behaviour-33", "\"for more than\" 10 years",
         [] { return file({durationWith(QStringLiteral("3650d"))}); }, O::Refused, "for"},
        {"behaviour-34", "\"for more than\" 1e300 ms",
         [] {
             QJsonObject o = durationWith({});
             o.insert("for", 1e300);
             return file({o});
         },
         O::Refused, "for"},
        {"behaviour-35", "a wait of 10 years",
         [] {
             return file({whenever(microwaveOn(), {QJsonObject{{"do", "wait"}, {"for", "3650d"}}})});
         },
         O::Refused, "for"},
        {"behaviour-36", "words with quotes ' \" “ ”", text(quotes()), O::Accepted, "", Input::Bytes,
         quotes()},
        {"behaviour-37", "words that are an SQL fragment", text(sqlFragment()), O::Accepted, "", Input::Bytes,
         sqlFragment()},
        {"behaviour-38", "Chinese words", text(chinese()), O::Accepted, "", Input::Bytes, chinese()},
        {"behaviour-39", "Arabic (right-to-left) words", text(arabic()), O::Accepted, "", Input::Bytes,
         arabic()},
        {"behaviour-40", "words with emoji", text(emoji()), O::Accepted, "", Input::Bytes, emoji()},
        {"behaviour-41", "words with combining marks", text(combining()), O::Accepted, "", Input::Bytes,
         combining()},
        {"behaviour-42", "words with spaces around and doubled inside",
         text(QStringLiteral("  Time  for   tea ")), O::Accepted, "", Input::Bytes,
         QStringLiteral("  Time  for   tea ")},
        {"behaviour-43", "words of 10,000 characters", text(longText()), O::Refused, "words"},
        {"behaviour-44", "words with a NUL character", text(withNul()), O::Refused, "words"},
        {"behaviour-45", "words with control characters", text(withControl()), O::Refused, "words"},
        {"behaviour-46", "words of spaces only", text(QStringLiteral("   ")), O::Refused, "words"},
        {"behaviour-47", "a say step of 10,000 characters",
         [] { return file({whenever(microwaveOn(), {sayStep(longText())})}); }, O::Refused, "words"},
        {"behaviour-48", "conditions nested 500 deep",
         [] { return file({whenever(notNested(500), {sayStep(QStringLiteral("Hi"))})}); }, O::Refused,
         "nested"},
        {"behaviour-49", "a skill that runs itself",
         [] {
             return file(
                 {}, {QJsonObject{{"name", "loop"},
                                  {"actions", QJsonArray{QJsonObject{{"do", "skill"}, {"skill", "loop"}}}}}});
         },
         O::Refused, "loop"},
        {"behaviour-50", "a skill that does not exist",
         [] {
             return file({whenever(microwaveOn(), {QJsonObject{{"do", "skill"}, {"skill", "dance"}}})});
         },
         O::Refused, "dance"},
        {"behaviour-51", "a trigger that is a list",
         [] {
             QJsonObject o = whenever({}, {sayStep(QStringLiteral("Hi"))});
             o.insert("trigger", QJsonArray{microwaveOn()});
             return file({o});
         },
         O::Refused, "trigger"},
        {"behaviour-52", "an unknown template (\"sometimes\")",
         teaWith("template", QStringLiteral("sometimes")), O::Refused, "template"},
        {"behaviour-53", "a technical behaviour named like a saved one",
         [] {
             return file({}, {},
                         {QJsonObject{{"name", "Medicine"},
                                      {"conditions", QJsonArray{microwaveOn()}},
                                      {"actions", QJsonArray{sayStep(QStringLiteral("Hi"))}}}});
         },
         O::Refused, "Medicine"},
        {"behaviour-54", "a binary file (an image)", raw(QByteArray("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)),
         O::Refused, "JSON"},
        {"behaviour-55", "a folder instead of a file", raw({}), O::Refused, "folder", Input::Folder},
        {"behaviour-56", "a file that does not exist", raw({}), O::Refused, "does not exist", Input::Missing},
        {"behaviour-57", "say it again after 1500 (milliseconds, a number)",
         dataFile("repeat-after-1500.json"), O::Accepted, "", Input::Bytes, QStringLiteral("Time for tea")},
        {"behaviour-58", "say it again after \"1.5s\"", dataFile("repeat-after-1.5s.json"), O::Accepted, "",
         Input::Bytes, QStringLiteral("Time for tea")},
        {"behaviour-59", "say it again after \"1500ms\"", dataFile("repeat-after-1500ms.json"), O::Accepted,
         "", Input::Bytes, QStringLiteral("Time for tea")},
        {"behaviour-60", "\"again every\" 61500 (milliseconds)", dataFile("again-every-61500.json"),
         O::Accepted, "", Input::Bytes, QString()},
        {"behaviour-61", "\"remind until\" every \"0.5s\"", dataFile("remind-until-every-half-second.json"),
         O::Accepted, "", Input::Bytes, QString()},
        {"behaviour-62", "say it again after \"1.0005s\" (not whole milliseconds)",
         dataFile("repeat-after-fraction-of-a-millisecond.json"), O::Refused, "milliseconds"},
        {"behaviour-63", "\"again every\" 1500.5 (not whole milliseconds)",
         dataFile("again-every-1500.5.json"), O::Refused, "again_every"},
        {"behaviour-64", "a sensor value \"NaN\"", dataFile("sensor-value-NaN.json"), O::Refused, "NaN"},
        {"behaviour-65", "a sensor value \"nan\"", dataFile("sensor-value-nan.json"), O::Refused, "value"},
        {"behaviour-66", "a sensor value \"inf\"", dataFile("sensor-value-inf.json"), O::Refused, "inf"},
        {"behaviour-67", "a value of \"-inf\" to set", dataFile("set-value-minus-inf.json"), O::Refused,
         "value"},
        {"behaviour-68", "a name with a zero-width space", teaWith("name", zeroWidthSpace()), O::Refused,
         "invisible"},
        {"behaviour-69", "a name with a right-to-left override", teaWith("name", rightToLeftOverride()),
         O::Refused, "name"},
        {"behaviour-70", "words with a right-to-left override", text(rightToLeftOverride()), O::Refused,
         "words"},
        {"behaviour-71", "words with an emoji family (zero-width joiners)", text(emojiFamily()), O::Accepted,
         "", Input::Bytes, emojiFamily()},
        {"behaviour-72", "a device (a link to /dev/zero)", raw({}), O::Refused, "not a file", Input::Device},
        {"behaviour-73", "a named pipe with nobody writing", raw({}), O::Refused, "pipe", Input::Pipe},
        {"behaviour-74", "a chain of 2,001 skills", [] { return skillChain(2001); }, O::Refused, "deep"},
        {"behaviour-75", "a message to a carer with a zero-width space",
         [] {
             return file({}, {},
                         {QJsonObject{{"name", "Taps"},
                                      {"conditions", QJsonArray{microwaveOn()}},
                                      {"actions", QJsonArray{QJsonObject{{"do", "tell_carer"},
                                                                         {"contact", "Anna"},
                                                                         {"message", zeroWidthSpace()}}}}}});
         },
         O::Refused, "message"},
        {"behaviour-76", "a face the robot's screen cannot show",
         [] {
             return file(
                 {}, {},
                 {QJsonObject{{"name", "Face"},
                              {"conditions", QJsonArray{microwaveOn()}},
                              {"actions", QJsonArray{QJsonObject{{"do", "face"}, {"face", "angry"}}}}}});
         },
         O::Refused, "face"},
        {"behaviour-77", "a choice on the screen with no words",
         [] {
             return file(
                 {}, {},
                 {QJsonObject{{"name", "Offer"},
                              {"conditions", QJsonArray{microwaveOn()}},
                              {"actions", QJsonArray{QJsonObject{{"do", "offer"}, {"sensor", "TV"}}}}}});
         },
         O::Refused, "no words"},
        {"behaviour-78", "a choice on the screen whose show is a word",
         [] {
             return file(
                 {}, {},
                 {QJsonObject{
                     {"name", "Offer"},
                     {"conditions", QJsonArray{microwaveOn()}},
                     {"actions", QJsonArray{QJsonObject{
                                     {"do", "offer"}, {"text", "Tea"}, {"sensor", "TV"}, {"show", "no"}}}}}});
         },
         O::Refused, "show"},
        {"behaviour-79", "a choice on the screen with a zero-width space",
         [] {
             return file({}, {},
                         {QJsonObject{{"name", "Offer"},
                                      {"conditions", QJsonArray{microwaveOn()}},
                                      {"actions", QJsonArray{QJsonObject{{"do", "offer"},
                                                                         {"text", zeroWidthSpace()},
                                                                         {"sensor", "TV"}}}}}});
         },
         O::Refused, "text"},
        // Fetch and carry through the planner (issue 15, docs/planning.md).
        {"behaviour-plan-01", "bring an object the house does not have (\"teapot\")",
         [] {
             return file({whenever(microwaveOn(), {QJsonObject{{"do", "bring"}, {"object", "teapot"}}})});
         },
         O::Refused, "teapot"},
        {"behaviour-plan-02", "bring with no object",
         [] {
             return file({whenever(microwaveOn(), {QJsonObject{{"do", "bring"}}})});
         },
         O::Refused, "object"},
        {"behaviour-plan-03", "take the cup to a seat the robot cannot drive to",
         [] {
             return file({whenever(
                 microwaveOn(), {QJsonObject{{"do", "take"}, {"object", "cup"}, {"place", "Sofa Seat 0"}}})});
         },
         O::Refused, "Sofa Seat 0"},
        {"behaviour-plan-04", "clear a table without saying where things go",
         [] {
             return file(
                 {whenever(microwaveOn(), {QJsonObject{{"do", "clear"}, {"place", "Dining Room Table"}}})});
         },
         O::Refused, ".to"},
    };
    return all;
}

void PrintTo(const BehaviourCase& c, std::ostream* os)
{
    *os << c.id;
}

const bool registered = [] {
    for (const BehaviourCase& c : cases())
        add({QString::fromLatin1(c.id), QStringLiteral("behaviour file"), QString::fromUtf8(c.input),
             c.outcome});
    return true;
}();

struct BehaviourFileCatalogue : testing::TestWithParam<BehaviourCase>
{
    BehaviourFileCatalogue()
        : indexOpened(ts::test::openIndex(*fx.db, *fx.store)), index(*indexOpened),
          service(*fx.db, *fx.store, index)
    {
        EXPECT_TRUE(service.ensureBuiltInSkills().ok());
        TemplateSpec s;
        s.kind = TemplateSpec::Kind::Diary;
        s.name = QStringLiteral("Medicine");
        s.time = 17 * kHour;
        s.text = QStringLiteral("It's time for your medicine");
        s.actions << makeSkill(QStringLiteral("come to me"));
        auto id = service.create(s);
        EXPECT_TRUE(id.ok()) << id.error().toStdString();
    }
    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    std::unique_ptr<HouseIndex> indexOpened;
    HouseIndex& index;
    BehaviourService service;
    QTemporaryDir dir;
};

TEST_P(BehaviourFileCatalogue, RefusedPlainlyOrStoredExactly)
{
    const BehaviourCase& c = GetParam();
    ASSERT_TRUE(registered);
    const QString before = dump(*fx.db, fx.store.get());
    const QString path = dir.filePath(QStringLiteral("mine.json"));
    if (c.kind == Input::Folder)
        ASSERT_TRUE(QDir(dir.path()).mkdir(QStringLiteral("mine.json")));
    else if (c.kind == Input::Device)
        ASSERT_TRUE(QFile::link(QStringLiteral("/dev/zero"), path));
    else if (c.kind == Input::Pipe)
        ASSERT_EQ(mkfifo(QFile::encodeName(path).constData(), 0600), 0);
    else if (c.kind == Input::Bytes) {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(c.make());
    }
    auto n = service.importFile(path);
    if (c.outcome == Outcome::Refused) {
        ASSERT_FALSE(n.ok()) << c.id << " was accepted";
        EXPECT_EQ(messageProblem(n.error(), QString::fromUtf8(c.mention)), QString())
            << n.error().toStdString();
        EXPECT_TRUE(n.error().contains(QStringLiteral("mine.json")))
            << "names the file: " << n.error().toStdString();
        EXPECT_EQ(dump(*fx.db, fx.store.get()), before) << c.id << " changed what was saved";
        return;
    }
    ASSERT_TRUE(n.ok()) << n.error().toStdString();
    auto users = service.userBehaviours();
    ASSERT_TRUE(users.ok());
    ASSERT_EQ(users->size(), 2);
    const UserBehaviour& u = users->at(1);
    EXPECT_EQ(u.name, c.name);
    if (!c.said.isNull()) {
        EXPECT_EQ(u.spec.text, c.said) << "read back exactly";
    }
    // And the file it exports says the same words again.
    auto out = service.exportJson();
    ASSERT_TRUE(out.ok());
    const QJsonObject again =
        QJsonDocument::fromJson(*out).object().value("user_behaviours").toArray().at(1).toObject();
    if (!c.said.isNull()) {
        EXPECT_EQ(again.value("text").toString(), c.said);
    }
    EXPECT_EQ(again.value("name").toString(), c.name);
}

/// A home in a database file, opened as the program opens it at a start.
struct FileHome
{
    explicit FileHome(const QString& path, bool install)
        : db(std::move(Database::open(path)).value()), clock(Clock::stepped(test::at("2026-12-14 08:00"))),
          storeOpened(ts::test::openStore(*db, clock)), store(*storeOpened),
          indexOpened(ts::test::openIndex(*db, store)), index(*indexOpened), service(*db, store, index)
    {
        if (install) {
            EXPECT_TRUE(houseinstaller::install(*db, store, test::robotHouse()).ok());
            EXPECT_TRUE(index.refresh().ok());
            EXPECT_TRUE(service.ensureBuiltInSkills().ok());
        }
    }
    QByteArray exported()
    {
        auto out = service.exportJson();
        EXPECT_TRUE(out.ok()) << out.error().toStdString();
        return out.ok() ? *out : QByteArray();
    }
    std::unique_ptr<Database> db;
    Clock clock;
    std::unique_ptr<SensorStore> storeOpened;
    SensorStore& store;
    std::unique_ptr<HouseIndex> indexOpened;
    HouseIndex& index;
    BehaviourService service;
};

// What is accepted is kept: after a restart every behaviour reads back (none becomes unavailable),
// the export is byte for byte the one before the restart, the sentences shown are the same, and the
// exported file imports into another home and exports the same again.
TEST_P(BehaviourFileCatalogue, AcceptedReloadsByteForByteAfterARestart)
{
    const BehaviourCase& c = GetParam();
    if (c.outcome != Outcome::Accepted)
        GTEST_SKIP() << "refused";
    const QString dbPath = dir.filePath(QStringLiteral("home.db"));
    QByteArray before;
    QStringList shown;
    {
        FileHome home(dbPath, true);
        auto n = home.service.importJson(c.make(), QStringLiteral("mine.json"));
        ASSERT_TRUE(n.ok()) << n.error().toStdString();
        before = home.exported();
        const QString out = dir.filePath(QStringLiteral("exported.json"));
        ASSERT_TRUE(home.service.exportFile(out).ok());
        QFile written(out);
        ASSERT_TRUE(written.open(QIODevice::ReadOnly));
        EXPECT_EQ(written.readAll(), before) << "exportFile writes the export";
        auto users = home.service.userBehaviours();
        ASSERT_TRUE(users.ok());
        for (const UserBehaviour& u : *users)
            shown << home.service.render(u.spec);
    }
    FileHome again(dbPath, false);
    QList<UnavailableBehaviour> unavailable;
    ASSERT_TRUE(BehaviourStore(*again.db, again.index).loadAll(&unavailable).ok());
    EXPECT_TRUE(unavailable.isEmpty()) << unavailable.value(0).reason.toStdString();
    EXPECT_EQ(again.exported(), before);
    auto users = again.service.userBehaviours();
    ASSERT_TRUE(users.ok());
    QStringList shownAgain;
    for (const UserBehaviour& u : *users)
        shownAgain << again.service.render(u.spec);
    EXPECT_EQ(shownAgain, shown);
    FileHome other(dir.filePath(QStringLiteral("other.db")), true);
    auto n = other.service.importJson(before, QStringLiteral("exported.json"));
    ASSERT_TRUE(n.ok()) << n.error().toStdString();
    EXPECT_EQ(other.exported(), before);
}

INSTANTIATE_TEST_SUITE_P(Cases, BehaviourFileCatalogue, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<BehaviourCase>& i) {
                             return QString::fromLatin1(i.param.id).remove(QLatin1Char('-')).toStdString();
                         });

} // namespace
} // namespace ts::catalogue
