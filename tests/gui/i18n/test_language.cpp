// Language: which language to start in, switching, refusing what is not there, remembering the choice.
#include "gui/i18n/language.h"
#include "gui/models/historymodel.h"

#include <QCoreApplication>
#include <QLocale>
#include <QSettings>
#include <gtest/gtest.h>

namespace ts::gui {
namespace {

TEST(LanguageTest, FollowsTheSystemsPreferences)
{
    EXPECT_EQ(Language::bestMatch({QStringLiteral("fr-FR"), QStringLiteral("en-GB")}), QStringLiteral("fr"));
    EXPECT_EQ(Language::bestMatch({QStringLiteral("de_CH")}), QStringLiteral("de"));
    EXPECT_EQ(Language::bestMatch({QStringLiteral("pt-BR"), QStringLiteral("it")}), QStringLiteral("it"));
    EXPECT_EQ(Language::bestMatch({QStringLiteral("nb-NO")}), QStringLiteral("nb"));
    EXPECT_EQ(Language::bestMatch({QStringLiteral("no")}), QStringLiteral("nb"));
    EXPECT_EQ(Language::bestMatch({QStringLiteral("nn-NO")}), QStringLiteral("nb"));
    EXPECT_EQ(Language::bestMatch({QStringLiteral("ja-JP")}), QStringLiteral("en"));
    EXPECT_EQ(Language::bestMatch({}), QStringLiteral("en"));
}

TEST(LanguageTest, SwitchesTheWordsAtOnceAndBack)
{
    Language language;
    const char* source = "every day at %1";
    ASSERT_TRUE(language.set(QStringLiteral("de")).ok());
    EXPECT_EQ(language.current(), QStringLiteral("de"));
    const QString german = QCoreApplication::translate("ts::gui::Draft", source);
    EXPECT_NE(german, QString::fromLatin1(source));
    ASSERT_TRUE(language.set(QStringLiteral("fr")).ok());
    const QString french = QCoreApplication::translate("ts::gui::Draft", source);
    EXPECT_NE(french, QString::fromLatin1(source));
    EXPECT_NE(french, german);
    ASSERT_TRUE(language.set(QStringLiteral("en")).ok());
    EXPECT_EQ(QCoreApplication::translate("ts::gui::Draft", source), QString::fromLatin1(source));
}

TEST(LanguageTest, CoresSentencesAreTranslatedToo)
{
    Language language;
    ASSERT_TRUE(language.set(QStringLiteral("nl")).ok());
    EXPECT_NE(QCoreApplication::translate("ts::Conditions", "it is after %1"),
              QStringLiteral("it is after %1"));
    EXPECT_NE(QCoreApplication::translate("ts::Time", "%1 minutes"), QStringLiteral("%1 minutes"));
    EXPECT_NE(QCoreApplication::translate("ts::Values", "On"), QStringLiteral("On"));
    ASSERT_TRUE(language.set(QStringLiteral("en")).ok());
}

TEST(LanguageTest, AnUnknownLanguageIsRefusedAndNothingChanges)
{
    Language language;
    ASSERT_TRUE(language.set(QStringLiteral("it")).ok());
    int changes = 0;
    QObject::connect(&language, &Language::changed, [&] { ++changes; });
    for (const QString& code : {QStringLiteral("xx"), QString(), QStringLiteral("'; DROP TABLE x;--"),
                                QStringLiteral("../../etc/passwd")}) {
        const Status s = language.set(code);
        EXPECT_FALSE(s.ok()) << code.toStdString();
        EXPECT_FALSE(s.error().isEmpty());
    }
    EXPECT_EQ(language.current(), QStringLiteral("it"));
    EXPECT_EQ(changes, 0);
    EXPECT_NE(QCoreApplication::translate("ts::Conditions", "it is after %1"),
              QStringLiteral("it is after %1"));
    ASSERT_TRUE(language.set(QStringLiteral("en")).ok());
}

TEST(LanguageTest, AChoiceFromTheMenuIsRememberedForNextTime)
{
    QSettings().remove(QStringLiteral("window/language"));
    {
        Language language;
        ASSERT_TRUE(language.set(QStringLiteral("es")).ok()); // not remembered
    }
    EXPECT_EQ(Language::startChoice(), Language::bestMatch(QLocale::system().uiLanguages()));
    {
        Language language;
        ASSERT_TRUE(language.set(QStringLiteral("nb"), true).ok());
        ASSERT_TRUE(language.set(QStringLiteral("en")).ok());
    }
    EXPECT_EQ(Language::startChoice(), QStringLiteral("nb"));
    QSettings().setValue(QStringLiteral("window/language"), QStringLiteral("klingon"));
    EXPECT_EQ(Language::startChoice(), Language::bestMatch(QLocale::system().uiLanguages()));
    QSettings().remove(QStringLiteral("window/language"));
}

} // namespace
} // namespace ts::gui

namespace ts::gui {
namespace {

// The history leaves out the templates' memory flags whatever quotation marks the language uses.
TEST(LanguageTest, TheHistoryHidesMemoryFlagsInEveryLanguagesQuotes)
{
    EXPECT_EQ(HistoryModel::plainReason(QStringLiteral("it is after 17:00; “Pills: Cond-Reminder” is True")),
              QStringLiteral("it is after 17:00"));
    EXPECT_EQ(
        HistoryModel::plainReason(QStringLiteral("det er etter kl. 17:00; «Si: Cond-Reminder» er sann")),
        QStringLiteral("det er etter kl. 17:00"));
    EXPECT_EQ(HistoryModel::plainReason(QStringLiteral("il est 17:00; « Porte : armed » est vrai")).left(12),
              QStringLiteral("il est 17:00"));
    EXPECT_EQ(HistoryModel::plainReason(QStringLiteral("TV ist an; „Tür: happened“ ist wahr")),
              QStringLiteral("TV ist an"));
    EXPECT_EQ(HistoryModel::plainReason(QStringLiteral("the TV is On")), QStringLiteral("the TV is On"));
}

} // namespace
} // namespace ts::gui
