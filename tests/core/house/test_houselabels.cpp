// Names a carer understands (issue 12 item 7): the house file's "label" per room, place, furniture
// and sensor, per language, and "looks"; old files without them load as before; bad ones are refused
// with the field.
#include "core/house/housefile.h"
#include "core/house/houseobjects.h"
#include "core/house/shownnames.h"
#include "support/testdb.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <gtest/gtest.h>

using namespace ts;

namespace {

QJsonObject builtInJson()
{
    QFile f(housefile::builtInPath());
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    return QJsonDocument::fromJson(f.readAll()).object();
}

QJsonObject withField(QJsonObject root, const char* list, int index, const QString& key, const QJsonValue& v)
{
    QJsonArray items = root.value(QLatin1String(list)).toArray();
    QJsonObject o = items[index].toObject();
    if (v.isUndefined())
        o.remove(key);
    else
        o.insert(key, v);
    items[index] = o;
    root.insert(QLatin1String(list), items);
    return root;
}

QString parseError(const QJsonObject& o)
{
    auto r = housefile::parse(QJsonDocument(o).toJson(), QStringLiteral("test-house.json"));
    EXPECT_FALSE(r.ok());
    return r.ok() ? QString() : r.error();
}

struct LocaleGuard
{
    ~LocaleGuard() { QLocale::setDefault(QLocale(QLocale::English)); }
};

} // namespace

TEST(HouseLabels, TheBuiltInHouseNamesEverythingInTheSevenLanguages)
{
    const HouseModel h = test::robotHouse();
    const QStringList languages{QStringLiteral("en"), QStringLiteral("fr"), QStringLiteral("nl"),
                                QStringLiteral("de"), QStringLiteral("es"), QStringLiteral("it"),
                                QStringLiteral("nb")};
    for (const QString& lang : languages) {
        for (const HouseRoom& r : h.rooms)
            EXPECT_FALSE(r.labels.value(lang).isEmpty()) << r.name.toStdString() << " " << lang.toStdString();
        for (const HousePlace& p : h.places)
            EXPECT_FALSE(p.labels.value(lang).isEmpty()) << p.name.toStdString() << " " << lang.toStdString();
        for (const HouseSensor& s : h.sensors)
            EXPECT_FALSE(s.labels.value(lang).isEmpty()) << s.name.toStdString() << " " << lang.toStdString();
    }
    // Nothing internal shows: the labels a carer reads.
    EXPECT_EQ(shownName(h.place(5)->labels, h.place(5)->name, QStringLiteral("en")),
              QStringLiteral("Charging station"));
    EXPECT_EQ(shownName(h.sensor(15)->labels, h.sensor(15)->name, QStringLiteral("en")),
              QStringLiteral("Sofa, seat 1"));
    EXPECT_EQ(shownName(h.sensor(51)->labels, h.sensor(51)->name, QStringLiteral("de")),
              QStringLiteral("Wasserkocher"));
    // The names behaviours and scripts use are unchanged.
    EXPECT_EQ(h.sensor(15)->name, QStringLiteral("Sofa Seatplace 0"));
}

TEST(HouseLabels, TheProgramsLanguageChoosesTheLabel)
{
    LocaleGuard guard;
    const HouseModel h = test::robotHouse();
    QLocale::setDefault(QLocale(QStringLiteral("fr")));
    EXPECT_EQ(h.sensorLabel(51), QStringLiteral("Bouilloire"));
    EXPECT_EQ(h.roomLabel(10), QStringLiteral("Cuisine"));
    QLocale::setDefault(QLocale(QStringLiteral("nb_NO")));
    EXPECT_EQ(h.placeLabel(57), QStringLiteral("Seng"));
    QLocale::setDefault(QLocale(QStringLiteral("pt_BR"))); // no Portuguese: English
    EXPECT_EQ(h.sensorLabel(51), QStringLiteral("Kettle"));
}

