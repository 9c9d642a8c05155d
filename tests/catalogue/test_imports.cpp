// Catalogue: data set imports (core/learning/eventlog: van Kasteren 2008, UCI ADL, CASAS). Importing
// reads files only (nothing is saved); a refusal names the file and the line; names in any script are
// read as they are written.
#include "catalogue.h"
#include "core/learning/eventlog.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <functional>
#include <gtest/gtest.h>
#include <ostream>

namespace ts::catalogue {
namespace {

using Files = QList<QPair<QString, QByteArray>>; ///< file name in the folder -> contents

const QByteArray kSenseLegend = "Sensor IDs are:\n    [ 1]    'Microwave'\n    [ 5]    'Hall-Toilet door'\n\n"
                                "Start time\tEnd time\tID\tVal\n----\t----\t--\t---\n";
const QByteArray kActLegend = "activity id list:\n1: 'leave house'\n4: 'use toilet'\n\n"
                              "Start time\tEnd time\tID\n----\t----\t--\n";
const QByteArray kSenseRow = "25-Feb-2008 09:36:43\t25-Feb-2008 09:37:04\t5\t1\n";
const QByteArray kActRow = "25-Feb-2008 09:36:40\t25-Feb-2008 09:38:02\t4\n";

Files kasteren(const QByteArray& senseRows, const QByteArray& actRows = kActRow)
{
    return {{"kasterenSenseData.txt", kSenseLegend + senseRows},
            {"kasterenActData.txt", kActLegend + actRows}};
}

const QByteArray kUciSensorsHead =
    "Start time\t\tEnd time\t\tLocation\tType\tPlace\n----------\t\t--------\n";
const QByteArray kUciAdlsHead = "Start time\t\tEnd time\t\tActivity\n----------\t\t--------\n";
const QByteArray kUciSensorRow = "2011-11-28 02:27:59\t\t2011-11-28 10:18:11\t\tBed\t\tPressure\tBedroom\n";
const QByteArray kUciAdlRow = "2011-11-28 02:27:59\t\t2011-11-28 10:18:11\t\tSleeping\n";

Files uci(const QByteArray& sensorRows, const QByteArray& adlRows = kUciAdlRow)
{
    return {{"Home_Sensors.txt", kUciSensorsHead + sensorRows}, {"Home_ADLs.txt", kUciAdlsHead + adlRows}};
}

Files casas(const QByteArray& lines)
{
    return {{"events.txt", lines}};
}

const QByteArray kCasasOk = "2008-02-27 12:43:27 M08 ON Meal_Preparation begin\n2008-02-27 12:43:30 M08 OFF\n"
                            "2008-02-27 12:45:00 M08 ON Meal_Preparation end\n";

struct ImportCase
{
    const char* id;
    const char* input;
    std::function<Files()> files;
    Outcome outcome;
    const char* mention = "";
    QString name = {};      ///< accepted: a sensor or activity name that must be read exactly
    bool openFolder = true; ///< load() the folder; false: load() the only file in it
};

const std::vector<ImportCase>& cases()
{
    using O = Outcome;
    static const std::vector<ImportCase> all = {
        {"import-01", "a folder with no data set in it",
         [] {
             return Files{{"notes.md", "hello"}, {"more.md", "x"}};
         },
         O::Refused, "no data set"},
        {"import-02", "Kasteren: files with no list of sensors",
         [] {
             return Files{{"kasterenSenseData.txt", ""}, {"kasterenActData.txt", ""}};
         },
         O::Refused, "sensors"},
        {"import-03", "Kasteren: the time 25:61:00",
         [] { return kasteren("25-Feb-2008 25:61:00\t25-Feb-2008 09:37:04\t5\t1\n"); }, O::Refused, "line 7"},
        {"import-04", "Kasteren: 24:00:00",
         [] { return kasteren("25-Feb-2008 24:00:00\t25-Feb-2008 09:37:04\t5\t1\n"); }, O::Refused, "line 7"},
        {"import-05", "Kasteren: the date 31-Feb-2008",
         [] { return kasteren("31-Feb-2008 09:00:00\t31-Feb-2008 09:37:04\t5\t1\n"); }, O::Refused, "line 7"},
        {"import-06", "Kasteren: a reading that ends before it starts",
         [] { return kasteren("25-Feb-2008 09:37:04\t25-Feb-2008 09:36:43\t5\t1\n"); }, O::Refused,
         "ends before it starts"},
        {"import-07", "Kasteren: a sensor id not in the list",
         [] { return kasteren("25-Feb-2008 09:36:43\t25-Feb-2008 09:37:04\t99\t1\n"); }, O::Refused, "id 99"},
        {"import-08", "Kasteren: a line of 10,000 characters",
         [] { return kasteren(QByteArray(10000, 'x') + " a b c d\n"); }, O::Refused, "line 7"},
        {"import-09", "Kasteren: a NUL character in a line",
         [] { return kasteren(QByteArray("25-Feb-2008 09:36:43\t25-Feb\0-2008 09:37:04\t5\t1\n", 46)); },
         O::Refused, "cannot be read"},
        {"import-10", "Kasteren: a binary file (an image)",
         [] {
             return Files{{"kasterenSenseData.txt", QByteArray("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)},
                          {"kasterenActData.txt", kActLegend + kActRow}};
         },
         O::Refused, "cannot be read"},
        {"import-11", "Kasteren: no readings under the table heading", [] { return kasteren({}); },
         O::Refused, "no readings"},
        {"import-12", "Kasteren: Chinese sensor names",
         [] {
             return Files{{"kasterenSenseData.txt", QByteArray("Sensor IDs are:\n    [ 5]    '") +
                                                        chinese().toUtf8() +
                                                        "'\n\nStart\tEnd\tID\tVal\n----\n" + kSenseRow},
                          {"kasterenActData.txt", kActLegend + kActRow}};
         },
         O::Accepted, "", chinese()},
        {"import-13", "UCI ADL: the time 24:00:00",
         [] { return uci("2011-11-28 24:00:00\t\t2011-11-28 10:18:11\t\tBed\t\tPressure\tBedroom\n"); },
         O::Refused, "line 3"},
        {"import-14", "UCI ADL: a reading that ends before it starts",
         [] { return uci("2011-11-28 10:18:11\t\t2011-11-28 02:27:59\t\tBed\t\tPressure\tBedroom\n"); },
         O::Refused, "ends before it starts"},
        {"import-15", "UCI ADL: a line with columns missing",
         [] { return uci("2011-11-28 02:27:59\t\tBed\n"); }, O::Refused, "expected start"},
        {"import-16", "UCI ADL: no activities at all", [] { return uci(kUciSensorRow, {}); }, O::Refused,
         "no activities"},
        {"import-17", "UCI ADL: an Arabic activity name",
         [] {
             return uci(kUciSensorRow,
                        "2011-11-28 02:27:59\t\t2011-11-28 10:18:11\t\t" + arabic().toUtf8() + "\n");
         },
         O::Accepted, "", arabic()},
        {"import-18", "Kasteren: the activities file is a folder",
         [] {
             return Files{{"kasterenSenseData.txt", kSenseLegend + kSenseRow}, {"kasterenActData.txt/", {}}};
         },
         O::Refused, "folder"},
        {"import-19",
         "CASAS: an empty file",
         [] { return casas({}); },
         O::Refused,
         "no sensor readings",
         {},
         false},
        {"import-20",
         "CASAS: lines out of time order",
         [] { return casas("2008-02-27 12:43:27 M08 ON\n2008-02-27 11:00:00 M08 OFF\n"); },
         O::Refused,
         "time order",
         {},
         false},
        {"import-21",
         "CASAS: the time -1:00:00",
         [] { return casas("2008-02-27 -1:00:00 M08 ON\n"); },
         O::Refused,
         "line 1",
         {},
         false},
        {"import-22",
         "CASAS: the time \"noon\"",
         [] { return casas("2008-02-27 noon M08 ON\n"); },
         O::Refused,
         "line 1",
         {},
         false},
        {"import-23",
         "CASAS: a 10,000-character word as the date",
         [] { return casas(QByteArray(10000, '9') + " 12:00:00 M08 ON\n"); },
         O::Refused,
         "line 1",
         {},
         false},
        {"import-24",
         "CASAS: only numbers (temperatures), no on/off readings",
         [] { return casas("2008-02-27 12:43:27 T01 21.5 Cooking\n"); },
         O::Refused,
         "no sensor readings",
         {},
         false},
        {"import-25",
         "CASAS: control characters in a line",
         [] { return casas("2008-02-27 12:43:27 M08\x1b[2J ON Cooking\n"); },
         O::Refused,
         "cannot be read",
         {},
         false},
        {"import-26", "CASAS: emoji sensor names",
         [] {
             return casas("2008-02-27 12:43:27 " + emoji().remove(QLatin1Char(' ')).toUtf8() +
                          " ON Cooking begin\n2008-02-27 12:44:00 " +
                          emoji().remove(QLatin1Char(' ')).toUtf8() + " OFF Cooking end\n");
         },
         O::Accepted, "", emoji().remove(QLatin1Char(' ')), false},
        {"import-27", "CASAS: Latin-1 (not UTF-8) names",
         [] {
             return casas("2008-02-27 12:43:27 K\xfc"
                          "che ON Cooking begin\n2008-02-27 12:44:00 K\xfc"
                          "che OFF Cooking end\n");
         },
         O::Accepted, "", QStringLiteral("Küche"), false},
        {"import-28",
         "a path that does not exist",
         [] { return Files{}; },
         O::Refused,
         "does not exist",
         {},
         false},
        {"import-29",
         "CASAS: a binary file",
         [] { return casas(QByteArray("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)); },
         O::Refused,
         "cannot be read",
         {},
         false},
        {"import-30", "CASAS: well-formed lines (the control case)", [] { return casas(kCasasOk); },
         O::Accepted, "", QStringLiteral("M08"), false},
        {"import-31",
         "CASAS: the file is a link to /dev/zero",
         [] {
             return Files{{"events.txt@", "/dev/zero"}};
         },
         O::Refused,
         "not a file",
         {},
         false},
    };
    return all;
}

void PrintTo(const ImportCase& c, std::ostream* os)
{
    *os << c.id;
}

const bool registered = [] {
    for (const ImportCase& c : cases())
        add({QString::fromLatin1(c.id), QStringLiteral("data set import"), QString::fromUtf8(c.input),
             c.outcome});
    return true;
}();

struct ImportCatalogue : testing::TestWithParam<ImportCase>
{
    QTemporaryDir dir;
};

TEST_P(ImportCatalogue, RefusedPlainlyOrReadExactly)
{
    const ImportCase& c = GetParam();
    ASSERT_TRUE(registered);
    const Files files = c.files();
    QString path = dir.path();
    for (const auto& [name, bytes] : files) {
        if (name.endsWith(QLatin1Char('/'))) {
            ASSERT_TRUE(QDir(dir.path()).mkdir(name.chopped(1)));
            continue;
        }
        if (name.endsWith(QLatin1Char('@'))) { // a link to the path in `bytes`
            ASSERT_TRUE(QFile::link(QString::fromUtf8(bytes), dir.filePath(name.chopped(1))));
            if (!c.openFolder)
                path = dir.filePath(name.chopped(1));
            continue;
        }
        QFile f(dir.filePath(name));
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(bytes);
        if (!c.openFolder)
            path = dir.filePath(name);
    }
    if (files.isEmpty())
        path = dir.filePath(QStringLiteral("nowhere"));
    auto log = learn::logimport::load(path);
    if (c.outcome == Outcome::Refused) {
        ASSERT_FALSE(log.ok()) << c.id << " was accepted";
        EXPECT_EQ(messageProblem(log.error(), QString::fromUtf8(c.mention)), QString())
            << log.error().toStdString();
    } else {
        ASSERT_TRUE(log.ok()) << log.error().toStdString();
        EXPECT_TRUE(log->sensors.contains(c.name) || log->activities.contains(c.name))
            << "sensors " << log->sensors.join(QLatin1Char(',')).toStdString() << " activities "
            << log->activities.join(QLatin1Char(',')).toStdString();
        EXPECT_FALSE(log->readings.empty());
        EXPECT_FALSE(log->labels.empty());
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, ImportCatalogue, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<ImportCase>& i) {
                             return QString::fromLatin1(i.param.id).remove(QLatin1Char('-')).toStdString();
                         });

} // namespace
} // namespace ts::catalogue
