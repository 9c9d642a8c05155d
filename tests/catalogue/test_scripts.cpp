// Catalogue: scenario scripts (core/scenario/script, docs/script-format.md). Reading a script never
// writes to the database; a refusal names the file and the event, and no event of it runs.
#include "catalogue.h"
#include "core/scenario/script.h"
#include "support/testdb.h"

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

QByteArray scriptOf(const QJsonArray& events)
{
    return QJsonDocument(QJsonObject{{"format", "teachshow-script"}, {"version", 1}, {"events", events}})
        .toJson();
}

/// One event "at 08:05 set the Microwave On" with `key` set to `value`.
std::function<QByteArray()> eventWith(const char* key, const QJsonValue& value)
{
    return [key, value] {
        QJsonObject e{{"at", "08:05"}, {"do", "set"}, {"sensor", "Microwave"}, {"value", "On"}};
        e.insert(QLatin1String(key), value);
        return scriptOf({e});
    };
}

std::function<QByteArray()> walkTo(const QJsonValue& place)
{
    return [place] { return scriptOf({QJsonObject{{"at", "08:05"}, {"do", "walk"}, {"place", place}}}); };
}

enum class Input { Bytes, Folder, Missing, Device, Pipe };

struct ScriptCase
{
    const char* id;
    const char* input;
    std::function<QByteArray()> make;
    Outcome outcome;
    const char* mention = "";
    Input kind = Input::Bytes;
};