TEST(HouseLabels, FallsBackToBaseLanguageThenAllLanguagesThenEnglishThenTheName)
{
    ShownNames portuguese, everyLanguage, english, french;
    portuguese.insert(QStringLiteral("pt"), QStringLiteral("Chaleira"));
    everyLanguage.insert(QString(), QStringLiteral("Kettle!"));
    everyLanguage.insert(QStringLiteral("fr"), QStringLiteral("Bouilloire"));
    english.insert(QStringLiteral("en"), QStringLiteral("The kettle"));
    french.insert(QStringLiteral("fr"), QStringLiteral("Bouilloire"));
    const QString name = QStringLiteral("Kettle");
    EXPECT_EQ(shownName(portuguese, name, QStringLiteral("pt-BR")), QStringLiteral("Chaleira"));
    EXPECT_EQ(shownName(everyLanguage, name, QStringLiteral("de")), QStringLiteral("Kettle!"));
    EXPECT_EQ(shownName(everyLanguage, name, QStringLiteral("fr")), QStringLiteral("Bouilloire"));
    EXPECT_EQ(shownName(english, name, QStringLiteral("de")), QStringLiteral("The kettle"));
    EXPECT_EQ(shownName(french, name, QStringLiteral("de")), name);
    EXPECT_EQ(shownName(ShownNames(), name, QStringLiteral("fr")), name);
}

TEST(HouseLabels, AFileWithoutLabelsLoadsAndShowsItsNames)
{
    QJsonObject root = builtInJson();
    for (const char* list : {"rooms", "places", "sensors", "furniture"}) {
        QJsonArray items = root.value(QLatin1String(list)).toArray();
        for (qsizetype i = 0; i < items.size(); ++i) {
            QJsonObject o = items[i].toObject();
            o.remove(QStringLiteral("label"));
            items[i] = o;
        }
        root.insert(QLatin1String(list), items);
    }
    auto r = housefile::parse(QJsonDocument(root).toJson(), QStringLiteral("old-house.json"));
    ASSERT_TRUE(r.ok()) << r.error().toStdString();
    EXPECT_TRUE(r->sensor(15)->labels.isEmpty());
    EXPECT_EQ(r->sensorLabel(15), QStringLiteral("Sofa Seatplace 0"));
    EXPECT_EQ(r->placeLabel(5), QStringLiteral("ChargingStation Area"));
}

TEST(HouseLabels, OneTextServesEveryLanguageAndLabelsRoundTrip)
{
    QJsonObject root =
        withField(builtInJson(), "rooms", 0, QStringLiteral("label"), QStringLiteral("Front hall"));
    root = withField(root, "sensors", 0, QStringLiteral("looks"), QStringLiteral("kettle"));
    auto r = housefile::parse(QJsonDocument(root).toJson(), QStringLiteral("test-house.json"));
    ASSERT_TRUE(r.ok()) << r.error().toStdString();
    EXPECT_EQ(shownName(r->rooms[0].labels, r->rooms[0].name, QStringLiteral("de")),
              QStringLiteral("Front hall"));
    EXPECT_EQ(r->sensors[0].looks, QStringLiteral("kettle"));
    auto again = housefile::parse(housefile::serialise(*r), QStringLiteral("again.json"));
    ASSERT_TRUE(again.ok()) << again.error().toStdString();
    EXPECT_EQ(again->rooms[0].labels, r->rooms[0].labels);
    EXPECT_EQ(again->sensors[5].labels, r->sensors[5].labels);
    EXPECT_EQ(again->places[3].labels, r->places[3].labels);
    EXPECT_EQ(again->furniture[2].labels, r->furniture[2].labels);
    EXPECT_EQ(again->sensors[0].looks, QStringLiteral("kettle"));
}

