// Catalogue: house files (core/house/housefile, houseinstaller). A refused file leaves every table and
// every sensor in memory as they were; an accepted odd name is stored and read back byte for byte.
#include "catalogue.h"
#include "core/house/housefile.h"
#include "core/house/houseinstaller.h"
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

namespace ts::catalogue {
namespace {

QJsonObject robotHouseJson()
{
    QFile f(housefile::builtInPath());
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    return QJsonDocument::fromJson(f.readAll()).object();
}

QByteArray bytes(const QJsonObject& o)
{
    return QJsonDocument(o).toJson();
}

/// The robot house with one change made to it.
QByteArray houseWith(const std::function<void(QJsonObject&)>& change)
{
    QJsonObject o = robotHouseJson();
    change(o);
    return bytes(o);
}

/// The robot house with field `key` of entry `i` of list `list` set to `value`.
QByteArray houseWithField(const char* list, int i, const char* key, const QJsonValue& value)
{
    return houseWith([&](QJsonObject& o) {
        QJsonArray a = o.value(QLatin1String(list)).toArray();
        QJsonObject item = a.at(i).toObject();
        item.insert(QLatin1String(key), value);
        a.replace(i, item);
        o.insert(QLatin1String(list), a);
    });
}

QByteArray nested(int depth)
{
    return QByteArray(depth, '[') + QByteArray(depth, ']');
}

enum class Input { Bytes, Folder, Missing, Device };

struct HouseCase
{
    const char* id;
    const char* input;
    std::function<QByteArray()> make;
    Outcome outcome;
    const char* mention = "";
    Input kind = Input::Bytes;
    QString storedName = {}; ///< accepted: the house name as it must be stored
};

const std::vector<HouseCase>& cases()
{
    using O = Outcome;
    auto name = [](const QString& n) {
        return [n] { return houseWith([&](QJsonObject& o) { o.insert(QLatin1String("name"), n); }); };
    };
    auto raw = [](const QByteArray& b) { return [b] { return b; }; };
    static const std::vector<HouseCase> all = {
        {"house-01", "an empty file", raw({}), O::Refused, "empty"},
        {"house-02", "only spaces and new lines", raw("  \n\t \n"), O::Refused, "empty"},
        {"house-03", "plain text, not JSON", raw("my house has four rooms"), O::Refused, "JSON"},
        {"house-04", "a JSON list instead of an object", raw("[1, 2, 3]"), O::Refused, "object"},
        {"house-05", "lists nested 100,000 deep", [] { return nested(100000); }, O::Refused, "JSON"},
        {"house-06", "NaN as a coordinate",
         [] {
             return QByteArray("{\"format\":\"teachshow-house\",\"version\":1,\"name\":\"N\",\"rooms\":[{"
                               "\"id\":1,\"name\":\"R\",\"polygon\":[[0,0],[NaN,0],[1,1]]}]}");
         },
         O::Refused, "JSON"},
        {"house-07", "1e309 as a coordinate",
         [] {
             return QByteArray(
                 R"({"format":"teachshow-house","version":1,"name":"N","rooms":[{"id":1,"name":"R","polygon":[[0,0],[1e309,0],[1,1]]}]})");
         },
         O::Refused, "JSON"},
        {"house-08", "1e300 as a place's x", [] { return houseWithField("places", 0, "x", 1e300); },
         O::Refused, "places[0].x"},
        {"house-09", "a house name of 10,000 characters", name(longText()), O::Refused, "name"},
        {"house-10", "an empty house name", name(QString()), O::Refused, "name"},
        {"house-11", "a house name of spaces only", name(QStringLiteral("   ")), O::Refused, "name"},
        {"house-12", "a house name with a NUL character", name(withNul()), O::Refused, "name"},
        {"house-13", "a house name with control characters", name(withControl()), O::Refused, "name"},
        {"house-14", "a Chinese house name", name(chinese()), O::Accepted, "", Input::Bytes, chinese()},
        {"house-15", "an Arabic (right-to-left) house name", name(arabic()), O::Accepted, "", Input::Bytes,
         arabic()},
        {"house-16", "a house name with emoji", name(emoji()), O::Accepted, "", Input::Bytes, emoji()},
        {"house-17", "a house name with combining marks", name(combining()), O::Accepted, "", Input::Bytes,
         combining()},
        {"house-18", "a house name with quotes ' \" “ ”", name(quotes()), O::Accepted, "", Input::Bytes,
         quotes()},
        {"house-19", "a house name that is an SQL fragment", name(sqlFragment()), O::Accepted, "",
         Input::Bytes, sqlFragment()},
        {"house-20", "a sensor named with an SQL fragment",
         [] { return houseWithField("sensors", 0, "name", sqlFragment()); }, O::Accepted, "", Input::Bytes,
         QStringLiteral("UH Robot House")},
        {"house-21", "two sensors with the same name (different case)",
         [] { return houseWithField("sensors", 1, "name", QStringLiteral("WATER PIPE SINK HOT")); },
         O::Refused, "sensors[1].name"},
        {"house-22", "two places with the same name",
         [] { return houseWithField("places", 1, "name", QStringLiteral("kitchen entrance")); }, O::Refused,
         "places[1].name"},
        {"house-23", "an unknown sensor type",
         [] { return houseWithField("sensors", 0, "type", QStringLiteral("lamp")); }, O::Refused,
         "sensors[0].type"},
        {"house-24", "a sensor in a room that does not exist",
         [] { return houseWithField("sensors", 0, "room", 999); }, O::Refused, "sensors[0].room"},
        {"house-25", "a place in a room that does not exist",
         [] { return houseWithField("places", 0, "in", 999); }, O::Refused, "places[0].in"},
        {"house-26", "a room id used twice",
         [] {
             return houseWithField("rooms", 1, "id",
                                   robotHouseJson()
                                       .value(QLatin1String("rooms"))
                                       .toArray()
                                       .at(0)
                                       .toObject()
                                       .value(QLatin1String("id")));
         },
         O::Refused, "rooms[1].id"},
        {"house-27", "the robot starts at a place that does not exist",
         [] {
             return houseWith([](QJsonObject& o) {
                 QJsonObject r = o.value(QLatin1String("robot")).toObject();
                 r.insert(QLatin1String("start"), 4242);
                 o.insert(QLatin1String("robot"), r);
             });
         },
         O::Refused, "robot.start"},
        {"house-28", "the robot starts where it may not stand (a sofa seat)",
         [] {
             return houseWith([](QJsonObject& o) {
                 int seat = 0;
                 for (const QJsonValue& p : o.value(QLatin1String("places")).toArray())
                     if (p.toObject().value(QLatin1String("name")).toString() == QLatin1String("Sofa Seat 0"))
                         seat = p.toObject().value(QLatin1String("id")).toInt();
                 QJsonObject r = o.value(QLatin1String("robot")).toObject();
                 r.insert(QLatin1String("start"), seat);
                 o.insert(QLatin1String("robot"), r);
             });
         },
         O::Refused, "robot.start"},
        {"house-29", "the person starts outside every room",
         [] {
             return houseWith([](QJsonObject& o) {
                 QJsonObject p = o.value(QLatin1String("person")).toObject();
                 p.insert(QLatin1String("start"), QJsonArray{500.0, 500.0});
                 o.insert(QLatin1String("person"), p);
             });
         },
         O::Refused, "person.start"},
        {"house-30", "a newer version (2)",
         [] { return houseWith([](QJsonObject& o) { o.insert(QLatin1String("version"), 2); }); }, O::Refused,
         "version"},
        {"house-31", "another kind of file (format \"teachshow-script\")",
         [] {
             return houseWith([](QJsonObject& o) {
                 o.insert(QLatin1String("format"), QStringLiteral("teachshow-script"));
             });
         },
         O::Refused, "format"},
        {"house-32", "no rooms at all",
         [] { return houseWith([](QJsonObject& o) { o.insert(QLatin1String("rooms"), QJsonArray()); }); },
         O::Refused, "rooms"},
        {"house-33", "a sensor with a semantic id (500)",
         [] { return houseWithField("sensors", 0, "id", 500); }, O::Refused, "sensors[0].id"},
        {"house-34", "a door whose sensor does not exist",
         [] { return houseWithField("doors", 0, "sensor", 98); }, O::Refused, "doors[0].sensor"},
        {"house-35", "a room with two corners",
         [] {
             return houseWithField("rooms", 0, "polygon", QJsonArray{QJsonArray{0, 0}, QJsonArray{1, 1}});
         },
         O::Refused, "rooms[0].polygon"},
        {"house-36", "a binary file (an image)",
         raw(QByteArray("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x10", 24)), O::Refused, "JSON"},
        {"house-37", "a folder instead of a file", raw({}), O::Refused, "folder", Input::Folder},
        {"house-38", "a file that does not exist", raw({}), O::Refused, "does not exist", Input::Missing},
        {"house-39", "a file of 17 MB", [] { return QByteArray(17 * 1024 * 1024, ' '); }, O::Refused,
         "larger than"},
        {"house-40", "a sensor's id as text (\"one\")",
         [] { return houseWithField("sensors", 0, "id", QStringLiteral("one")); }, O::Refused,
         "sensors[0].id"},
        {"house-41", "a house 2,000 m across (walls at -1000 m and 1000 m)",
         [] {
             return houseWith([](QJsonObject& o) {
                 QJsonArray walls = o.value(QLatin1String("walls")).toArray();
                 walls.append(QJsonObject{
                     {"from", QJsonArray{-1000, -1000}}, {"to", QJsonArray{1000, 1000}}, {"thickness", 0.1}});
                 o.insert(QLatin1String("walls"), walls);
             });
         },
         O::Refused, "100 m"},
        {"house-42", "a house name with a zero-width space",
         name(QStringLiteral("UH Robot") + QChar(0x200B) + QStringLiteral(" House")), O::Refused,
         "invisible"},
        {"house-43", "a sensor name with a right-to-left override",
         [] { return houseWithField("sensors", 0, "name", QStringLiteral("Kettle") + QChar(0x202E)); },
         O::Refused, "sensors[0].name"},
        {"house-44", "a device (a link to /dev/zero)", raw({}), O::Refused, "not a file", Input::Device},
        // The real home's mapping of a sensor to an MQTT topic (docs/mqtt.md).
        {"house-mqtt-01", "a sensor's mqtt given as text, not an object",
         [] { return houseWithField("sensors", 0, "mqtt", QStringLiteral("zigbee2mqtt/tap")); }, O::Refused,
         "sensors[0].mqtt"},
        {"house-mqtt-02", "a sensor's MQTT topic with a # wildcard",
         [] {
             return houseWithField("sensors", 0, "mqtt", QJsonObject{{"topic", "zigbee2mqtt/#"}});
         },
         O::Refused, "sensors[0].mqtt.topic"},
        {"house-mqtt-03", "a sensor's MQTT topic of 10,000 characters",
         [] {
             return houseWithField("sensors", 0, "mqtt",
                                   QJsonObject{{"topic", QString(10000, QLatin1Char('t'))}});
         },
         O::Refused, "sensors[0].mqtt.topic"},
        {"house-mqtt-04", "a sensor's MQTT topic holding a NUL",
         [] {
             return houseWithField(
                 "sensors", 0, "mqtt",
                 QJsonObject{{"topic", QStringLiteral("tap") + QChar(0) + QStringLiteral("x")}});
         },
         O::Refused, "sensors[0].mqtt.topic"},
        {"house-mqtt-05", "a threshold as text (\"lots\")",
         [] {
             return houseWithField("sensors", 0, "mqtt", QJsonObject{{"topic", "plug"}, {"above", "lots"}});
         },
         O::Refused, "sensors[0].mqtt.above"},
        // The movable objects (issue 15, docs/house-format.md).
        {"house-objects-01", "objects given as one object, not a list",
         [] { return houseWith([](QJsonObject& o) {
                  o.insert("objects", QJsonObject{{"id", 120}});
              }); },
         O::Refused, "objects"},
        {"house-objects-02", "an object at a place that is not in the house",
         [] { return houseWithField("objects", 0, "place", QStringLiteral("Garden Shed")); }, O::Refused,
         "objects[0].place"},
        {"house-objects-03", "an object with the id of a house sensor (54)",
         [] { return houseWithField("objects", 0, "id", 54); }, O::Refused, "objects[0].id"},
        {"house-objects-04", "an object named like a sensor (\"Microwave\")",
         [] { return houseWithField("objects", 0, "name", QStringLiteral("Microwave")); }, O::Refused,
         "objects[0].name"},
        {"house-objects-05", "an object with a zero-width space in its name",
         [] {
             return houseWithField("objects", 0, "name",
                                   QStringLiteral("cu") + QChar(0x200B) + QStringLiteral("p"));
         },
         O::Refused, "objects[0].name"},
        {"house-objects-06", "graspable given as \"yes\"",
         [] { return houseWithField("objects", 0, "graspable", QStringLiteral("yes")); }, O::Refused,
         "objects[0].graspable"},
        {"house-mqtt-06", "1,000 payload words for on",
         [] {
             QJsonArray words;
             for (int i = 0; i < 1000; ++i)
                 words.append(QString::number(i));
             return houseWithField("sensors", 0, "mqtt", QJsonObject{{"topic", "plug"}, {"on", words}});
         },
         O::Refused, "sensors[0].mqtt.on"},
        // The names a carer sees ("label", per language) and the picture drawn ("looks"),
        // docs/house-format.md.
        {"house-label-01", "a room's French label of spaces only",
         [] {
             return houseWithField("rooms", 2, "label", QJsonObject{{"fr", "   "}});
         },
         O::Refused, "rooms[2].label.fr"},
        {"house-label-02", "a label for the language \"french\" (not a code)",
         [] {
             return houseWithField("sensors", 0, "label", QJsonObject{{"french", "Évier"}});
         },
         O::Refused, "sensors[0].label"},
        {"house-label-03", "a label with a right-to-left override",
         [] { return houseWithField("sensors", 0, "label", QStringLiteral("Kettle") + QChar(0x202E)); },
         O::Refused, "sensors[0].label"},
        {"house-label-04", "a place's label of 10,000 characters",
         [] {
             return houseWithField("places", 0, "label", QJsonObject{{"en", longText()}});
         },
         O::Refused, "places[0].label.en"},
        {"house-label-05", "a label given as a number",
         [] { return houseWithField("furniture", 0, "label", 7); }, O::Refused, "furniture[0].label"},
        {"house-label-06", "a Chinese label for every language",
         [] { return houseWithField("sensors", 0, "label", chinese()); }, O::Accepted, "", Input::Bytes,
         QStringLiteral("UH Robot House")},
        {"house-label-07", "a sensor that looks like an unknown picture",
         [] { return houseWithField("sensors", 0, "looks", QStringLiteral("lampe")); }, O::Refused,
         "sensors[0].looks"},
    };
    return all;
}

void PrintTo(const HouseCase& c, std::ostream* os)
{
    *os << c.id;
}

const bool registered = [] {
    for (const HouseCase& c : cases())
        add({QString::fromLatin1(c.id), QStringLiteral("house file"), QString::fromUtf8(c.input), c.outcome});
    return true;
}();

struct HouseFileCatalogue : testing::TestWithParam<HouseCase>
{
    test::HouseFixture fx{test::at("2026-12-14 08:00")};
    QTemporaryDir dir;
};

TEST_P(HouseFileCatalogue, RefusedPlainlyOrStoredExactly)
{
    const HouseCase& c = GetParam();
    ASSERT_TRUE(registered);
    // Something saved before: a sensor's value and history.
    ASSERT_TRUE(fx.store->set(1, 1).ok());
    fx.clock.advance(kMinute);
    const QString before = dump(*fx.db, fx.store.get());
    QString path = dir.filePath(QStringLiteral("bad.json"));
    QByteArray input;
    if (c.kind == Input::Folder)
        ASSERT_TRUE(QDir(dir.path()).mkdir(QStringLiteral("bad.json")));
    else if (c.kind == Input::Device)
        ASSERT_TRUE(QFile::link(QStringLiteral("/dev/zero"), path));
    else if (c.kind == Input::Bytes) {
        input = c.make();
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(input);
    }
    HouseModel house;
    const Status s = houseinstaller::installFile(*fx.db, *fx.store, path, &house);
    if (c.outcome == Outcome::Refused) {
        ASSERT_FALSE(s.ok()) << c.id << " was accepted";
        EXPECT_EQ(messageProblem(s.error(), QString::fromUtf8(c.mention)), QString())
            << s.error().toStdString();
        EXPECT_TRUE(s.error().contains(QStringLiteral("bad.json")))
            << "names the file: " << s.error().toStdString();
        EXPECT_EQ(dump(*fx.db, fx.store.get()), before) << c.id << " changed what was saved";
    } else {
        ASSERT_TRUE(s.ok()) << s.error().toStdString();
        EXPECT_EQ(houseinstaller::installedHouseName(*fx.db), c.storedName);
        EXPECT_EQ(house.name, c.storedName);
        auto again = housefile::parse(housefile::serialise(house), QStringLiteral("again.json"));
        ASSERT_TRUE(again.ok()) << again.error().toStdString();
        EXPECT_EQ(again->name, c.storedName);
        const QString sensorName = QJsonDocument::fromJson(input)
                                       .object()
                                       .value(QLatin1String("sensors"))
                                       .toArray()
                                       .at(0)
                                       .toObject()
                                       .value(QLatin1String("name"))
                                       .toString();
        EXPECT_EQ(fx.store->find(1)->name, sensorName);
        EXPECT_EQ(fx.store->value(1), 1.0) << "the sensors' values are kept";
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, HouseFileCatalogue, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<HouseCase>& i) {
                             return QString::fromLatin1(i.param.id).remove(QLatin1Char('-')).toStdString();
                         });

} // namespace
} // namespace ts::catalogue