const std::vector<ScriptCase>& cases()
{
    using O = Outcome;
    auto raw = [](const QByteArray& b) { return [b] { return b; }; };
    static const std::vector<ScriptCase> all = {
        {"script-01", "an empty file", raw({}), O::Refused, "empty"},
        {"script-02", "plain text, not JSON", raw("at eight the kettle goes on"), O::Refused, "JSON"},
        {"script-03", "a JSON list instead of an object", raw("[]"), O::Refused, "object"},
        {"script-04", "lists nested 100,000 deep",
         [] { return QByteArray(100000, '[') + QByteArray(100000, ']'); }, O::Refused, "JSON"},
        {"script-05", "NaN as a day",
         raw(R"({"format":"teachshow-script","version":1,"events":[{"at":"08:00","day":NaN,"do":"stand"}]})"),
         O::Refused, "JSON"},
        {"script-06", "1e309 as a day",
         raw(R"({"format":"teachshow-script","version":1,"events":[{"at":"08:00","day":1e309,"do":"stand"}]})"),
         O::Refused, "JSON"},
        {"script-07", "1e300 as a day", eventWith("day", 1e300), O::Refused, "events[0].day"},
        {"script-08", "day -1", eventWith("day", -1), O::Refused, "events[0].day"},
        {"script-09", "the time 25:61", eventWith("at", QStringLiteral("25:61")), O::Refused, "events[0].at"},
        {"script-10", "the time 24:00", eventWith("at", QStringLiteral("24:00")), O::Refused, "events[0].at"},
        {"script-11", "the time -1:00", eventWith("at", QStringLiteral("-1:00")), O::Refused, "events[0].at"},
        {"script-12", "the time \"noon\"", eventWith("at", QStringLiteral("noon")), O::Refused,
         "events[0].at"},
        {"script-13", "no time", eventWith("at", QJsonValue()), O::Refused, "events[0].at"},
        {"script-14", "a time of 10,000 characters", eventWith("at", longText()), O::Refused, "events[0].at"},
        {"script-15", "a sensor that is not in the house (\"Microwav\")",
         eventWith("sensor", QStringLiteral("Microwav")), O::Refused, "Microwav"},
        {"script-16", "a sensor name of 10,000 characters", eventWith("sensor", longText()), O::Refused,
         "events[0].sensor"},
        {"script-17", "a sensor name with a NUL character", eventWith("sensor", withNul()), O::Refused,
         "events[0].sensor"},
        {"script-18", "a Chinese sensor name that is not in the house", eventWith("sensor", chinese()),
         O::Refused, "events[0].sensor"},
        {"script-19", "a place that is not in the house", walkTo(QStringLiteral("Garden Shed")), O::Refused,
         "Garden Shed"},
        {"script-20", "a place id that is not in the house (4242)", walkTo(4242), O::Refused, "4242"},
        {"script-21", "a weekday set with no day", eventWith("days", QJsonArray()), O::Refused,
         "events[0].days"},
        {"script-22", "a weekday that does not exist (\"Funday\")", eventWith("days", QJsonArray{"Funday"}),
         O::Refused, "Funday"},
        {"script-23", "something a script cannot do (\"dance\")", eventWith("do", QStringLiteral("dance")),
         O::Refused, "events[0].do"},
        {"script-24", "an action of 10,000 characters", eventWith("do", longText()), O::Refused,
         "events[0].do"},
        {"script-25", "a value the sensor does not have (\"Maybe\")",
         eventWith("value", QStringLiteral("Maybe")), O::Refused, "events[0].value"},
        {"script-26", "walking to a point outside every room",
         [] {
             return scriptOf(
                 {QJsonObject{{"at", "08:05"}, {"do", "walk"}, {"to", QJsonArray{500.0, 500.0}}}});
         },
         O::Refused, "events[0].to"},
        {"script-27", "walking to a point given as text",
         [] {
             return scriptOf({QJsonObject{{"at", "08:05"}, {"do", "walk"}, {"to", QJsonArray{"a", "b"}}}});
         },
         O::Refused, "events[0].to"},
        {"script-28", "a tray that is \"half\" full",
         [] {
             return scriptOf({QJsonObject{{"at", "08:05"}, {"do", "tray"}, {"value", "half"}}});
         },
         O::Refused, "events[0].value"},
        {"script-29", "another kind of file (a house file)",
         raw(R"({"format":"teachshow-house","version":1,"events":[]})"), O::Refused, "format"},
        {"script-30", "a newer version (2)", raw(R"({"format":"teachshow-script","version":2,"events":[]})"),
         O::Refused, "version"},
        {"script-31", "events that are not a list",
         raw(R"({"format":"teachshow-script","version":1,"events":{"at":"08:00"}})"), O::Refused, "events"},
        {"script-32", "a sensor named in capitals (\"MICROWAVE\")",
         eventWith("sensor", QStringLiteral("MICROWAVE")), O::Accepted},
        {"script-33", "a binary file (an image)", raw(QByteArray("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)),
         O::Refused, "JSON"},
        {"script-34", "a folder instead of a file", raw({}), O::Refused, "folder", Input::Folder},
        {"script-35", "a file that does not exist", raw({}), O::Refused, "does not exist", Input::Missing},
        {"script-36", "a device (a link to /dev/zero)", raw({}), O::Refused, "not a file", Input::Device},
        {"script-37", "a named pipe with nobody writing", raw({}), O::Refused, "pipe", Input::Pipe},
        // The person's hands on the house's objects (issue 15).
        {"script-objects-01", "picking up an object the house does not have",
         [] {
             return scriptOf({QJsonObject{{"at", "08:05"}, {"do", "pick_up"}, {"object", "teapot"}}});
         },
         O::Refused, "events[0].object"},
        {"script-objects-02", "putting the cup down at a place that is not in the house",
         [] {
             return scriptOf({QJsonObject{
                 {"at", "08:05"}, {"do", "put_down"}, {"object", "cup"}, {"place", "Garden Shed"}}});
         },
         O::Refused, "events[0].place"},
        {"script-objects-03", "putting the cup down nowhere",
         [] {
             return scriptOf({QJsonObject{{"at", "08:05"}, {"do", "put_down"}, {"object", "cup"}}});
         },
         O::Refused, "events[0].place"},
    };
    return all;
}

void PrintTo(const ScriptCase& c, std::ostream* os)
{
    *os << c.id;
}

const bool registered = [] {
    for (const ScriptCase& c : cases())
        add({QString::fromLatin1(c.id), QStringLiteral("scenario script"), QString::fromUtf8(c.input),
             c.outcome});
    return true;
}();

struct ScriptCatalogue : testing::TestWithParam<ScriptCase>
{
    HouseModel house = test::robotHouse();
    QTemporaryDir dir;
};

TEST_P(ScriptCatalogue, RefusedPlainlyOrRead)
{
    const ScriptCase& c = GetParam();
    ASSERT_TRUE(registered);
    const QString path = dir.filePath(QStringLiteral("day.json"));
    if (c.kind == Input::Folder)
        ASSERT_TRUE(QDir(dir.path()).mkdir(QStringLiteral("day.json")));
    else if (c.kind == Input::Device)
        ASSERT_TRUE(QFile::link(QStringLiteral("/dev/zero"), path));
    else if (c.kind == Input::Pipe)
        ASSERT_EQ(mkfifo(QFile::encodeName(path).constData(), 0600), 0);
    else if (c.kind == Input::Bytes) {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(c.make());
    }
    auto s = script::load(path, house);
    if (c.outcome == Outcome::Refused) {
        ASSERT_FALSE(s.ok()) << c.id << " was accepted";
        EXPECT_EQ(messageProblem(s.error(), QString::fromUtf8(c.mention)), QString())
            << s.error().toStdString();
        EXPECT_TRUE(s.error().contains(QStringLiteral("day.json")))
            << "names the file: " << s.error().toStdString();
    } else {
        ASSERT_TRUE(s.ok()) << s.error().toStdString();
        ASSERT_EQ(s->entries.size(), 1);
        EXPECT_GT(s->entries.first().event.sensorId, 0);
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, ScriptCatalogue, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<ScriptCase>& i) {
                             return QString::fromLatin1(i.param.id).remove(QLatin1Char('-')).toStdString();
                         });

} // namespace
} // namespace ts::catalogue