TEST(HouseLabels, BadLabelsAreRefusedWithTheField)
{
    const QJsonObject root = builtInJson();
    EXPECT_EQ(parseError(withField(root, "rooms", 2, QStringLiteral("label"), QJsonObject{{"fr", "  "}})),
              QStringLiteral("test-house.json: rooms[2].label.fr: is empty"));
    EXPECT_EQ(
        parseError(withField(root, "sensors", 0, QStringLiteral("label"), QJsonObject{{"french", "Évier"}})),
        QStringLiteral(
            "test-house.json: sensors[0].label: \"french\" is not a language code (use codes such as "
            "en, fr, nb, pt-BR)"));
    EXPECT_EQ(
        parseError(withField(root, "places", 1, QStringLiteral("label"), QJsonObject{})),
        QStringLiteral("test-house.json: places[1].label: needs at least one language, such as {\"en\": "
                       "\"Kitchen\"}"));
    EXPECT_TRUE(
        parseError(withField(root, "furniture", 0, QStringLiteral("label"), 12))
            .startsWith(QStringLiteral("test-house.json: furniture[0].label: should be text, or languages")));
    EXPECT_EQ(parseError(withField(root, "sensors", 3, QStringLiteral("label"), QJsonObject{{"de", 5}})),
              QStringLiteral("test-house.json: sensors[3].label.de: should be text"));
    EXPECT_EQ(
        parseError(withField(root, "sensors", 3, QStringLiteral("label"), QString(QChar(0x202E)) + "abc")),
        QStringLiteral("test-house.json: sensors[3].label: has an invisible character or one that turns the "
                       "writing around (such as a zero-width space or a right-to-left override)"));
    EXPECT_EQ(
        parseError(withField(root, "sensors", 4, QStringLiteral("label"), QString(201, QLatin1Char('a')))),
        QStringLiteral("test-house.json: sensors[4].label: is longer than 200 characters"));
    EXPECT_TRUE(parseError(withField(root, "sensors", 4, QStringLiteral("looks"), QStringLiteral("lampe")))
                    .startsWith(QStringLiteral(
                        "test-house.json: sensors[4].looks: there is no picture \"lampe\" (use "
                        "one of: tv, kettle,")));
}

// The movable objects are named for a carer too, with the article the language's sentences need
// ("m'apporter la boîte à pilules"), and their labels survive the database (HouseIndex reads them back).
TEST(HouseLabels, ObjectsAreNamedInTheSevenLanguagesAndKeptThroughTheDatabase)
{
    LocaleGuard guard;
    const HouseModel h = test::robotHouse();
    ASSERT_FALSE(h.objects.isEmpty());
    for (const HouseObject& o : h.objects)
        for (const char* lang : {"en", "fr", "nl", "de", "es", "it", "nb"})
            EXPECT_FALSE(o.labels.value(QLatin1String(lang)).isEmpty())
                << o.name.toStdString() << " " << lang;
    QLocale::setDefault(QLocale(QStringLiteral("fr")));
    EXPECT_EQ(h.objectLabel(123), QStringLiteral("la boîte à pilules"));
    QLocale::setDefault(QLocale(QStringLiteral("en")));
    EXPECT_EQ(h.objectLabel(123), QStringLiteral("pills box")) << "English: without its article";
    EXPECT_EQ(h.object(123)->name, QStringLiteral("pills box")) << "the name behaviours use is unchanged";

    auto again = housefile::parse(housefile::serialise(h), QStringLiteral("again.json"));
    ASSERT_TRUE(again.ok()) << again.error().toStdString();
    EXPECT_EQ(again->object(123)->labels, h.object(123)->labels);
    const QList<HouseObject> stored = houseobjects::fromHouseJson(housefile::serialise(h));
    ASSERT_EQ(stored.size(), h.objects.size());
    EXPECT_EQ(stored[3].labels, h.objects[3].labels);
}

TEST(HouseLabels, AnObjectsBadLabelIsRefusedWithTheField)
{
    EXPECT_EQ(
        parseError(withField(builtInJson(), "objects", 1, QStringLiteral("label"), QJsonObject{{"de", ""}})),
        QStringLiteral("test-house.json: objects[1].label.de: is empty"));
}
